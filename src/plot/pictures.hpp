// Pictures of samples and measurements, drawn by gnuplot (plot/gnuplot.hpp). Every function
// writes out_png, the same picture as an SVG beside it (same stem; PDF after
// set_vector_format(VectorFormat::pdf)), and the .dat and .gp files it used, and throws
// InputError on failure. Inputs are SI; axes show mm.
#pragma once
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "core/types.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace dem2d::plot {

struct WallLine {
  Vec2 a, b;  // segment end points [m]
};

struct PictureOptions {
  std::string title;
  std::string colour_by = "rotation";  // "rotation" | "none"
  // With "rotation": the colour bar's label, and its range [-colour_max, colour_max]
  // (0: the largest |rot_accum|); a study may colour by another field through rot_accum.
  std::string colour_label = "accumulated rotation [rad]";
  double colour_max = 0.0;
};

// Grains as circles (gnuplot `with circles`, x:y:r) with equal axes, coloured by the
// accumulated rotation g.rot_accum on a diverging palette of symmetric range, so shear bands
// stand out as in thesis Figs. 3.18 and 5.15; walls as thick lines.
void plot_grains(const Grains& g, const std::vector<WallLine>& walls, const std::string& out_png,
                 const PictureOptions& opt = {});

// Force chains (thesis Fig. 5.14): a bar between the centres of every grain-grain contact,
// its width proportional to fn / mean fn (mean over the grain-grain contacts with fn > 0);
// wall contacts are left out; grains drawn faintly underneath.
void plot_force_chains(const Grains& g, const std::vector<ContactRecord>& contacts,
                       const std::vector<WallLine>& walls, const std::string& out_png,
                       const PictureOptions& opt = {});

// Rose diagram (thesis Figs. 4.8-4.9): bins with lower edges bin_lo_deg [deg, ascending] and
// values >= 0 drawn as wedges of radius value. Bins covering 0-180 deg are mirrored to
// 180-360 (a contact direction is an axis); bins reaching past 180 are drawn as given. A
// bin's width runs to the next lower edge; the last one to the first + 180 (or + 360).
void plot_rose(const std::vector<double>& bin_lo_deg, const std::vector<double>& values,
               const std::string& out_png, const std::string& label);

// Grain size distribution (thesis Fig. 3.16): the sample's cumulative area fraction
// (pairs (d [m], fraction), e.g. sample::empirical_cumulative) as steps, and the target
// h(d) (d in m, e.g. VoivretPsd::cumulative_area_fraction) over [dmin, dmax] [m]; axis in mm.
void plot_gsd(const std::vector<std::pair<double, double>>& empirical,
              const std::function<double(double)>& target, double dmin, double dmax,
              const std::string& out_png);

// A generic x-y plot for studies: several named series, axis labels, optional log axes.
// style is a gnuplot style ("lines", "points", "linespoints pt 7", ...). Non-finite values
// are written as missing points.
struct Line {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines";
};
inline Line make_line(std::string title, std::vector<double> x, std::vector<double> y, std::string style = "lines") {
  return Line{std::move(title), std::move(x), std::move(y), std::move(style)};
}
void plot_lines(const std::vector<Line>& lines, const std::string& xlabel,
                const std::string& ylabel, const std::string& out_png, bool logx = false,
                bool logy = false, const std::string& title = "");

}  // namespace dem2d::plot
