#include "run/simulation.hpp"
#include "scene/scene_toml.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include "world/neighbour_update.hpp"
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fmt/format.h>
#include <omp.h>

namespace dem2d {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }
using clock_type = std::chrono::steady_clock;
}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool stop_requested() { return g_stop.load(); }

Simulation::Simulation(Scene scene, RunOptions opt) : scene_(std::move(scene)), opt_(std::move(opt)) {
  world_ = build_world(scene_, &report_);
  probes_ = make_probes(scene_, world_);
  if (opt_.checkpoint_every < 0) opt_.checkpoint_every = scene_.output.checkpoint_every;
  if (opt_.out_file.empty()) opt_.out_file = scene_.output.file;
  if (opt_.checkpoint_every > 0)
    next_checkpoint_step_ = std::max(1LL, (long long)std::llround(opt_.checkpoint_every / world_.dt));
  if (opt_.write_file) open_output(true);
}

void Simulation::open_output(bool fresh) {
  if (fresh) {
    out_ = h5::File::create(opt_.out_file);
    auto& f = *out_;
    f.set_attr("/", "program", std::string("dem2d"));
    f.set_attr("/", "version", std::string(DEM2D_VERSION));
    f.set_attr("/", "git_commit", std::string(DEM2D_GIT_COMMIT));
    f.set_attr("/", "scene_file", scene_.source_file);
    f.set_attr("/", "scene_text", opt_.scene_text);
    std::string ov;
    for (const auto& o : opt_.overrides) ov += o + "\n";
    f.set_attr("/", "overrides", ov);
    f.set_attr("/", "dt", world_.dt);
    f.set_attr("/", "dt_critical", report_.time_step.dt_critical);
    f.set_attr("/", "dt_limiting_oscillator", report_.time_step.limiting);
    f.set_attr("/", "neighbour", report_.neighbour);
    f.set_attr("/", "n_grains", (long long)world_.n_grains());
    f.set_attr("/", "threads", (long long)omp_get_max_threads());
    f.ensure_group("/parameters");
    for (const auto& [k, v] : scene_.flat_parameters) f.set_attr("/parameters", k, v);
    f.ensure_group("/series");
    f.ensure_group("/snapshots");
    for (const auto& p : probes_) f.series_create("/series/" + p.spec.name, p.columns);
  }
}

void Simulation::write_snapshot() {
  if (!out_) return;
  auto& f = *out_;
  const World& w = world_;
  const std::string base = fmt::format("/snapshots/{:06d}", snapshots_);
  f.ensure_group(base);
  f.set_attr(base, "time", w.t);
  f.set_attr(base, "step", (long long)w.step);
  const Grains& g = w.g;
  f.write(base + "/x", g.x); f.write(base + "/y", g.y); f.write(base + "/r", g.r);
  f.write(base + "/vx", g.vx); f.write(base + "/vy", g.vy); f.write(base + "/omega", g.omega);
  f.write(base + "/theta", g.theta); f.write(base + "/rot_accum", g.rot_accum);
  f.write(base + "/group", std::vector<std::int32_t>(g.group.begin(), g.group.end()));
  auto cs = w.contact_records(true);
  std::vector<std::int32_t> ci, cj; std::vector<double> fn, ft, nx, ny, px, py, dl; std::vector<std::uint8_t> sl;
  std::vector<double> fn_sum(g.size(), 0.0);
  for (const auto& c : cs) {
    ci.push_back(c.i); cj.push_back(c.j); fn.push_back(c.fn); ft.push_back(c.ft);
    nx.push_back(c.normal.x()); ny.push_back(c.normal.y()); px.push_back(c.point.x()); py.push_back(c.point.y());
    dl.push_back(c.delta); sl.push_back(c.slipping);
    fn_sum[std::size_t(c.i)] += c.fn;
    if (c.j >= 0) fn_sum[std::size_t(c.j)] += c.fn;
  }
  f.write(base + "/fn_sum", fn_sum);
  const std::string cb = base + "/contacts";
  f.ensure_group(cb);
  f.write(cb + "/i", ci); f.write(cb + "/j", cj); f.write(cb + "/fn", fn); f.write(cb + "/ft", ft);
  f.write(cb + "/nx", nx); f.write(cb + "/ny", ny); f.write(cb + "/px", px); f.write(cb + "/py", py);
  f.write(cb + "/delta", dl); f.write(cb + "/slip", sl);
  std::vector<double> wa, wb;
  for (const auto& wl : w.walls) { wa.push_back(wl.a.x()); wa.push_back(wl.a.y()); wb.push_back(wl.b.x()); wb.push_back(wl.b.y()); }
  if (!w.walls.empty()) { f.write(base + "/wall_a", wa, 2); f.write(base + "/wall_b", wb, 2); }
  ++snapshots_;
  f.flush();
}

