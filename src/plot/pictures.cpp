#include "plot/pictures.hpp"

#include "plot/gnuplot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace dem2d::plot {
namespace {

constexpr double mm = 1e3;  // pictures show millimetres; inputs are metres

// Numbers in data files: enough digits for the picture, non-finite values as gnuplot's
// missing-point marker.
void num(fmt::memory_buffer& b, double v) {
  if (std::isfinite(v)) fmt::format_to(std::back_inserter(b), "{:.9g}", v);
  else fmt::format_to(std::back_inserter(b), "NaN");
}
void row(fmt::memory_buffer& b, std::initializer_list<double> vs) {
  bool first = true;
  for (double v : vs) {
    if (!first) b.push_back(' ');
    num(b, v);
    first = false;
  }
  b.push_back('\n');
}
// Blocks of one data file are separated by two blank lines and picked by `index k`.
void end_block(fmt::memory_buffer& b, const char* next_comment) {
  fmt::format_to(std::back_inserter(b), "\n\n# {}\n", next_comment);
}
std::string str(const fmt::memory_buffer& b) { return fmt::to_string(b); }

void check_grains(const char* who, const Grains& g) {
  if (g.size() == 0) throw InputError(fmt::format("{}: no grains to draw", who));
  if (g.y.size() != g.size() || g.r.size() != g.size())
    throw InputError(fmt::format("{}: grain arrays of different lengths (x {}, y {}, r {})", who,
                                 g.x.size(), g.y.size(), g.r.size()));
}

// Axis ranges holding every grain and wall, with a small margin, so no circle is clipped.
struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void add(double x, double y, double r = 0) {
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  }
  std::string ranges() const {
    const double m = 0.03 * std::max({x1 - x0, y1 - y0, 1e-9});
    return fmt::format("set xrange [{:.9g}:{:.9g}]\nset yrange [{:.9g}:{:.9g}]\n", x0 - m, x1 + m,
                       y0 - m, y1 + m);
  }
};

Box grain_box(const Grains& g, const std::vector<WallLine>& walls) {
  Box box;
  for (std::size_t i = 0; i < g.size(); ++i) box.add(g.x[i] * mm, g.y[i] * mm, g.r[i] * mm);
  for (const auto& w : walls) {
    box.add(w.a.x() * mm, w.a.y() * mm);
    box.add(w.b.x() * mm, w.b.y() * mm);
  }
  return box;
}

// Walls block: one two-point segment per wall, blank-line separated.
void write_walls(fmt::memory_buffer& b, const std::vector<WallLine>& walls) {
  for (const auto& w : walls) {
    row(b, {w.a.x() * mm, w.a.y() * mm});
    row(b, {w.b.x() * mm, w.b.y() * mm});
    b.push_back('\n');
  }
}

std::string title_line(const std::string& t) {
  return t.empty() ? std::string("unset title\n") : "set title " + quote(t) + "\n";
}

// Equal axes (set size ratio -1): a circle stays a circle (thesis Figs. 3.18, 5.14, 5.15).
const char* equal_axes = "set size ratio -1\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\n";

}  // namespace

void plot_grains(const Grains& g, const std::vector<WallLine>& walls, const std::string& out_png,
                 const PictureOptions& opt) {
  const char* who = "plot_grains";
  check_grains(who, g);
  const bool by_rot = opt.colour_by == "rotation";
  if (!by_rot && opt.colour_by != "none")
    throw InputError(fmt::format("{}: colour_by = '{}'; expected 'rotation' or 'none'", who,
                                 opt.colour_by));
  if (by_rot && g.rot_accum.size() != g.size())
    throw InputError(fmt::format("{}: colour_by = 'rotation' but rot_accum has {} values for {} "
                                 "grains",
                                 who, g.rot_accum.size(), g.size()));
  const OutputFiles f = prepare_output(out_png);

  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "# grains: x [mm], y [mm], r [mm], accumulated rotation [rad]\n");
  double rmax = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double rot = by_rot ? g.rot_accum[i] : 0.0;
    if (std::isfinite(rot)) rmax = std::max(rmax, std::abs(rot));
    row(b, {g.x[i] * mm, g.y[i] * mm, g.r[i] * mm, rot});
  }
  end_block(b, "walls: x [mm], y [mm], one segment per wall");
  write_walls(b, walls);

  std::string set = std::string(equal_axes) + grain_box(g, walls).ranges() + title_line(opt.title) +
                    "unset key\n";
  std::string plot;
  if (by_rot) {
    // Symmetric colour range, white at zero: clockwise and anticlockwise rotations are
    // told apart and the band of large |rotation| shows (thesis Fig. 3.18).
    const double m = opt.colour_max > 0 ? opt.colour_max : rmax > 0 ? rmax : 1.0;
    set += fmt::format(
        "set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', 0.5 '#f4a582', 1 "
        "'#b2182b')\nset cbrange [{:.9g}:{:.9g}]\nset cblabel {}\n"
        "set style fill solid 1.0 border lc rgb '#606060'\n",
        -m, m, quote(opt.colour_label));
    plot = "plot datafile index 0 using 1:2:3:4 with circles lc palette lw 0.5";
  } else {
    set += "set style fill solid 1.0 border lc rgb '#404040'\nunset colorbox\n";
    plot = "plot datafile index 0 using 1:2:3 with circles lc rgb '#d9c9a3' lw 0.5";
  }
  if (!walls.empty()) plot += ", datafile index 1 using 1:2 with lines lw 3 lc rgb 'black'";
  render(f, str(b), set, plot);
}

