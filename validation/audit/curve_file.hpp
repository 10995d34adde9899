// The curves of a study's figure, as the plot layer writes them (plot_lines: FIG.dat with
// "# series k: TITLE" blocks of "x y" rows, FIG.gp with `set xlabel '...'`), read back so the
// audit can draw them over the baseline's; and the baseline's own copy, thinned to at most
// max_points per series (data/baselines/<study>.<size>/FIG.dat, same format plus the labels).
#pragma once
#include <string>
#include <vector>

namespace dem2d::audit {

struct Curve {
  std::string title;
  std::vector<double> x, y;
};

struct Figure {
  std::string name;  // the stem, e.g. "fig_3_19_q_axial"
  std::string xlabel, ylabel;
  std::vector<Curve> curves;
};

inline constexpr std::size_t max_points = 400;

// Reads DIR/NAME.dat and the labels of DIR/NAME.gp (or of the .dat's "# xlabel:" lines).
// Keeps only the series whose titles are in `series` (empty: all). Throws InputError when
// the .dat is missing, or when a named series is not in it.
Figure read_figure(const std::string& dir, const std::string& name, const std::vector<std::string>& series = {});

// Every n-th point so that at most `points` are left, the first and the last kept.
Curve thin(const Curve& c, std::size_t points = max_points);

std::string write_figure_text(const Figure& f);
void write_figure(const Figure& f, const std::string& dir);  // DIR/NAME.dat, every curve thinned

}  // namespace dem2d::audit