// Everything the next step reads, so a resumed run gives the same bits (issue 2).
void Simulation::write_checkpoint() {
  if (!out_) return;
  auto& f = *out_;
  f.remove("/checkpoint");
  const std::string c = "/checkpoint";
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
  f.write(c + "/wall_grain", std::vector<std::int32_t>(w.wgrain.begin(), w.wgrain.end()));
  f.write(c + "/wall_index", std::vector<std::int32_t>(w.wwall.begin(), w.wwall.end()));
  f.write(c + "/wall_ds", w.cw.ds);
  std::vector<double> pp;
  for (const auto& p : w.pair_params)
    pp.insert(pp.end(), {p.normal.kn, p.normal.nu_n, p.tangential.ks, p.tangential.nu_s, p.tangential.mu_s,
                         p.tangential.mu_k, p.rolling.damping, p.rolling.psi});
  f.write(c + "/pair_params", pp, 8);
  std::vector<double> ws;
  for (std::size_t q = 0; q < w.walls.size(); ++q) {
    const Wall& wl = w.walls[q];
    ws.insert(ws.end(), {wl.a.x(), wl.a.y(), wl.b.x(), wl.b.y(), wl.a0.x(), wl.a0.y(), wl.b0.x(), wl.b0.y(),
                         wl.angle, wl.omega, wl.velocity.x(), wl.velocity.y(), double(int(wl.motion)),
                         wl.servo.target_stress, wl.servo.alpha, wl.servo.max_speed, wl.servo.length,
                         wl.servo.direction.x(), wl.servo.direction.y(), wl.work,
                         wl.params.normal.kn, wl.params.normal.nu_n, wl.params.tangential.ks,
                         wl.params.tangential.nu_s, wl.params.tangential.mu_s, wl.params.tangential.mu_k,
                         wl.params.rolling.damping, wl.params.rolling.psi,
                         w.wall_a_ref.empty() ? 0.0 : w.wall_a_ref[q].x(), w.wall_a_ref.empty() ? 0.0 : w.wall_a_ref[q].y(),
                         w.wall_b_ref.empty() ? 0.0 : w.wall_b_ref[q].x(), w.wall_b_ref.empty() ? 0.0 : w.wall_b_ref[q].y()});
  }
  if (!ws.empty()) f.write(c + "/walls", ws, 32);
  f.flush();
}