void plot_force_chains(const Grains& g, const std::vector<ContactRecord>& contacts,
                       const std::vector<WallLine>& walls, const std::string& out_png,
                       const PictureOptions& opt) {
  const char* who = "plot_force_chains";
  check_grains(who, g);
  const OutputFiles f = prepare_output(out_png);
  const auto n = static_cast<index_t>(g.size());

  // Mean over the grain-grain contacts that push (fn > 0): the width scale of Fig. 5.14.
  double sum = 0, rsum = 0;
  std::size_t count = 0;
  for (const auto& c : contacts) {
    if (c.is_wall() || !(c.fn > 0.0)) continue;
    if (c.i < 0 || c.i >= n || c.j >= n)
      throw InputError(fmt::format("{}: contact between grains {} and {}, but there are {} grains",
                                   who, c.i, c.j, n));
    sum += c.fn;
    ++count;
  }
  for (double r : g.r) rsum += r;
  const double mean_fn = count ? sum / count : 0.0;
  // A contact of mean force gets a bar 0.3 mean radii wide; width is in data units so the
  // PNG and the SVG agree and the bars scale with the sample.
  const double w0 = 0.3 * rsum / g.size() * mm;

  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "# grains: x [mm], y [mm], r [mm]\n");
  for (std::size_t i = 0; i < g.size(); ++i) row(b, {g.x[i] * mm, g.y[i] * mm, g.r[i] * mm});
  end_block(b, fmt::format("chains: closed bars (x [mm], y [mm]) between contacting centres, "
                           "width {:.6g} mm x fn / mean fn, mean fn = {:.6g} N/m",
                           w0, mean_fn)
                   .c_str());
  for (const auto& c : contacts) {
    if (c.is_wall() || !(c.fn > 0.0)) continue;
    const Vec2 ci(g.x[c.i] * mm, g.y[c.i] * mm);
    // The branch vector, not x_j, so a contact across a periodic boundary stays short.
    const Vec2 br = c.branch.squaredNorm() > 0
                        ? Vec2(c.branch * mm)
                        : Vec2(g.x[c.j] * mm - ci.x(), g.y[c.j] * mm - ci.y());
    const double len = br.norm();
    if (!(len > 0)) continue;
    const Vec2 p = Vec2(-br.y(), br.x()) / len * (0.5 * w0 * c.fn / mean_fn);
    const Vec2 cj = ci + br;
    for (const Vec2& q : {Vec2(ci + p), Vec2(cj + p), Vec2(cj - p), Vec2(ci - p), Vec2(ci + p)})
      row(b, {q.x(), q.y()});
    b.push_back('\n');
  }
  end_block(b, "walls: x [mm], y [mm], one segment per wall");
  write_walls(b, walls);

  const std::string set = std::string(equal_axes) + grain_box(g, walls).ranges() +
                          title_line(opt.title) +
                          "set key below\nset style fill solid 1.0 border lc rgb '#c8c8c8'\n";
  std::string plot = "plot datafile index 0 using 1:2:3 with circles lc rgb '#eeeeee' lw 0.5 notitle";
  if (count)
    plot += fmt::format(
        ", datafile index 1 using 1:2 with filledcurves closed fc rgb '#a50f15' fs solid 1.0 "
        "noborder title {}",
        quote(fmt::format("grain-grain normal force (bar width ∝ fn; mean fn {:.4g} N/m, {} "
                          "contacts)",
                          mean_fn, count)));
  else
    plot += ", NaN with lines lc rgb '#a50f15' title 'no grain-grain contact carries a force'";
  if (!walls.empty())
    plot += ", datafile index 2 using 1:2 with lines lw 3 lc rgb 'black' notitle";
  render(f, str(b), set, plot);
}

