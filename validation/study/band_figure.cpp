#include "validation/study/band_figure.hpp"

#include "plot/gnuplot.hpp"
#include "validation/study/ensemble_stats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dem2d::study {

namespace {

// Linear interpolation of a rising curve at x (inside its range).
double at(const Curve& c, double x) {
  const auto it = std::lower_bound(c.x.begin(), c.x.end(), x);
  if (it == c.x.begin()) return c.y.front();
  if (it == c.x.end()) return c.y.back();
  const std::size_t k = std::size_t(it - c.x.begin());
  const double t = (x - c.x[k - 1]) / (c.x[k] - c.x[k - 1]);
  return c.y[k - 1] + t * (c.y[k] - c.y[k - 1]);
}

}  // namespace

std::vector<Curve> read_line_series(const std::string& path) {
  std::ifstream f(path);
  std::vector<Curve> out;
  if (!f) return {};
  std::string line;
  const std::string head = "# series ";
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind(head, 0) != 0) continue;  // the comment between blocks
      const auto colon = line.find(": ");
      if (colon == std::string::npos) return {};
      out.push_back({line.substr(colon + 2), {}, {}});
      continue;
    }
    if (out.empty()) return {};  // rows before a series header: not a plot_lines file
    std::istringstream ss(line);
    std::string a, b, extra;
    if (!(ss >> a >> b) || (ss >> extra)) return {};
    char* e1 = nullptr;
    char* e2 = nullptr;
    const double x = std::strtod(a.c_str(), &e1), y = std::strtod(b.c_str(), &e2);
    if (*e1 || *e2 || !std::isfinite(x) || !std::isfinite(y)) return {};  // a missing point
    out.back().x.push_back(x);
    out.back().y.push_back(y);
  }
  for (const auto& c : out)
    if (c.x.size() < 2 || !std::is_sorted(c.x.begin(), c.x.end()) ||
        std::adjacent_find(c.x.begin(), c.x.end()) != c.x.end())
      return {};
  return out;
}

std::vector<BandCurve> band_of(const std::vector<std::vector<Curve>>& runs) {
  if (runs.size() < 2 || runs[0].empty()) return {};
  for (const auto& r : runs)
    if (r.size() != runs[0].size()) return {};
  std::vector<BandCurve> out;
  for (std::size_t s = 0; s < runs[0].size(); ++s) {
    double lo = -INFINITY, hi = INFINITY;
    for (const auto& r : runs) {
      if (r[s].x.empty()) return {};
      lo = std::max(lo, r[s].x.front());
      hi = std::min(hi, r[s].x.back());
    }
    if (!(lo < hi)) return {};
    BandCurve b{runs[0][s].title, {}, {}, {}};
    for (double x : runs[0][s].x) {
      if (x < lo || x > hi) continue;
      std::vector<double> ys;
      for (const auto& r : runs) ys.push_back(at(r[s], x));
      const Spread sp = spread_of(ys);
      b.x.push_back(x);
      b.mean.push_back(sp.mean);
      b.sd.push_back(sp.sd);
    }
    out.push_back(std::move(b));
  }
  return out;
}

bool draw_band_figure(const std::vector<std::string>& runs, const std::string& stem, const std::string& out) {
  std::vector<std::vector<Curve>> series;
  for (const auto& r : runs) series.push_back(read_line_series(r + "/" + stem + ".dat"));
  const std::vector<BandCurve> bands = band_of(series);
  if (bands.empty()) return false;
  // the first run's axis labels, title and axis kinds
  std::string settings;
  {
    std::ifstream gp(runs[0] + "/" + stem + ".gp");
    std::string line;
    while (std::getline(gp, line)) {
      if (line.rfind("set terminal", 0) == 0) break;
      for (const char* k : {"set xlabel", "set ylabel", "set logscale", "set format"})
        if (line.rfind(k, 0) == 0) settings += line + "\n";
      if (line.rfind("set title '", 0) == 0)
        settings += "set title '" + line.substr(11, line.size() - 12) +
                    fmt::format(" (mean +- sd over {} samples)'\n", runs.size());
    }
  }
  settings += "set grid\nset key box opaque\nset style fill transparent solid 0.25 noborder\n";
  static const char* colours[] = {"0x1b9e77", "0xd95f02", "0x7570b3", "0xe7298a", "0x66a61e", "0xe6ab02"};
  fmt::memory_buffer b;
  std::string plot = "plot ";
  for (std::size_t s = 0; s < bands.size(); ++s) {
    if (s) fmt::format_to(std::back_inserter(b), "\n\n");
    fmt::format_to(std::back_inserter(b), "# series {}: {} (x, mean, mean - sd, mean + sd over {} runs)\n", s,
                   bands[s].title, runs.size());
    for (std::size_t k = 0; k < bands[s].x.size(); ++k)
      fmt::format_to(std::back_inserter(b), "{:.9g} {:.9g} {:.9g} {:.9g}\n", bands[s].x[k], bands[s].mean[k],
                     bands[s].mean[k] - bands[s].sd[k], bands[s].mean[k] + bands[s].sd[k]);
    const char* c = colours[s % 6];
    plot += fmt::format("{}datafile index {} using 1:3:4 with filledcurves lc rgb {} notitle, datafile index {} "
                        "using 1:2 with lines lc rgb {} lw 2 title {}",
                        s ? ", " : "", s, c, s, c, plot::quote(bands[s].title.empty() ? "mean" : bands[s].title));
  }
  plot::render(plot::prepare_output(out + "/" + stem + ".png"), fmt::to_string(b), settings, plot);
  return true;
}

}  // namespace dem2d::study