void Simulation::load_checkpoint(h5::File& f) {
  const std::string c = "/checkpoint";
  if (!f.exists(c)) throw InputError(fmt::format("'{}': no /checkpoint to resume from (run with --checkpoint-every)", f.path()));
  World& w = world_;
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
  w.cg.resize(w.pairs.size(), w.has_history(), w.has_rolling());
  w.pairs_evaluated = false;
  if (w.has_history()) w.cg.ds = f.read_doubles(c + "/pair_ds");
  index_pairs(w);
  auto wg = f.read_ints(c + "/wall_grain"), wi = f.read_ints(c + "/wall_index");
  w.wgrain.assign(wg.begin(), wg.end()); w.wwall.assign(wi.begin(), wi.end());
  w.cw.resize(w.wgrain.size(), w.has_history(), w.has_rolling());
  index_walls(w);
  if (w.has_history()) w.cw.ds = f.read_doubles(c + "/wall_ds");
  w.wpx.assign(w.wgrain.size(), 0.0); w.wpy.assign(w.wgrain.size(), 0.0);
  auto pp = f.read_doubles(c + "/pair_params");
  for (std::size_t k = 0; k < w.pair_params.size(); ++k) {
    auto& p = w.pair_params[k];
    const double* v = &pp[8 * k];
    p.normal = {v[0], v[1]}; p.tangential = {v[2], v[3], v[4], v[5]}; p.rolling = {v[6], v[7]};
  }
  if (!w.walls.empty()) {
    auto ws = f.read_doubles(c + "/walls");
    w.wall_a_ref.resize(w.walls.size()); w.wall_b_ref.resize(w.walls.size());
    for (std::size_t q = 0; q < w.walls.size(); ++q) {
      const double* v = &ws[32 * q];
      Wall& wl = w.walls[q];
      wl.a = Vec2(v[0], v[1]); wl.b = Vec2(v[2], v[3]); wl.a0 = Vec2(v[4], v[5]); wl.b0 = Vec2(v[6], v[7]);
      wl.angle = v[8]; wl.omega = v[9]; wl.velocity = Vec2(v[10], v[11]); wl.motion = WallMotionKind(int(v[12]));
      wl.servo.target_stress = v[13]; wl.servo.alpha = v[14]; wl.servo.max_speed = v[15]; wl.servo.length = v[16];
      wl.servo.direction = Vec2(v[17], v[18]); wl.work = v[19];
      wl.params.normal = {v[20], v[21]}; wl.params.tangential = {v[22], v[23], v[24], v[25]};
      wl.params.rolling = {v[26], v[27]};
      w.wall_a_ref[q] = Vec2(v[28], v[29]); w.wall_b_ref[q] = Vec2(v[30], v[31]);
    }
  }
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
  // snapshots written after the checkpoint are dropped too
  for (const auto& name : f.children("/snapshots"))
    if (std::stoll(name) >= snapshots_) f.remove("/snapshots/" + name);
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
  s.out_ = h5::File::open_rw(h5_path);
  s.load_checkpoint(*s.out_);
  return s;
}

double Simulation::quantity(const std::string& name) const {
  const World& w = world_;
  if (name == "time") return w.t;
  if (name == "kinetic_energy") return w.kinetic_energy();
  if (name == "contacts") return double(w.count_contacts());
  if (name.rfind("walls.", 0) == 0) {
    const auto dot = name.find('.', 6);
    const std::string wn = name.substr(6, dot - 6), field = name.substr(dot + 1);
    for (const auto& wl : w.walls)
      if (wl.name == wn) {
        if (field == "angle") return wl.angle;
        if (field == "position_x") return 0.5 * (wl.a.x() + wl.b.x());
        if (field == "position_y") return 0.5 * (wl.a.y() + wl.b.y());
        if (field == "force_n") return wl.normal_force();
        if (field == "stress") return -wl.force.dot(wl.servo.direction) / servo_loaded_length(wl, w.walls);
      }
    throw InputError(fmt::format("{}: end condition quantity '{}': no such wall or field", scene_.source_file, name));
  }
  if (name.rfind("grains.", 0) == 0) {
    const auto dot = name.find('.', 7);
    const auto k = std::size_t(std::stoul(name.substr(7, dot - 7)));
    const std::string field = name.substr(dot + 1);
    if (k < w.n_grains()) {
      if (field == "x") return w.g.x[k];
      if (field == "y") return w.g.y[k];
      if (field == "vx") return w.g.vx[k];
      if (field == "vy") return w.g.vy[k];
    }
  }
  throw InputError(fmt::format("{}: end condition quantity '{}' is not known", scene_.source_file, name));
}