void plot_rose(const std::vector<double>& bin_lo_deg, const std::vector<double>& values,
               const std::string& out_png, const std::string& label) {
  const char* who = "plot_rose";
  if (bin_lo_deg.empty() || bin_lo_deg.size() != values.size())
    throw InputError(fmt::format("{} '{}': {} bin edges and {} values; expected the same, non-zero "
                                 "number",
                                 who, label, bin_lo_deg.size(), values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!(values[k] >= 0.0) || !std::isfinite(values[k]))
      throw InputError(fmt::format("{} '{}': value {} of bin {} deg; expected finite and >= 0",
                                   who, label, values[k], bin_lo_deg[k]));
    if (!(bin_lo_deg[k] >= 0.0 && bin_lo_deg[k] < 360.0) ||
        (k > 0 && !(bin_lo_deg[k] > bin_lo_deg[k - 1])))
      throw InputError(fmt::format("{} '{}': bin lower edges must rise within [0, 360) deg; bin {} "
                                   "is at {} deg",
                                   who, label, k, bin_lo_deg[k]));
  }
  const OutputFiles f = prepare_output(out_png);
  // Bins over 0-180 describe axes (a direction and its opposite are the same contact
  // orientation), so the diagram is completed by symmetry (thesis Figs. 4.8-4.9).
  const bool mirror = bin_lo_deg.back() < 180.0;
  const double period = mirror ? 180.0 : 360.0;
  if (bin_lo_deg.back() >= bin_lo_deg.front() + period)
    throw InputError(fmt::format("{} '{}': bins span more than {} deg", who, label, period));
  const double vmax = *std::max_element(values.begin(), values.end());
  const double R = vmax > 0 ? vmax : 1.0;

  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b),
                 "# wedges: closed polygons (x, y) = value (cos a, sin a), a counter-clockwise "
                 "from +x; label: {}\n",
                 label);
  for (int copy = 0; copy < (mirror ? 2 : 1); ++copy)
    for (std::size_t k = 0; k < values.size(); ++k) {
      const double lo = bin_lo_deg[k] + copy * 180.0;
      const double hi = (k + 1 < values.size() ? bin_lo_deg[k + 1] : bin_lo_deg[0] + period) +
                        copy * 180.0;
      const int nseg = std::max(2, static_cast<int>(std::ceil(hi - lo)));  // about 1 deg per chord
      row(b, {0.0, 0.0});
      for (int s = 0; s <= nseg; ++s) {
        const double a = (lo + (hi - lo) * s / nseg) * pi / 180.0;
        row(b, {values[k] * std::cos(a), values[k] * std::sin(a)});
      }
      row(b, {0.0, 0.0});
      b.push_back('\n');
    }

  // Polar frame drawn by hand in Cartesian axes: reference circles at R/4 .. R, spokes every
  // 30 deg, angle labels outside.
  std::string set = "set size ratio -1\nunset border\nunset tics\nunset key\n" +
                    title_line(label) +
                    fmt::format("set xrange [{0:.9g}:{1:.9g}]\nset yrange [{0:.9g}:{1:.9g}]\n",
                                -1.2 * R, 1.2 * R);
  int obj = 1;
  for (int q = 1; q <= 4; ++q) {
    const double rr = R * q / 4.0;
    set += fmt::format(
        "set object {} circle at 0,0 size {:.9g} fs empty border lc rgb '#b0b0b0' dt 2 lw 1 "
        "back\n",
        obj++, rr);
    set += fmt::format("set label {} '{:.3g}' at {:.9g},{:.9g} left tc rgb '#606060' font ',10'\n",
                       obj++, rr, rr * std::cos(pi / 12), rr * std::sin(pi / 12));
  }
  for (int deg = 0; deg < 360; deg += 30) {
    const double a = deg * pi / 180.0;
    set += fmt::format("set arrow {} from 0,0 to {:.9g},{:.9g} nohead lc rgb '#c0c0c0' lw 1 back\n",
                       obj++, R * std::cos(a), R * std::sin(a));
    set += fmt::format("set label {} '{}°' at {:.9g},{:.9g} center\n", obj++, deg,
                       1.1 * R * std::cos(a), 1.1 * R * std::sin(a));
  }
  const std::string plot =
      "plot datafile using 1:2 with filledcurves closed fc rgb '#4477aa' fs transparent solid "
      "0.55 noborder, datafile using 1:2 with lines lc rgb '#1f3f66' lw 1.5";
  render(f, str(b), set, plot);
}

