#include "sample/sample_file.hpp"
#include "core/build_info.hpp"

#include "contact/contact_param_table.hpp"
#include "io/h5_file.hpp"
#include "io/xdmf.hpp"
#include "scene/closest_key.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dem2d::sample {

namespace {

const char* snap = "/snapshots/000000";

// The contact parameters a recipe holds: the rows of the laws the compression runs, normal
// and tangential (visco-elastic, no rolling law: compression_contact). The rolling rows do
// not change the sample, so two recipes that differ only there make the same sample.
bool in_recipe(const ContactParamRow& row) { return row.law != ContactLaw::rolling; }

// The numeric recipe fields by key; seed and placement are handled apart.
double* number_field(Recipe& r, const std::string& k) {
  if (k == "width") return &r.width;
  if (k == "height") return &r.height;
  if (k == "dmin") return &r.dmin;
  if (k == "dmax") return &r.dmax;
  if (k == "a") return &r.a;
  if (k == "b") return &r.b;
  if (k == "pressure") return &r.pressure;
  if (k == "initial_solid_fraction") return &r.initial_solid_fraction;
  if (k == "target_solid_fraction") return &r.target_solid_fraction;
  if (k == "density") return &r.density;
  if (k == "eps") return &r.eps;
  if (k == "unbalanced_tolerance") return &r.unbalanced_tolerance;
  if (k == "stress_tolerance") return &r.stress_tolerance;
  if (k == "max_time") return &r.max_time;
  if (k == "inertial_number") return &r.inertial_number;
  if (const ContactParamRow* row = find_contact_param(k); row && in_recipe(*row)) return &row->ref(r.contact);
  return nullptr;
}

std::vector<double> pick(const std::vector<ContactRecord>& cs, double (*f)(const ContactRecord&)) {
  std::vector<double> out;
  out.reserve(cs.size());
  for (const auto& c : cs) out.push_back(f(c));
  return out;
}

void need_dataset(const h5::File& f, const std::string& path, const std::string& what) {
  if (!f.exists(path))
    throw InputError(fmt::format("'{}': no {} ({}); is it a sample file written by dem2d prepare?",
                                 f.path(), path, what));
}

}  // namespace

const std::vector<std::string>& recipe_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {
        "width", "height", "dmin", "dmax", "a", "b", "pressure", "seed", "placement",
        "initial_solid_fraction", "target_solid_fraction", "density", "eps",
        "unbalanced_tolerance", "stress_tolerance", "max_time", "inertial_number"};
    for (const auto& row : contact_param_table())
      if (in_recipe(row)) k.push_back(row.key);
    return k;
  }();
  return keys;
}

bool same_recipe(const Recipe& a, const Recipe& b) {
  if (a.seed != b.seed || a.placement != b.placement) return false;
  Recipe ra = a, rb = b;  // number_field hands out pointers into a mutable recipe
  for (const auto& k : recipe_keys())
    if (k != "seed" && k != "placement" && *number_field(ra, k) != *number_field(rb, k)) return false;
  return true;
}

Recipe parse_recipe_toml(const std::string& text, const std::string& source, const Recipe& base) {
  toml::table t;
  try {
    t = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", source, e.source().begin.line, e.source().begin.column,
                                 e.description()));
  }
  Recipe r = base;
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    if (k == "placement") {
      auto s = node.value<std::string>();
      if (!s) throw InputError(fmt::format("{}: placement must be a string, \"grid\" or \"random\"", source));
      r.placement = *s;
      continue;
    }
    if (k == "seed") {
      auto v = node.value<std::int64_t>();
      if (!v || *v < 0 || !node.is_integer())
        throw InputError(fmt::format("{}: seed must be a whole number >= 0", source));
      r.seed = static_cast<unsigned long>(*v);
      continue;
    }
    double* d = number_field(r, k);
    if (!d) {
      const std::string hint = closest_key(k, recipe_keys());
      throw InputError(fmt::format("{}: unknown recipe key '{}'{}; the keys are: {}", source, k,
                                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                                   fmt::join(recipe_keys(), ", ")));
    }
    auto v = node.value<double>();
    if (!v || !(node.is_integer() || node.is_floating_point()))
      throw InputError(fmt::format("{}: {} must be a number", source, k));
    *d = *v;
  }
  validate(r);
  return r;
}

