// Simulation's checkpoint: what a run was made from (inputs_hash), the checkpoint written
// whole before it replaces the last one, every check made before a resume, the load, and
// resume itself (docs/running.md, "Resume"). Its tables: run/checkpoint_columns.hpp.
#include "run/checkpoint.hpp"
#include "core/fnv1a.hpp"
#include "run/checkpoint_checksum.hpp"
#include "run/checkpoint_columns.hpp"
#include "run/simulation.hpp"
#include "scene/scene_toml.hpp"
#include "world/neighbour_update.hpp"
#include <fmt/format.h>

namespace dem2d {

namespace {

std::string group_checksum(const h5::File& f, const std::string& c) { return checkpoint_checksum(f, c); }

std::size_t total(const std::vector<std::size_t>& d) {
  std::size_t n = 1;
  for (auto x : d) n *= x;
  return n;
}

std::string shape(const std::vector<std::size_t>& d) { return fmt::format("[{}]", fmt::join(d, " x ")); }

}  // namespace

std::string complete_checkpoint(const h5::File& f) {
  const std::string file = f.path();
  if (f.has_attr("/", "complete") && f.attr_int("/", "complete") == 1)
    throw InputError(fmt::format("'{}' holds a completed run (attribute complete = 1): there is nothing to resume; to "
                                 "redo it, run the scene again with --overwrite",
                                 file));
  std::string c, why;
  for (const std::string cand : {"/checkpoint", "/checkpoint_new"}) {
    if (!f.exists(cand)) continue;
    if (!f.has_attr(cand, "checksum")) {
      why += fmt::format("; {} has no completion mark (the run was killed while writing it)", cand);
      continue;
    }
    std::string sum;
    try {
      sum = group_checksum(f, cand);
    } catch (const InputError& e) {
      why += fmt::format("; {} cannot be read whole: {}", cand, e.what());
      continue;
    }
    const std::string stored = f.attr_string(cand, "checksum");
    if (sum != stored) {
      why += fmt::format("; {} does not match its checksum (stored {}, computed {}): it was changed after it was "
                         "written",
                         cand, stored, sum);
      continue;
    }
    c = cand;
    break;
  }
  if (c.empty())
    throw InputError(fmt::format("'{}': no complete checkpoint to resume from{}", file,
                                 why.empty() ? " (write one with --checkpoint-every T, or stop a run with Ctrl-C)" : why));
  return c;
}

// What the run was made from: the scene's parameters (with overrides) and the grains it
// built (radii, masses, groups, materials, walls), so a resume refuses a checkpoint whose
// scene or grains.file sample has changed since.
std::uint64_t Simulation::inputs_hash() const {
  std::uint64_t h = fnv1a_basis;
  for (const auto& [k, v] : scene_.flat_parameters) {
    const std::string kv = fmt::format("{}={};", k, v);
    h = fnv1a(h, kv.data(), kv.size());
  }
  const Grains& g = world_.g;
  const std::size_t n = g.size(), nw = world_.walls.size();
  h = fnv1a(h, &n, sizeof n);
  h = fnv1a(h, &nw, sizeof nw);
  for (const auto* v : {&g.r, &g.mass, &g.inv_mx, &g.inv_my, &g.inv_i}) h = fnv1a(h, v->data(), v->size() * sizeof(double));
  h = fnv1a(h, g.group.data(), g.group.size() * sizeof(g.group[0]));
  h = fnv1a(h, world_.material.data(), world_.material.size() * sizeof(world_.material[0]));
  return h;
}

// A checkpoint is written whole into /checkpoint_new, flushed, marked complete with its
// checksum, flushed again, and only then swapped in for /checkpoint: a kill at any moment
// leaves at least one complete, verifiable checkpoint or none (docs/running.md, "Resume").
void Simulation::write_checkpoint() {
  if (!out_) return;
  check_disk_space();
  auto& f = *out_;
  const std::string fresh = "/checkpoint_new";
  write_checkpoint_group(f, fresh);
  f.set_attr(fresh, "inputs_hash", fmt::format("{:016x}", inputs_hash_));
  f.flush();
  f.set_attr(fresh, "checksum", group_checksum(f, fresh));
  f.flush();
  f.remove("/checkpoint");
  f.move(fresh, "/checkpoint");
  f.flush();
}

// Everything the next step reads, so a resumed run gives the same bits.
void Simulation::write_checkpoint_group(h5::File& f, const std::string& c) {
  f.remove(c);
  f.ensure_group(c);
  const World& w = world_;
  f.set_attr(c, "t", w.t);
  f.set_attr(c, "step", (long long)w.step);
  f.set_attr(c, "stage", (long long)stage_);
  f.set_attr(c, "stage_start_step", (long long)stage_start_step_);
  f.set_attr(c, "stage_started", (long long)stage_started_);
  f.set_attr(c, "work_walls", w.work_walls);
  f.set_attr(c, "rebuilds", (long long)w.rebuilds);
  f.set_attr(c, "energy0", energy0_);
  f.set_attr(c, "energy0_set", (long long)energy0_set_);
  f.set_attr(c, "snapshots", (long long)snapshots_);
  f.set_attr(c, "next_snapshot_step", (long long)next_snapshot_step_);
  f.set_attr(c, "next_checkpoint_step", (long long)next_checkpoint_step_);
  f.set_attr(c, "gravity", std::vector<double>{w.gravity.x(), w.gravity.y()});
  if (!ramp_from_.empty()) f.set_attr(c, "ramp_from", ramp_from_);
  std::vector<double> next, rows;
  for (const auto& p : probes_) {
    next.push_back(double(p.next_step));
    rows.push_back(double(f.series_rows("/series/" + p.spec.name)));
  }
  f.set_attr(c, "probe_next_step", next);
  f.set_attr(c, "probe_rows", rows);
  const Grains& g = w.g;
  f.write(c + "/x", g.x); f.write(c + "/y", g.y); f.write(c + "/theta", g.theta);
  f.write(c + "/vx", g.vx); f.write(c + "/vy", g.vy); f.write(c + "/omega", g.omega);
  f.write(c + "/rot_accum", g.rot_accum);
  f.write(c + "/ax", w.ax); f.write(c + "/ay", w.ay); f.write(c + "/alpha", w.alpha);
  f.write(c + "/x_ref", w.x_ref); f.write(c + "/y_ref", w.y_ref);
  f.write(c + "/body_ax", w.body_ax); f.write(c + "/body_ay", w.body_ay);
  f.write(c + "/pair_i", std::vector<std::int32_t>(w.pairs.i.begin(), w.pairs.i.end()));
  f.write(c + "/pair_j", std::vector<std::int32_t>(w.pairs.j.begin(), w.pairs.j.end()));
  f.write(c + "/pair_ds", w.cg.ds);
  f.write(c + "/pair_theta", w.cg.theta);
  f.write(c + "/wall_grain", std::vector<std::int32_t>(w.wgrain.begin(), w.wgrain.end()));
  f.write(c + "/wall_index", std::vector<std::int32_t>(w.wwall.begin(), w.wwall.end()));
  f.write(c + "/wall_ds", w.cw.ds);
  f.write(c + "/wall_theta", w.cw.theta);
  if (!w.bonds.empty()) {  // the bonds (world/bonds.hpp): which, their rest state, the shear spring
    f.write(c + "/bond_i", std::vector<std::int32_t>(w.bonds.i.begin(), w.bonds.i.end()));
    f.write(c + "/bond_j", std::vector<std::int32_t>(w.bonds.j.begin(), w.bonds.j.end()));
    f.write(c + "/bond_rest", w.bonds.rest);
    f.write(c + "/bond_theta0", w.bonds.theta0);
    f.write(c + "/bond_ds", w.bonds.ds);
  }
  // named columns, read back by name (run/checkpoint_columns.hpp)
  write_named_rows(f, c + "/pair_params", contact_param_rows(w.pair_params));
  if (!w.walls.empty()) write_named_rows(f, c + "/walls", wall_rows(w));
}

// The checkpoint group to resume from, after every check that can be made before the state
// is touched: a completion mark whose checksum matches, the inputs it was made from, every
// dataset's shape and type class against those this scene's world writes, indices in range, and no more
// series rows or snapshots counted than the file holds (docs/running.md, "Resume").
std::string Simulation::verified_checkpoint(h5::File& f) {
  const std::string file = f.path();
  const std::string c = complete_checkpoint(f);
  const std::string want = fmt::format("{:016x}", inputs_hash_);
  const std::string made = f.has_attr(c, "inputs_hash") ? f.attr_string(c, "inputs_hash") : std::string("none");
  if (made != want)
    throw InputError(fmt::format("'{}': the checkpoint was made from other inputs than those read now (hash {} against "
                                 "{}): the scene, an override{} changed since the run began; resume with the inputs it "
                                 "was made from, or start the run again",
                                 file, made, want,
                                 scene_.grains.snapshot_file.empty()
                                     ? std::string()
                                     : " or the grains.file sample '" + scene_.grains.snapshot_file + "'"));
  // The layout this scene's world writes, in memory, is the reference for every shape.
  auto ref = h5::File::create_in_memory(file + " (checkpoint layout)");
  ref.ensure_group("/series");
  for (const auto& p : probes_) ref.series_create("/series/" + p.spec.name, p.columns);
  write_checkpoint_group(ref, "/ref");
  const std::size_t n = world_.n_grains();
  const std::string explain = fmt::format("as the scene's {} grains, {} walls and {} materials give", n,
                                          world_.walls.size(), world_.n_materials);
  for (const char* d : {"pair_i", "wall_grain"})
    if (!f.exists(c + "/" + d)) throw InputError(fmt::format("'{}': the checkpoint has no dataset '{}/{}'", file, c, d));
  const std::size_t np = total(f.dims(c + "/pair_i")), nwc = total(f.dims(c + "/wall_grain"));
  const std::size_t ref_np = total(ref.dims("/ref/pair_i")), ref_nwc = total(ref.dims("/ref/wall_grain"));
  for (const auto& d : ref.children("/ref")) {
    const std::string sp = c + "/" + d;
    if (!f.exists(sp)) throw InputError(fmt::format("'{}': the checkpoint has no dataset '{}'", file, sp));
    const auto ds = f.dims(sp), dr = ref.dims("/ref/" + d);
    // a float where an integer belongs (or the reverse) of the right length would be read
    // through a conversion and resumed as another state
    const std::string tf = f.type_class(sp), tr = ref.type_class("/ref/" + d);
    if (tf != tr)
      throw InputError(fmt::format("'{}': dataset '{}' is {}, expected {} (the type this scene's checkpoint writes)",
                                   file, sp, tf, tr));
    const bool per_pair = d.rfind("pair_", 0) == 0 && d != "pair_params";
    const bool per_wall_contact = d.rfind("wall_", 0) == 0;
    if (per_pair || per_wall_contact) {
      // one row per candidate pair (as pair_i) or per wall contact (as wall_grain); an array
      // the model keeps no history in is empty
      const std::size_t cols = dr.size() == 2 ? dr[1] : 1, count = per_pair ? np : nwc;
      const bool known = (per_pair ? ref_np : ref_nwc) > 0, active = total(dr) > 0;
      const std::size_t got = total(ds);
      const bool ok = known ? got == (active ? count * cols : 0) : (got == count * cols || got == 0);
      if (!ok)
        throw InputError(fmt::format("'{}': dataset '{}' has {} values, expected {} ({} as {}/{})", file, sp, got,
                                     known && !active ? 0 : count * cols, cols == 1 ? "one" : std::to_string(cols),
                                     c, per_pair ? "pair_i" : "wall_grain"));
    } else if (ds != dr) {
      throw InputError(fmt::format("'{}': dataset '{}' has shape {}, expected {} ({})", file, sp, shape(ds), shape(dr),
                                   explain));
    }
  }
  for (const auto& a : ref.attr_names("/ref")) {
    if (!f.has_attr(c, a)) throw InputError(fmt::format("'{}': the checkpoint '{}' has no attribute '{}'", file, c, a));
    const auto want_n = ref.attr_doubles("/ref", a).size(), got_n = f.attr_doubles(c, a).size();
    if (want_n != got_n)
      throw InputError(fmt::format("'{}': attribute '{}' of '{}' has {} values, expected {} ({} probes)", file, a, c,
                                   got_n, want_n, probes_.size()));
  }
  auto in_range = [&](const char* d, long long hi, const char* what) {
    const auto v = f.read_ints(c + "/" + d);
    for (std::size_t k = 0; k < v.size(); ++k)
      if (v[k] < 0 || v[k] >= hi)
        throw InputError(fmt::format("'{}': {}/{}[{}] = {}, expected a {} index from 0 to {}", file, c, d, k, v[k],
                                     what, hi - 1));
  };
  in_range("pair_i", (long long)n, "grain");
  in_range("pair_j", (long long)n, "grain");
  in_range("wall_grain", (long long)n, "grain");
  in_range("wall_index", (long long)world_.walls.size(), "wall");
  const long long step = f.attr_int(c, "step"), stage = f.attr_int(c, "stage");
  if (step < 0 || stage < 0 || stage > (long long)scene_.stages.size() || f.attr_int(c, "stage_start_step") > step)
    throw InputError(fmt::format("'{}': checkpoint step {}, stage {} (of {}), stage start {}: not a state this scene "
                                 "can be in",
                                 file, step, stage, scene_.stages.size(), f.attr_int(c, "stage_start_step")));
  // not ahead of the rows and snapshots it resumes after
  const auto rows = f.attr_doubles(c, "probe_rows");
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const std::string sp = "/series/" + probes_[k].spec.name;
    const std::size_t have = f.exists(sp) ? f.series_rows(sp) : 0;
    if (!(rows[k] >= 0) || rows[k] > double(have))
      throw InputError(fmt::format("'{}': the checkpoint counts {} rows of '{}', the file holds {}: the checkpoint is "
                                   "ahead of its series and cannot be resumed",
                                   file, rows[k], sp, have));
  }
  const long long snaps = f.attr_int(c, "snapshots");
  long long have_snaps = 0;
  for (const auto& name : f.children("/snapshots")) {
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(fmt::format("'{}': /snapshots/{} is not a snapshot of a dem2d run (expected a number)", file, name));
    if (std::stoll(name) < snaps) ++have_snaps;
  }
  if (snaps < 0 || have_snaps != snaps)
    throw InputError(fmt::format("'{}': the checkpoint counts {} snapshots before it, the file holds {}: it is ahead of "
                                 "its snapshots and cannot be resumed",
                                 file, snaps, have_snaps));
  return c;
}