void plot_gsd(const std::vector<std::pair<double, double>>& empirical,
              const std::function<double(double)>& target, double dmin, double dmax,
              const std::string& out_png) {
  const char* who = "plot_gsd";
  if (empirical.empty()) throw InputError(fmt::format("{}: empty empirical curve", who));
  if (!(dmin > 0) || !(dmax > dmin))
    throw InputError(fmt::format("{}: dmin = {} m, dmax = {} m; expected 0 < dmin < dmax", who,
                                 dmin, dmax));
  if (!target) throw InputError(fmt::format("{}: no target function given", who));
  const OutputFiles f = prepare_output(out_png);

  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "# sample: d [mm], cumulative area fraction\n");
  // Start at zero below the smallest grain so the first step shows.
  row(b, {std::min(dmin, empirical.front().first) * mm, 0.0});
  row(b, {empirical.front().first * mm, 0.0});
  for (const auto& [d, h] : empirical) row(b, {d * mm, h});
  row(b, {std::max(dmax, empirical.back().first) * mm, empirical.back().second});
  end_block(b, "target: d [mm], h");
  for (int k = 0; k <= 200; ++k) {
    const double d = dmin + (dmax - dmin) * k / 200.0;
    row(b, {d * mm, target(d)});
  }
  const std::string set = fmt::format(
      "set xlabel 'd [mm]'\nset ylabel 'cumulative area fraction'\nset title 'grain size "
      "distribution'\nset xrange [{:.9g}:{:.9g}]\nset yrange [0:1.05]\nset grid\nset key top "
      "left box opaque\n",
      dmin * mm - 0.02 * (dmax - dmin) * mm, dmax * mm + 0.02 * (dmax - dmin) * mm);
  const std::string plot =
      fmt::format("plot datafile index 1 using 1:2 with lines lw 3 lc rgb '#e08214' title 'target "
                  "h(x), Voivret et al. 2007', datafile index 0 using 1:2 with steps lw 1.5 lc "
                  "rgb '#2d004b' title {}",
                  quote(fmt::format("sample ({} grains)", empirical.size())));
  render(f, str(b), set, plot);
}

void plot_lines(const std::vector<Line>& lines, const std::string& xlabel,
                const std::string& ylabel, const std::string& out_png, bool logx, bool logy,
                const std::string& title) {
  const char* who = "plot_lines";
  if (lines.empty()) throw InputError(fmt::format("{} '{}': no series to draw", who, out_png));
  for (const auto& l : lines) {
    if (l.x.size() != l.y.size() || l.x.empty())
      throw InputError(fmt::format("{}: series '{}' has {} x and {} y values; expected the same, "
                                   "non-zero number",
                                   who, l.title, l.x.size(), l.y.size()));
    // The style is pasted into the plot command: a ',' or ';' would start another command.
    if (l.style.empty() || l.style.find_first_of(",;\n\r#") != std::string::npos)
      throw InputError(fmt::format("{}: series '{}' has style '{}'; expected a gnuplot style "
                                   "such as 'lines' or 'linespoints pt 7'",
                                   who, l.title, l.style));
    for (std::size_t k = 0; k < l.x.size(); ++k)
      if ((logx && std::isfinite(l.x[k]) && !(l.x[k] > 0)) ||
          (logy && std::isfinite(l.y[k]) && !(l.y[k] > 0)))
        throw InputError(fmt::format("{}: series '{}' point {} is ({}, {}); a logarithmic axis "
                                     "needs values > 0",
                                     who, l.title, k, l.x[k], l.y[k]));
  }
  const OutputFiles f = prepare_output(out_png);
  fmt::memory_buffer b;
  std::string plot = "plot ";
  for (std::size_t s = 0; s < lines.size(); ++s) {
    if (s) end_block(b, "");
    fmt::format_to(std::back_inserter(b), "# series {}: {}\n", s, lines[s].title);
    for (std::size_t k = 0; k < lines[s].x.size(); ++k) row(b, {lines[s].x[k], lines[s].y[k]});
    plot += fmt::format("{}datafile index {} using 1:2 with {} lw 2 {}", s ? ", " : "", s,
                        lines[s].style,
                        lines[s].title.empty() ? std::string("notitle")
                                               : "title " + quote(lines[s].title));
  }
  std::string set = "set xlabel " + quote(xlabel) + "\nset ylabel " + quote(ylabel) + "\n" +
                    title_line(title) + "set grid\nset key box opaque\n";
  if (logx) set += "set logscale x\nset format x '%g'\n";
  if (logy) set += "set logscale y\nset format y '%g'\n";
  render(f, str(b), set, plot);
}

}  // namespace dem2d::plot
