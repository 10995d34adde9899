// dem2d plot FILE.h5 --what grains|chains|rose|rose_force|gsd --out FILE.png [--snapshot K]
// Pictures of a sample file (dem2d prepare) or of any run output: both hold snapshots with
// x, y, r, rot_accum, contacts/{i,j,fn,ft,nx,ny,px,py} and wall_a/wall_b (n x 2), see
// run/simulation.cpp write_snapshot and sample/sample_file.hpp.
#include "cli/commands.hpp"
#include "io/h5_file.hpp"
#include "measure/contact_orientation.hpp"
#include "plot/pictures.hpp"
#include "sample/voivret_psd.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <algorithm>
#include <memory>

namespace dem2d::cli {

namespace {

struct PlotArgs {
  std::string file, what = "grains", out, title;
  int snapshot = -1;
  int bins = 18;
  double dmin = 0, dmax = 0, a = 0, b = 0;
};

struct SnapshotData {
  std::string group;
  double time = 0;
  Grains g;
  std::vector<ContactRecord> contacts;
  std::vector<plot::WallLine> walls;
};

SnapshotData read_snapshot(const std::string& path, int index) {
  auto f = h5::File::open_ro(path);
  if (!f.exists("/snapshots"))
    throw InputError(fmt::format("plot: '{}' has no /snapshots group (is it a dem2d run output or sample file?)", path));
  const auto snaps = f.children("/snapshots");
  if (snaps.empty()) throw InputError(fmt::format("plot: '{}' holds no snapshot yet", path));
  const int n_snaps = int(snaps.size());
  const int k = index < 0 ? n_snaps - 1 : index;
  if (k >= n_snaps)
    throw InputError(fmt::format("plot: --snapshot {}, but '{}' holds {} snapshot(s) (0 to {})", index, path,
                                 n_snaps, n_snaps - 1));
  SnapshotData s;
  s.group = "/snapshots/" + snaps[std::size_t(k)];
  if (f.has_attr(s.group, "time")) s.time = f.attr_double(s.group, "time");
  for (const char* d : {"x", "y", "r"})
    if (!f.exists(s.group + "/" + d))
      throw InputError(fmt::format("plot: '{}': {} has no dataset '{}'", path, s.group, d));
  Grains& g = s.g;
  // Every array is checked against the one it goes with before any index is used.
  g.x = f.read_doubles(s.group + "/x");
  const std::size_t n = g.x.size();
  const std::string per_grain = "one per grain, as " + s.group + "/x";
  g.y = h5::read_doubles_n(f, s.group + "/y", n, per_grain);
  g.r = h5::read_doubles_n(f, s.group + "/r", n, per_grain);
  g.rot_accum = f.exists(s.group + "/rot_accum") ? h5::read_doubles_n(f, s.group + "/rot_accum", n, per_grain)
                                                 : std::vector<double>(n, 0.0);
  for (const char* d : {"x", "y", "r"}) h5::require_finite(f, s.group + "/" + d, d[0] == 'x' ? g.x : d[0] == 'y' ? g.y : g.r);
  const std::string cb = s.group + "/contacts";
  if (f.exists(cb + "/i")) {
    for (const char* d : {"j", "fn", "ft", "nx", "ny", "px", "py"})
      if (!f.exists(cb + "/" + d))
        throw InputError(fmt::format("plot: '{}': {} has contacts/i but no dataset contacts/{}", path, s.group, d));
    const auto ci = f.read_ints(cb + "/i");
    const std::size_t nc = ci.size();
    const std::string per_contact = "one per contact, as " + cb + "/i";
    const auto cj = h5::read_ints_n(f, cb + "/j", nc, per_contact);
    const auto fn = h5::read_doubles_n(f, cb + "/fn", nc, per_contact), ft = h5::read_doubles_n(f, cb + "/ft", nc, per_contact);
    const auto nx = h5::read_doubles_n(f, cb + "/nx", nc, per_contact), ny = h5::read_doubles_n(f, cb + "/ny", nc, per_contact);
    const auto px = h5::read_doubles_n(f, cb + "/px", nc, per_contact), py = h5::read_doubles_n(f, cb + "/py", nc, per_contact);
    for (std::size_t c = 0; c < ci.size(); ++c) {
      ContactRecord r;
      r.i = index_t(ci[c]); r.j = index_t(cj[c]);
      if (r.i < 0 || std::size_t(r.i) >= n || (r.j >= 0 && std::size_t(r.j) >= n))
        throw InputError(fmt::format("plot: '{}': contact {} names grains {} and {}, the snapshot has {}", path, c,
                                     r.i, r.j, n));
      r.fn = fn[c]; r.ft = ft[c];
      r.normal = Vec2(nx[c], ny[c]);
      r.point = Vec2(px[c], py[c]);
      const Vec2 xi(g.x[r.i], g.y[r.i]);
      r.branch = r.j >= 0 ? Vec2(Vec2(g.x[r.j], g.y[r.j]) - xi) : Vec2(r.point - xi);
      s.contacts.push_back(r);
    }
  }
  if (f.exists(s.group + "/wall_a") && f.exists(s.group + "/wall_b")) {
    const auto wa = f.read_doubles(s.group + "/wall_a");
    if (wa.size() % 2 != 0)
      throw InputError(fmt::format("plot: '{}': dataset '{}/wall_a' has {} values, expected 2 per wall (x, y)", path,
                                   s.group, wa.size()));
    const auto wb = h5::read_doubles_n(f, s.group + "/wall_b", wa.size(), "2 per wall, as " + s.group + "/wall_a");
    for (std::size_t k2 = 0; k2 + 1 < wa.size(); k2 += 2)
      s.walls.push_back({Vec2(wa[k2], wa[k2 + 1]), Vec2(wb[k2], wb[k2 + 1])});
  }
  return s;
}

// Wall segments cut to the grains' extent plus a margin (Liang-Barsky): a sample's walls
// reach well past the corners (sample/isotropic_compression.cpp) and would otherwise shrink
// the grains to a corner of the picture. A wall wholly outside that frame is drawn whole.
std::vector<plot::WallLine> walls_near_grains(const SnapshotData& s) {
  const Grains& g = s.g;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, rmax = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    x0 = std::min(x0, g.x[k] - g.r[k]); x1 = std::max(x1, g.x[k] + g.r[k]);
    y0 = std::min(y0, g.y[k] - g.r[k]); y1 = std::max(y1, g.y[k] + g.r[k]);
    rmax = std::max(rmax, g.r[k]);
  }
  const double m = std::max(3 * rmax, 0.05 * std::max(x1 - x0, y1 - y0));
  x0 -= m; x1 += m; y0 -= m; y1 += m;
  std::vector<plot::WallLine> out;
  for (const auto& w : s.walls) {
    const Vec2 d = w.b - w.a;
    double t0 = 0, t1 = 1;
    bool inside = true;
    auto clip = [&](double p, double q) {  // p t <= q
      if (p == 0) { inside = inside && q >= 0; return; }
      const double t = q / p;
      if (p < 0) t0 = std::max(t0, t); else t1 = std::min(t1, t);
    };
    clip(-d.x(), w.a.x() - x0); clip(d.x(), x1 - w.a.x());
    clip(-d.y(), w.a.y() - y0); clip(d.y(), y1 - w.a.y());
    if (inside && t0 < t1) out.push_back({Vec2(w.a + t0 * d), Vec2(w.a + t1 * d)});
    else out.push_back(w);
  }
  return out;
}

// Voivret parameters: the options, else the sample's recipe (/sample attributes).
sample::VoivretPsd gsd_params(const std::string& path, const PlotArgs& a) {
  auto f = h5::File::open_ro(path);
  auto get = [&](const char* key, double given) {
    if (given > 0) return given;
    if (f.has_attr("/sample", key)) return f.attr_double("/sample", key);
    throw InputError(fmt::format("plot --what gsd: '{}' is not a sample file (no /sample attribute '{}'); give "
                                 "--dmin, --dmax (and --a, --b if not 1) of the target distribution",
                                 path, key));
  };
  sample::VoivretPsd p{get("dmin", a.dmin), get("dmax", a.dmax), 1.0, 1.0};
  p.a = a.a > 0 ? a.a : (f.has_attr("/sample", "a") ? f.attr_double("/sample", "a") : 1.0);
  p.b = a.b > 0 ? a.b : (f.has_attr("/sample", "b") ? f.attr_double("/sample", "b") : 1.0);
  p.validate();
  return p;
}

}  // namespace