void Simulation::load_checkpoint(h5::File& f) {
  const std::string c = verified_checkpoint(f);
  World& w = world_;
  // The named tables are read, and refused if their columns are not this build's, before the
  // state is touched.
  const NamedRows pair_params = read_named_rows(f, c + "/pair_params", contact_param_rows(w.pair_params).columns);
  const NamedRows walls = w.walls.empty() ? NamedRows{} : read_named_rows(f, c + "/walls", wall_rows(w).columns);
  w.t = f.attr_double(c, "t");
  w.step = f.attr_int(c, "step");
  stage_ = int(f.attr_int(c, "stage"));
  stage_start_step_ = f.attr_int(c, "stage_start_step");
  stage_started_ = f.attr_int(c, "stage_started") != 0;
  w.work_walls = f.attr_double(c, "work_walls");
  w.rebuilds = f.attr_int(c, "rebuilds");
  energy0_ = f.attr_double(c, "energy0");
  energy0_set_ = f.attr_int(c, "energy0_set") != 0;
  snapshots_ = f.attr_int(c, "snapshots");
  next_snapshot_step_ = f.attr_int(c, "next_snapshot_step");
  next_checkpoint_step_ = f.attr_int(c, "next_checkpoint_step");
  // the attribute reader returns one double; gravity is re-read from the dataset-like attr
  Grains& g = w.g;
  g.x = f.read_doubles(c + "/x"); g.y = f.read_doubles(c + "/y"); g.theta = f.read_doubles(c + "/theta");
  g.vx = f.read_doubles(c + "/vx"); g.vy = f.read_doubles(c + "/vy"); g.omega = f.read_doubles(c + "/omega");
  g.rot_accum = f.read_doubles(c + "/rot_accum");
  w.ax = f.read_doubles(c + "/ax"); w.ay = f.read_doubles(c + "/ay"); w.alpha = f.read_doubles(c + "/alpha");
  w.x_ref = f.read_doubles(c + "/x_ref"); w.y_ref = f.read_doubles(c + "/y_ref");
  w.body_ax = f.read_doubles(c + "/body_ax"); w.body_ay = f.read_doubles(c + "/body_ay");
  auto pi = f.read_ints(c + "/pair_i"), pj = f.read_ints(c + "/pair_j");
  w.pairs.clear();
  for (std::size_t p = 0; p < pi.size(); ++p) w.pairs.push(index_t(pi[p]), index_t(pj[p]));
  w.cg.resize(w.pairs.size(), w.pair_layout());
  w.pairs_evaluated = false;
  if (w.has_history()) w.cg.ds = f.read_doubles(c + "/pair_ds");
  if (w.has_rolling_history()) w.cg.theta = f.read_doubles(c + "/pair_theta");
  index_pairs(w);
  if (!w.bonds.empty()) {  // same count as the scene's (verified_checkpoint compares the shapes)
    const auto bi = f.read_ints(c + "/bond_i"), bj = f.read_ints(c + "/bond_j");
    for (std::size_t b = 0; b < bi.size(); ++b)
      if (index_t(bi[b]) != w.bonds.i[b] || index_t(bj[b]) != w.bonds.j[b])
        throw InputError(fmt::format("'{}': the checkpoint's bond {} joins grains {} and {}, the scene's joins {} and {}",
                                     f.path(), b, bi[b], bj[b], w.bonds.i[b], w.bonds.j[b]));
    w.bonds.rest = f.read_doubles(c + "/bond_rest");
    w.bonds.theta0 = f.read_doubles(c + "/bond_theta0");
    w.bonds.ds = f.read_doubles(c + "/bond_ds");
  }
  auto wg = f.read_ints(c + "/wall_grain"), wi = f.read_ints(c + "/wall_index");
  w.wgrain.assign(wg.begin(), wg.end()); w.wwall.assign(wi.begin(), wi.end());
  w.cw.resize(w.wgrain.size(), w.pair_layout());
  index_walls(w);
  if (w.has_history()) w.cw.ds = f.read_doubles(c + "/wall_ds");
  if (w.has_rolling_history()) w.cw.theta = f.read_doubles(c + "/wall_theta");
  w.wpx.assign(w.wgrain.size(), 0.0); w.wpy.assign(w.wgrain.size(), 0.0);
  for (std::size_t k = 0; k < w.pair_params.size(); ++k) w.pair_params[k] = contact_params_at(pair_params, k);
  if (!w.walls.empty()) set_walls(w, walls);
  // probes: schedule and rows as at the checkpoint; later rows are dropped
  auto read_vec_attr = [&](const std::string& name) {
    // stored as a vector attribute; read element-wise through the dataset-free API
    return f.attr_doubles(c, name);
  };
  auto next = read_vec_attr("probe_next_step"), rows = read_vec_attr("probe_rows");
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    probes_[k].next_step = (long long)next[k];
    f.series_truncate("/series/" + probes_[k].spec.name, std::size_t(rows[k]));
  }
  auto grav = read_vec_attr("gravity");
  w.gravity = Vec2(grav[0], grav[1]);
  ramp_from_ = f.has_attr(c, "ramp_from") ? read_vec_attr("ramp_from") : std::vector<double>{};
  // snapshots written after the checkpoint are dropped too
  for (const auto& name : f.children("/snapshots"))
    if (std::stoll(name) >= snapshots_) f.remove("/snapshots/" + name);
  f.remove("/checkpoint_new");  // one not verified above, or the one just read under that name
  if (c != "/checkpoint") {
    f.remove("/checkpoint");
    f.move(c, "/checkpoint");
  }
  f.set_attr("/", "complete", 0LL);
  f.flush();
}

