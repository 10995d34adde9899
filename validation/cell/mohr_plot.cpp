// The Mohr circle figure (mohr_plot.hpp).
#include "validation/cell/mohr_plot.hpp"

#include "core/types.hpp"
#include "plot/gnuplot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace dem2d::cell {

namespace {
const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a"};
}

void plot_mohr(const std::vector<MohrSet>& sets, const std::string& title, const std::string& out_png) {
  const plot::OutputFiles f = plot::prepare_output(out_png);
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  double smax = 0, tmax = 0, top = 0;
  int block = 0;
  auto next_block = [&]() {
    if (block++) fmt::format_to(out, "\n\n");
  };
  for (const auto& set : sets)
    for (const auto& c : set.circles) smax = std::max(smax, c.s1 / 1e3);
  const double x1 = 1.08 * smax;
  std::string plot = "plot ";
  for (std::size_t g = 0; g < sets.size(); ++g) {
    const MohrSet& set = sets[g];
    const std::string prefix = set.name.empty() ? "" : set.name + ": ";
    const int dash = int(g) + 1;
    for (std::size_t k = 0; k < set.circles.size(); ++k) {
      const Circle& c = set.circles[k];
      next_block();
      fmt::format_to(out, "# {}circle {}: sigma [kPa], tau [kPa] (s1 = {:.6g}, s3 = {:.6g} kPa)\n", prefix,
                     set.labels[k], c.s1 / 1e3, c.s3 / 1e3);
      const double centre = 0.5 * (c.s1 + c.s3) / 1e3, rad = 0.5 * (c.s1 - c.s3) / 1e3;
      for (int j = 0; j <= 180; ++j) {
        const double a = pi * j / 180.0;
        fmt::format_to(out, "{:.9g} {:.9g}\n", centre + rad * std::cos(a), rad * std::sin(a));
      }
      tmax = std::max(tmax, rad);
      plot += fmt::format("datafile index {} using 1:2 with lines lw 2 dt {} lc rgb '{}' title {}, ", block - 1, dash,
                          colours[k % 4], plot::quote(prefix + set.labels[k]));
    }
    const Envelope& e = set.envelope;
    const double tphi = std::tan(e.phi_deg * pi / 180.0);
    next_block();
    fmt::format_to(out, "# {}envelope: tau = c + sigma tan(phi), phi = {:.6g} deg, c = {:.6g} kPa\n", prefix,
                   e.phi_deg, e.c / 1e3);
    fmt::format_to(out, "{:.9g} {:.9g}\n{:.9g} {:.9g}\n", 0.0, e.c / 1e3, x1, e.c / 1e3 + x1 * tphi);
    top = std::max(top, e.c / 1e3 + x1 * tphi * 0.8);
    plot += fmt::format("datafile index {} using 1:2 with lines lw 2 dt {} lc rgb 'black' title {}, ", block - 1,
                        set.name.empty() ? 2 : dash + 1,
                        plot::quote(fmt::format("{}envelope: phi = {:.2f} deg, c = {:.2f} kPa", prefix, e.phi_deg,
                                                e.c / 1e3)));
    next_block();
    fmt::format_to(out, "# {}tangent points: sigma [kPa], tau [kPa]\n", prefix);
    const double sphi = std::sin(e.phi_deg * pi / 180.0), cphi = std::cos(e.phi_deg * pi / 180.0);
    for (const auto& c : set.circles) {
      const double s = 0.5 * (c.s1 + c.s3) / 1e3, rad = 0.5 * (c.s1 - c.s3) / 1e3;
      fmt::format_to(out, "{:.9g} {:.9g}\n", s - rad * sphi, rad * cphi);
    }
    plot += fmt::format("datafile index {} using 1:2 with points pt 7 ps 1 lc rgb 'black' notitle, ", block - 1);
  }
  plot.resize(plot.size() - 2);  // the last ", "
  const std::string set = fmt::format(
      "set size ratio -1\nset xrange [0:{:.6g}]\nset yrange [0:{:.6g}]\nset xlabel 'normal stress sigma [kPa]'\n"
      "set ylabel 'shear stress tau [kPa]'\nset title {}\nset grid\nset key below\n",
      x1, std::max(1.35 * tmax, top), plot::quote(title));
  plot::render(f, fmt::to_string(b), set, plot);
}

}  // namespace dem2d::cell