bool Simulation::stage_done(const StageSpec& st) const {
  const long long steps = world_.step - stage_start_step_;
  const double elapsed = double(steps) * world_.dt;
  const EndCondition& e = st.end;
  if (e.quantity.empty()) return steps >= (long long)std::llround(e.duration / world_.dt);
  if (e.max_duration > 0 && elapsed >= e.max_duration) return true;
  if (e.duration > 0 && elapsed < e.duration) return false;  // a minimum time first
  // O(N) quantities are checked every 50 steps
  if ((e.quantity == "kinetic_energy" || e.quantity == "contacts") && steps % 50 != 0) return false;
  const double v = quantity(e.quantity);
  return e.compare == Compare::below ? v < e.value : v > e.value;
}

void Simulation::fail_unstable(int overlap, int not_finite) {
  (void)overlap;  // the one other cause: a step sets one flag or both, and not_finite is the one reported first
  const World& w = world_;
  index_t grain = -1;
  std::string cause;
  if (not_finite) {
    for (std::size_t k = 0; k < w.n_grains(); ++k)
      if (!std::isfinite(w.g.x[k] + w.g.y[k] + w.g.omega[k])) { grain = index_t(k); break; }
    cause = fmt::format("a position or spin is not finite; dt/dt_critical = {:.3g} (a ratio near or above 1 makes the "
                        "scheme diverge: lower dt or eps)", w.dt / report_.time_step.dt_critical);
  } else {
    double worst = 0;
    for (std::size_t p = 0; p < w.pairs.size(); ++p) {
      const double f = w.pair_state(p).delta / std::min(w.g.r[w.pairs.i[p]], w.g.r[w.pairs.j[p]]);
      if (f > worst) { worst = f; grain = w.pairs.i[p]; }
    }
    for (std::size_t p = 0; p < w.wgrain.size(); ++p) {
      const double f = w.cw.delta[p] / w.g.r[w.wgrain[p]];
      if (f > worst) { worst = f; grain = w.wgrain[p]; }
    }
    cause = fmt::format("an overlap reached {:.3g} of the grain radius (max_overlap_fraction = {}): an impact too fast "
                        "for the stiffness, a wall moved too fast, or dt too large (dt/dt_critical = {:.3g})",
                        worst, w.max_overlap_fraction, w.dt / report_.time_step.dt_critical);
  }
  if (out_) { write_snapshot(); out_->flush(); }
  throw InstabilityError(fmt::format("unstable at step {} (t = {:.6g} s), grain {}: {}. The output written so far "
                                     "is kept{}.", w.step, w.t, grain, cause,
                                     out_ ? " in '" + opt_.out_file + "', with a last snapshot" : ""),
                         w.step, grain);
}