Simulation Simulation::resume(const std::string& h5_path, RunOptions opt) {
  Scene sc;
  std::vector<std::string> overrides;
  std::string text, source;
  {
    auto f = h5::File::open_ro(h5_path);
    text = f.attr_string("/", "scene_text");
    source = f.attr_string("/", "scene_file");
    std::string ov = f.attr_string("/", "overrides");
    std::size_t a = 0;
    while (a < ov.size()) {
      const auto b = ov.find('\n', a);
      overrides.push_back(ov.substr(a, b - a));
      a = b == std::string::npos ? ov.size() : b + 1;
    }
  }
  sc = parse_scene(text, source, overrides);
  opt.scene_text = text;
  opt.overrides = overrides;
  return resume_with_scene(std::move(sc), h5_path, opt);
}

Simulation Simulation::resume_with_scene(Scene sc, const std::string& h5_path, RunOptions opt) {
  opt.out_file = h5_path;
  const bool write = opt.write_file;
  opt.write_file = false;
  Simulation s(std::move(sc), opt);
  s.opt_.write_file = write;
  // A resumed '<out>.partial' becomes '<out>' when it ends, as the fresh run would have.
  const std::string fin = final_path_of_partial(h5_path);
  s.final_file_ = fin.empty() ? h5_path : fin;
  refuse_output_over_inputs(h5_path, {{"the scene file", s.scene_.source_file},
                                      {"the grains.file sample", s.scene_.grains.snapshot_file}});
  s.lock_ = OutputLock(s.final_file_);
  s.out_ = h5::File::open_rw(h5_path);
  s.load_checkpoint(*s.out_);
  return s;
}

}  // namespace dem2d