Recipe read_recipe_toml(const std::string& path, const Recipe& base) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot open recipe file '{}': no such file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_recipe_toml(ss.str(), path, base);
}

Recipe read_recipe_attributes(const std::string& path) {
  auto f = h5::File::open_ro(path);
  if (!f.exists("/sample"))
    throw InputError(fmt::format("'{}' is not a sample file: no /sample group (write one with dem2d prepare)", path));
  Recipe r;
  for (const auto& k : recipe_keys()) {
    if (!f.has_attr("/sample", k))
      throw InputError(fmt::format("'{}': /sample has no attribute '{}' (a recipe field)", path, k));
    if (k == "seed") r.seed = static_cast<unsigned long>(f.attr_int("/sample", k));
    else if (k == "placement") r.placement = f.attr_string("/sample", k);
    else *number_field(r, k) = f.attr_double("/sample", k);
  }
  return r;
}

void save_sample(const std::string& path, const Prepared& p) {
  const Grains& g = p.grains;
  const std::size_t n = g.size();
  if (p.walls.size() != 4)
    throw InputError(fmt::format("save_sample '{}': {} walls; expected 4 (left, right, bottom, top)", path, p.walls.size()));
  {
    auto f = h5::File::create(path);
    f.set_attr("/", "program", "dem2d");
    f.set_attr("/", "version", std::string(build_version()));
    f.set_attr("/", "git_commit", std::string(build_commit()));
    f.set_attr("/", "file_kind", "sample");
    f.set_attr("/", "n_grains", (long long)n);

    // The snapshot, as run/simulation.cpp writes one (plus fx, fy, torque for the round trip).
    const std::string base = snap;
    f.ensure_group(base);
    f.set_attr(base, "time", p.sim_time);
    f.set_attr(base, "step", p.steps);
    f.write(base + "/x", g.x); f.write(base + "/y", g.y); f.write(base + "/r", g.r);
    f.write(base + "/vx", g.vx); f.write(base + "/vy", g.vy); f.write(base + "/omega", g.omega);
    f.write(base + "/theta", g.theta); f.write(base + "/rot_accum", g.rot_accum);
    f.write(base + "/fx", g.fx); f.write(base + "/fy", g.fy); f.write(base + "/torque", g.torque);
    f.write(base + "/group", std::vector<std::int32_t>(g.group.begin(), g.group.end()));
    std::vector<double> fn_sum(n, 0.0);
    std::vector<std::int32_t> ci, cj;
    std::vector<std::uint8_t> sl;
    for (const auto& c : p.contacts) {
      ci.push_back(c.i); cj.push_back(c.j); sl.push_back(c.slipping);
      fn_sum[std::size_t(c.i)] += c.fn;
      if (c.j >= 0) fn_sum[std::size_t(c.j)] += c.fn;
    }
    f.write(base + "/fn_sum", fn_sum);
    const std::string cb = base + "/contacts";
    f.ensure_group(cb);
    f.write(cb + "/i", ci); f.write(cb + "/j", cj);
    f.write(cb + "/fn", pick(p.contacts, [](const ContactRecord& c) { return c.fn; }));
    f.write(cb + "/ft", pick(p.contacts, [](const ContactRecord& c) { return c.ft; }));
    f.write(cb + "/nx", pick(p.contacts, [](const ContactRecord& c) { return c.normal.x(); }));
    f.write(cb + "/ny", pick(p.contacts, [](const ContactRecord& c) { return c.normal.y(); }));
    f.write(cb + "/px", pick(p.contacts, [](const ContactRecord& c) { return c.point.x(); }));
    f.write(cb + "/py", pick(p.contacts, [](const ContactRecord& c) { return c.point.y(); }));
    f.write(cb + "/delta", pick(p.contacts, [](const ContactRecord& c) { return c.delta; }));
    f.write(cb + "/slip", sl);
    std::vector<double> wa, wb, walls, force, vmax;
    std::vector<double> ncont;
    for (const auto& w : p.walls) {
      wa.insert(wa.end(), {w.a.x(), w.a.y()});
      wb.insert(wb.end(), {w.b.x(), w.b.y()});
      walls.insert(walls.end(), {w.a.x(), w.a.y(), w.b.x(), w.b.y()});
      force.insert(force.end(), {w.force.x(), w.force.y()});
      vmax.push_back(w.servo.max_speed);
      ncont.push_back(double(w.n_contacts));
    }
    f.write(base + "/wall_a", wa, 2);
    f.write(base + "/wall_b", wb, 2);

    // The sample: walls, sizes, recipe, results.
    f.ensure_group("/sample");
    f.write("/sample/walls", walls, 4);
    f.write("/sample/wall_force", force, 2);
    f.write("/sample/diameters", p.diameters);
    const Recipe& r = p.recipe;
    Recipe rr = r;
    for (const auto& k : recipe_keys()) {
      if (k == "seed") f.set_attr("/sample", k, (long long)r.seed);
      else if (k == "placement") f.set_attr("/sample", k, r.placement);
      else f.set_attr("/sample", k, *number_field(rr, k));
    }
    f.set_attr("/sample", "porosity", p.porosity);
    f.set_attr("/sample", "void_ratio", p.void_ratio);
    f.set_attr("/sample", "coordination", p.coordination);
    f.set_attr("/sample", "coordination_mech", p.coordination_mech);
    f.set_attr("/sample", "ks_distance", p.ks_distance);
    f.set_attr("/sample", "sim_time", p.sim_time);
    f.set_attr("/sample", "wall_s", p.wall_s);
    f.set_attr("/sample", "steps", p.steps);
    f.set_attr("/sample", "dt", p.dt);
    f.set_attr("/sample", "unbalanced", p.unbalanced);
    f.set_attr("/sample", "rattlers", (long long)p.rattlers);
    f.set_attr("/sample", "wall_stress", p.wall_stress);
    f.set_attr("/sample", "wall_max_speed", vmax);
    f.set_attr("/sample", "wall_n_contacts", ncont);
    f.set_attr("/sample", "servo_alpha", p.walls[0].servo.alpha);
    f.set_attr("/sample", "box", std::vector<double>{p.walls[wall_left].a.x(), p.walls[wall_right].a.x(),
                                                     p.walls[wall_bottom].a.y(), p.walls[wall_top].a.y()});
    f.flush();
  }
  namespace fs = std::filesystem;
  const std::string xdmf = fs::path(path).replace_extension(".xdmf").string();
  h5::write_xdmf(path, xdmf, {h5::XdmfSnapshot{snap, p.sim_time, n}});
}