void add_plot(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  auto* sub = app.add_subcommand("plot", "draw a picture of a sample file or of a run output's snapshot (PNG, with "
                                         "an SVG, the data and the gnuplot script beside it)");
  sub->add_option("file", a->file, "HDF5 file (dem2d prepare or dem2d run output)")->required();
  sub->add_option("--what", a->what,
                  "grains (coloured by accumulated rotation), chains (force chains), rose (contact normal "
                  "counts), rose_force (mean normal force per direction), gsd (grain size distribution)")
      ->check(CLI::IsMember({"grains", "chains", "rose", "rose_force", "gsd"}));
  sub->add_option("--out,-o", a->out, "picture to write (.png)")->required();
  sub->add_option("--snapshot", a->snapshot, "snapshot index (default: the last)");
  sub->add_option("--bins", a->bins, "rose: number of bins over 0-180 deg (default 18: 10 deg, thesis Figs. 4.8-4.9)");
  sub->add_option("--title", a->title, "picture title (grains, chains)");
  sub->add_option("--dmin", a->dmin, "gsd: smallest diameter of the target [m] (default: the sample's recipe)");
  sub->add_option("--dmax", a->dmax, "gsd: largest diameter of the target [m]");
  sub->add_option("--a", a->a, "gsd: Voivret shape parameter a");
  sub->add_option("--b", a->b, "gsd: Voivret shape parameter b");
  sub->callback([a]() {
    const SnapshotData s = read_snapshot(a->file, a->snapshot);
    plot::PictureOptions opt;
    opt.title = a->title.empty() ? fmt::format("{} {} (t = {:.6g} s)", a->file, s.group, s.time) : a->title;
    const std::vector<plot::WallLine> walls = s.g.size() ? walls_near_grains(s) : s.walls;
    if (a->what == "grains") {
      // No rotation at all (a frictionless sample): plain grains, not a blank colour scale.
      bool turned = false;
      for (double v : s.g.rot_accum) turned = turned || v != 0.0;
      if (!turned) opt.colour_by = "none";
      plot::plot_grains(s.g, walls, a->out, opt);
    } else if (a->what == "chains") {
      plot::plot_force_chains(s.g, s.contacts, walls, a->out, opt);
    } else if (a->what == "rose" || a->what == "rose_force") {
      const measure::Rose r = measure::rose(s.contacts, a->bins, false);
      const bool force = a->what == "rose_force";
      std::vector<double> v;
      for (std::size_t k = 0; k < r.count.size(); ++k) v.push_back(force ? r.mean_fn[k] : double(r.count[k]));
      std::size_t total = 0;
      for (auto c : r.count) total += c;
      plot::plot_rose(r.bin_lo_deg, v, a->out,
                      force ? fmt::format("mean normal force per direction [N/m] ({} grain-grain contacts)", total)
                            : fmt::format("grain-grain contacts per direction ({} contacts)", total));
    } else {
      const sample::VoivretPsd psd = gsd_params(a->file, *a);
      std::vector<double> d;
      for (double r : s.g.r) d.push_back(2.0 * r);
      plot::plot_gsd(sample::empirical_cumulative(d), [psd](double x) { return psd.cumulative_area_fraction(x); },
                     psd.dmin, psd.dmax, a->out);
    }
    fmt::print("written: {}\n", a->out);
  });
}

}  // namespace dem2d::cli
