// The spread of a study's curves over an ensemble: the mean curve with a band of +- one
// standard deviation, from the data file each run's figure was drawn from. Generic for
// every figure drawn by plot::plot_lines (a "# series k: title" block of x y rows per curve):
// the curves of each run are interpolated linearly onto the first run's x values over the
// range every run covers. A figure whose data is not of that kind (several columns, a
// series whose x does not rise, another number of series in another run) gets no band.
#pragma once
#include <string>
#include <vector>

namespace dem2d::study {

struct Curve {
  std::string title;
  std::vector<double> x, y;
};

// The series of a plot_lines data file; empty when the file is not of that kind.
std::vector<Curve> read_line_series(const std::string& dat_path);

struct BandCurve {
  std::string title;
  std::vector<double> x, mean, sd;
};

// The mean and sd over runs of each series (runs[r][s]); empty when the runs' series do not
// match (count, rising x, an overlap of their x ranges).
std::vector<BandCurve> band_of(const std::vector<std::vector<Curve>>& runs);

// Draws `stem`.png of folder `out` (and its vector twin, .dat and .gp) from the figure of the
// same stem in each run folder. Axis labels and title are those of the first run's .gp.
// Returns false (and draws nothing) when the figure gets no band.
bool draw_band_figure(const std::vector<std::string>& run_folders, const std::string& stem, const std::string& out);

}  // namespace dem2d::study