Prepared load_sample(const std::string& path) {
  Prepared p;
  p.recipe = read_recipe_attributes(path);
  const Recipe& r = p.recipe;
  auto f = h5::File::open_ro(path);
  const std::string base = snap;
  for (const char* d : {"x", "y", "r", "vx", "vy", "omega", "theta", "rot_accum", "fx", "fy", "torque", "group"})
    need_dataset(f, base + "/" + d, "grain data");
  const auto rad = f.read_doubles(base + "/r");
  const std::size_t n = rad.size();
  h5::require_finite(f, base + "/r", rad);
  Grains& g = p.grains;
  g.resize(n);
  for (std::size_t k = 0; k < n; ++k) g.set_disk(k, rad[k], r.density);  // as build_world does
  const std::string per_grain = "one per grain, as " + base + "/r";
  auto get = [&](const char* name, std::vector<double>& dst) {
    dst = h5::read_doubles_n(f, base + "/" + name, n, per_grain);
    h5::require_finite(f, base + "/" + name, dst);
  };
  get("x", g.x); get("y", g.y); get("vx", g.vx); get("vy", g.vy); get("omega", g.omega);
  get("theta", g.theta); get("rot_accum", g.rot_accum); get("fx", g.fx); get("fy", g.fy);
  get("torque", g.torque);
  const auto grp = h5::read_ints_n(f, base + "/group", n, per_grain);
  for (std::size_t k = 0; k < n; ++k) g.group[k] = index_t(grp[k]);

  const std::string cb = base + "/contacts";
  for (const char* d : {"i", "j", "fn", "ft", "nx", "ny", "px", "py", "delta", "slip"})
    need_dataset(f, cb + "/" + d, "contact data");
  // every contact array has the length of contacts/i
  const auto ci = f.read_ints(cb + "/i");
  const std::size_t nc = ci.size();
  const std::string per_contact = "one per contact, as " + cb + "/i";
  const auto cj = h5::read_ints_n(f, cb + "/j", nc, per_contact), sl = h5::read_ints_n(f, cb + "/slip", nc, per_contact);
  const auto fn = h5::read_doubles_n(f, cb + "/fn", nc, per_contact), ft = h5::read_doubles_n(f, cb + "/ft", nc, per_contact);
  const auto nx = h5::read_doubles_n(f, cb + "/nx", nc, per_contact), ny = h5::read_doubles_n(f, cb + "/ny", nc, per_contact);
  const auto px = h5::read_doubles_n(f, cb + "/px", nc, per_contact), py = h5::read_doubles_n(f, cb + "/py", nc, per_contact);
  const auto dl = h5::read_doubles_n(f, cb + "/delta", nc, per_contact);
  for (std::size_t c = 0; c < ci.size(); ++c) {
    ContactRecord rec;
    rec.i = index_t(ci[c]); rec.j = index_t(cj[c]);
    if (rec.i < 0 || std::size_t(rec.i) >= n || (rec.j >= 0 && std::size_t(rec.j) >= n))
      throw InputError(fmt::format("'{}': contact {} names grains {} and {}, the file has {}", path, c, rec.i, rec.j, n));
    rec.normal = Vec2(nx[c], ny[c]);
    rec.point = Vec2(px[c], py[c]);
    const Vec2 xi(g.x[rec.i], g.y[rec.i]);
    // as World::contact_records builds it
    rec.branch = rec.j >= 0 ? Vec2(Vec2(g.x[rec.j], g.y[rec.j]) - xi) : Vec2(rec.point - xi);
    rec.delta = dl[c]; rec.fn = fn[c]; rec.ft = ft[c]; rec.slipping = sl[c] != 0;
    p.contacts.push_back(rec);
  }

  need_dataset(f, "/sample/walls", "wall segments");
  const auto walls = f.read_doubles("/sample/walls"), force = f.read_doubles("/sample/wall_force");
  const auto vmax = f.attr_doubles("/sample", "wall_max_speed");
  const auto ncont = f.attr_doubles("/sample", "wall_n_contacts");
  const double alpha = f.attr_double("/sample", "servo_alpha");
  if (walls.size() != 16 || force.size() != 8 || vmax.size() != 4 || ncont.size() != 4)
    throw InputError(fmt::format("'{}': /sample/walls must hold 4 walls (4 x 4 values)", path));
  for (int k = 0; k < 4; ++k) {
    const WallSpec ws = box_wall_spec(k, Vec2(walls[4 * k], walls[4 * k + 1]), Vec2(walls[4 * k + 2], walls[4 * k + 3]),
                                      r, vmax[k], alpha);
    Wall w;  // as build_world makes one from its spec
    w.name = ws.name; w.a = w.a0 = ws.a; w.b = w.b0 = ws.b;
    w.params = ws.contact; w.motion = ws.motion; w.servo = ws.servo;
    w.force = Vec2(force[2 * k], force[2 * k + 1]);
    w.n_contacts = int(ncont[k]);
    p.walls.push_back(w);
  }
  p.diameters = h5::read_doubles_n(f, "/sample/diameters", n, "one per grain, as " + base + "/r");
  p.porosity = f.attr_double("/sample", "porosity");
  p.void_ratio = f.attr_double("/sample", "void_ratio");
  p.coordination = f.attr_double("/sample", "coordination");
  p.coordination_mech = f.attr_double("/sample", "coordination_mech");
  p.ks_distance = f.attr_double("/sample", "ks_distance");
  p.sim_time = f.attr_double("/sample", "sim_time");
  p.wall_s = f.attr_double("/sample", "wall_s");
  p.steps = f.attr_int("/sample", "steps");
  p.dt = f.attr_double("/sample", "dt");
  p.unbalanced = f.attr_double("/sample", "unbalanced");
  p.rattlers = std::size_t(f.attr_int("/sample", "rattlers"));
  p.wall_stress = f.attr_doubles("/sample", "wall_stress");
  return p;
}

}  // namespace dem2d::sample