template <class Model>
void Simulation::run_stages(RunSummary& sum, const StepHook& hook) {
  using S = Stepper<Model>;
  World& w = world_;
  const auto t_start = clock_type::now();
  auto last_print = t_start;
  // total planned time, for the ETA (stages with a quantity end count their max or duration)
  double planned = 0;
  for (const auto& st : scene_.stages) planned += st.end.quantity.empty() ? st.end.duration : std::max(st.end.duration, st.end.max_duration);
  const long long snap_every = scene_.output.snapshot_every > 0
                                   ? std::max(1LL, (long long)std::llround(scene_.output.snapshot_every / w.dt)) : 0;
  const long long step0 = w.step;
  // what the observer does at step k; the step is told beforehand (the steps it skips run fused)
  auto snapshot_due = [&](long long k) { return out_ && ((snap_every && k >= next_snapshot_step_) || snapshots_ == 0); };
  auto observed = [&](long long k) {
    bool due = hook || !energy0_set_ || snapshot_due(k);
    for (const auto& p : probes_) due = due || k >= p.next_step;
    return due;
  };
  auto observer = [&](const World& ww) {
    if (!energy0_set_) {
      energy0_ = ww.kinetic_energy() + ww.elastic_energy() + ww.potential_energy();
      energy0_set_ = true;
    }
    for (auto& p : probes_)
      if (ww.step >= p.next_step) {
        probe_row(p, ww, energy0_, row_);
        if (out_) out_->series_append("/series/" + p.spec.name, row_.data());
        p.next_step = ww.step + p.every_steps;
      }
    if (snapshot_due(ww.step)) {
      write_snapshot();
      next_snapshot_step_ = ww.step + (snap_every ? snap_every : (1LL << 62));
    }
    if (hook) hook(ww);
  };
  for (; stage_ < int(scene_.stages.size()); ++stage_) {
    const StageSpec& st = scene_.stages[std::size_t(stage_)];
    if (!stage_started_) {
      for (const auto& ch : st.changes) apply_change(w, scene_, ch);
      stage_start_step_ = w.step;
      stage_started_ = true;
      if (!opt_.quiet) fmt::print(stderr, "stage {} '{}' at t = {:.6g} s\n", stage_ + 1, st.name, w.t);
    }
    while (!stage_done(st)) {
      const StepFlags fl = S::step(w, observer, observed(w.step));
      if (fl.overlap_too_large || fl.not_finite) fail_unstable(fl.overlap_too_large, fl.not_finite);
      if (next_checkpoint_step_ > 0 && w.step % next_checkpoint_step_ == 0) write_checkpoint();
      if (stop_requested() || w.step == opt_.stop_at_step) {
        write_checkpoint();
        sum.interrupted = true;
        if (!opt_.quiet) fmt::print(stderr, "\ninterrupted at t = {:.6g} s: checkpoint written to '{}'\n", w.t, opt_.out_file);
        return;
      }
      if (!opt_.quiet && (w.step & 255) == 0) {
        const auto now = clock_type::now();
        const double el = std::chrono::duration<double>(now - t_start).count();
        if (el > 3.0 && std::chrono::duration<double>(now - last_print).count() > 2.0) {
          last_print = now;
          const double sps = double(w.step - step0) / el;
          const double eta = planned > w.t ? (planned - w.t) / w.dt / sps : 0.0;
          fmt::print(stderr, "\r  t = {:.5g} s  stage {}/{}  {:.3g} steps/s  ETA {:.0f} s   ", w.t, stage_ + 1,
                     scene_.stages.size(), sps, eta);
        }
      }
    }
    stage_started_ = false;
    ++sum.stages_done;
  }
  // final state: forces at the last time, one last probe row and snapshot
  S::forces(w);
  for (auto& p : probes_) p.next_step = std::min(p.next_step, w.step);
  observer(w);
  if (out_) write_snapshot();
  (void)sum;
}

RunSummary Simulation::run(const StepHook& hook) {
  RunSummary sum;
  if (!opt_.quiet) {
    fmt::print(stderr, "dem2d {}: {} grains, {} walls, {} stages; neighbour search: {}\n", DEM2D_VERSION,
               world_.n_grains(), world_.walls.size(), scene_.stages.size(), report_.neighbour);
    fmt::print(stderr, "dt = {:.4g} s = {:.3g} x the single-contact critical step {:.4g} s ({})\n", world_.dt,
               world_.dt / report_.time_step.dt_critical, report_.time_step.dt_critical, report_.time_step.limiting);
  }
  const auto t0 = clock_type::now();
  const long long s0 = world_.step;
  with_model(world_, [&](auto model) { this->run_stages<decltype(model)>(sum, hook); });
  sum.steps = world_.step - s0;
  sum.wall_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  sum.t_end = world_.t;
  sum.contacts = world_.count_contacts() + world_.count_wall_contacts();
  if (out_) {
    out_->set_attr("/", "wall_time_s", sum.wall_s);
    out_->set_attr("/", "steps", (long long)world_.step);
    out_->flush();
  }
  if (!opt_.quiet)
    fmt::print(stderr, "\ndone: {} steps in {:.3f} s ({:.3g} steps/s), t = {:.6g} s, {} contacts, {} rebuilds{}\n",
               sum.steps, sum.wall_s, sum.wall_s > 0 ? double(sum.steps) / sum.wall_s : 0.0, sum.t_end, sum.contacts,
               world_.rebuilds, out_ ? ", output '" + opt_.out_file + "'" : "");
  return sum;
}

}  // namespace dem2d
