#include "run/simulation.hpp"
#include "core/build_info.hpp"
#include "scene/scene_patch.hpp"
#include "run/step_count.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <omp.h>
#include <sys/statvfs.h>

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
  // a reading or `dem2d audit --set` for a scene built in code (scene/scene_patch.hpp)
  if (opt_.patch) opt_.patch->apply(scene_);
  world_ = build_world(scene_, &report_);
  probes_ = make_probes(scene_, world_);
  inputs_hash_ = inputs_hash();
  if (opt_.checkpoint_every < 0) opt_.checkpoint_every = scene_.output.checkpoint_every;
  if (opt_.out_file.empty()) opt_.out_file = scene_.output.file;
  // Every interval as a step count, checked once here (run/step_count.hpp).
  if (opt_.checkpoint_every > 0)
    next_checkpoint_step_ = steps_of(opt_.checkpoint_every, world_.dt, "output.checkpoint_every (or --checkpoint-every)");
  if (scene_.output.snapshot_every > 0) steps_of(scene_.output.snapshot_every, world_.dt, "output.snapshot_every");
  for (const auto& st : scene_.stages) {
    const std::string key = scene_.stages.size() == 1 && st.name == "stage1" ? "duration" : "stages." + st.name + ".duration";
    stage_steps_.push_back(steps_of(st.end.duration, world_.dt, key, 0));
    if (st.end.max_duration > 0) steps_of(st.end.max_duration, world_.dt, "stages." + st.name + ".until.max_duration", 0);
  }
  final_file_ = opt_.out_file;
  if (opt_.write_file) {
    // An output never replaces an input, nor an existing output unless asked; it is written
    // as '<out>.partial' and renamed at the end (run/output_file.hpp, docs/running.md).
    refuse_output_over_inputs(final_file_, {{"the scene file", scene_.source_file},
                                            {"the grains.file sample", scene_.grains.snapshot_file}});
    lock_ = OutputLock(final_file_);
    std::error_code ec;
    if (!opt_.overwrite && std::filesystem::exists(final_file_, ec))
      throw InputError(fmt::format("output '{}' exists; give --overwrite to replace it (the old file stays until the "
                                   "new run ends), or another --out",
                                   final_file_));
    opt_.out_file = partial_path(final_file_);
    open_output(true);
  }
}

void Simulation::open_output(bool fresh) {
  if (fresh) {
    out_ = h5::File::create(opt_.out_file);
    auto& f = *out_;
    f.set_attr("/", "program", std::string("dem2d"));
    f.set_attr("/", "version", std::string(build_version()));
    f.set_attr("/", "git_commit", std::string(build_commit()));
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
    // 0 until the last stage ends: an interrupted or failed run's file says so
    f.set_attr("/", "complete", 0LL);
    f.set_attr("/", "inputs_hash", fmt::format("{:016x}", inputs_hash_));
    f.set_attr("/", "threads", (long long)omp_get_max_threads());
    f.ensure_group("/parameters");
    for (const auto& [k, v] : scene_.flat_parameters) f.set_attr("/parameters", k, v);
    f.ensure_group("/series");
    f.ensure_group("/snapshots");
    for (const auto& p : probes_) f.series_create("/series/" + p.spec.name, p.columns);
  }
}

// A write that fails halfway (disk full) can leave HDF5's metadata half on disk and the file
// unreadable, so the run stops before a write while the disk still holds room for it and for
// closing the file: a reserve of 1 MiB plus twice what a snapshot and a checkpoint take.
void Simulation::check_disk_space() {
  if (!out_) return;
  struct statvfs sv {};
  const std::string dir = std::filesystem::path(opt_.out_file).parent_path().string();
  if (::statvfs(dir.empty() ? "." : dir.c_str(), &sv) != 0) return;
  const double free_bytes = double(sv.f_bavail) * double(sv.f_frsize);
  const double per_state = 8.0 * (40.0 * double(world_.n_grains()) + 16.0 * double(world_.pairs.size()) +
                                  16.0 * double(world_.wgrain.size()) + 40.0 * double(world_.walls.size()));
  const double need = 1048576.0 + 2.0 * per_state + 65536.0 * double(probes_.size());
  if (free_bytes < need)
    throw h5::WriteError(fmt::format("'{}': only {:.0f} bytes are free on its disk, and the next snapshot or "
                                     "checkpoint with the file's closing needs about {:.0f}; the run stops before a "
                                     "write could fail halfway",
                                     opt_.out_file, free_bytes, need));
}

void Simulation::write_snapshot() {
  if (!out_) return;
  check_disk_space();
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

void Simulation::set_stage_hooks(std::vector<StageHooks> hooks) {
  if (hooks.size() > scene_.stages.size())
    throw InputError(fmt::format("set_stage_hooks: {} hooks for {} stages", hooks.size(), scene_.stages.size()));
  hooks_ = std::move(hooks);
}

bool Simulation::stage_done(const StageSpec& st) const {
  const long long steps = world_.step - stage_start_step_;
  const double elapsed = double(steps) * world_.dt;
  const EndCondition& e = st.end;
  if (const StageHooks* h = stage_hooks(); h && h->done) {
    if (h->done()) return true;
    if (e.quantity.empty() && e.duration <= 0) return false;  // the program's end only
  }
  if (e.quantity.empty()) return steps >= stage_steps_[std::size_t(stage_)];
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
  const double ratio = w.dt / report_.time_step.dt_critical;
  const std::string step_text = fmt::format("dt = {:.4g} s = {:.3g} x the scheme's critical step {:.4g} s ({})", w.dt,
                                            ratio, report_.time_step.dt_critical, report_.time_step.limiting);
  if (not_finite) {
    std::size_t k = 0;
    while (k < w.n_grains() && std::isfinite(w.g.x[k] + w.g.y[k] + w.g.omega[k])) ++k;
    grain = k < w.n_grains() ? index_t(k) : -1;
    const double fx = grain >= 0 ? w.g.fx[k] : 0.0, fy = grain >= 0 ? w.g.fy[k] : 0.0;
    const double tq = grain >= 0 ? w.g.torque[k] : 0.0;
    // The state was finite when the run began (check_state_finite), so the step made the
    // value: by a divergence of the scheme when dt is near its limit, otherwise by a force
    // that overflowed (a stiffness, a damping or a body force out of proportion to the masses).
    const std::string where = grain >= 0 ? fmt::format(" (force [{:.4g}, {:.4g}] N/m, torque {:.4g} N)", fx, fy, tq)
                                         : std::string();
    cause = ratio > 0.5
                ? fmt::format("a position or spin is not finite{}; {}: the scheme diverged, lower dt or eps", where,
                              step_text)
                : fmt::format("a position or spin is not finite{}; {}, so dt is not the cause: a force overflowed or "
                              "was not a number (a stiffness, damping, body force or wall speed out of proportion "
                              "to the masses: kn up to {:.4g} N/m, smallest mass {:.4g} kg/m)",
                              where, step_text, kn_max(), m_min());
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
                        "for the stiffness, a wall moved too fast, or dt too large (dt/dt_critical = {:.3g}; the "
                        "scheme's critical step {:.4g} s, {})",
                        worst, w.max_overlap_fraction, ratio, report_.time_step.dt_critical,
                        report_.time_step.limiting);
  }
  if (out_) { write_snapshot(); out_->flush(); }
  throw InstabilityError(fmt::format("unstable at step {} (t = {:.6g} s), grain {}: {}. The output written so far "
                                     "is kept{}.", w.step, w.t, grain, cause,
                                     out_ ? " in '" + opt_.out_file + "', with a last snapshot" : ""),
                         w.step, grain);
}

double Simulation::kn_max() const {
  double k = 0.0;
  for (const auto& p : world_.pair_params) k = std::max(k, p.normal.kn);
  for (const auto& wl : world_.walls) k = std::max(k, wl.params.normal.kn);
  return k;
}

double Simulation::m_min() const {
  double m = std::numeric_limits<double>::infinity();
  for (double x : world_.g.mass) m = std::min(m, x);
  return m;
}

// A NaN or inf in the state the run starts from (the scene's grains, a grains.file sample, a
// checkpoint) is named here, before a step turns it into an instability with a misleading cause.
void Simulation::check_state_finite(const std::string& when) const {
  const World& w = world_;
  const Grains& g = w.g;
  const std::pair<const char*, const std::vector<double>*> fields[] = {
      {"x", &g.x}, {"y", &g.y}, {"vx", &g.vx}, {"vy", &g.vy}, {"omega", &g.omega}, {"theta", &g.theta},
      {"r", &g.r}, {"mass", &g.mass}, {"ax", &w.ax}, {"ay", &w.ay}, {"alpha", &w.alpha}};
  for (const auto& [name, v] : fields)
    for (std::size_t k = 0; k < v->size(); ++k)
      if (!std::isfinite((*v)[k]))
        throw InputError(fmt::format("grain {}: {} = {} {}; expected a finite number (a NaN or inf in the scene's "
                                     "grains, the grains.file sample{} or a checkpoint)",
                                     k, name, (*v)[k], when,
                                     scene_.grains.snapshot_file.empty() ? std::string()
                                                                         : " '" + scene_.grains.snapshot_file + "'"));
  for (const auto* v : {&w.cg.ds, &w.cg.theta, &w.cw.ds, &w.cw.theta})
    for (std::size_t p = 0; p < v->size(); ++p)
      if (!std::isfinite((*v)[p]))
        throw InputError(fmt::format("contact {}: a spring history is {} {}; expected a finite number (a NaN or inf in "
                                     "a checkpoint)",
                                     p, (*v)[p], when));
}

// A ramped gravity starts from its value at the stage's start: the scene's gravity, or the
// group's body acceleration as its first grain has it.
void Simulation::start_ramps(const StageSpec& st) {
  ramp_from_.clear();
  const World& w = world_;
  for (const auto& ch : st.changes) {
    if (!ch.ramp) continue;
    Vec2 v = w.gravity;
    if (ch.target.scope == SettingScope::group && !w.body_ax.empty()) {
      for (std::size_t gi = 0; gi < scene_.groups.size(); ++gi)
        if (scene_.groups[gi].name == ch.target.name)
          for (std::size_t k = 0; k < w.n_grains(); ++k)
            if (w.g.group[k] == index_t(gi)) { v = Vec2(w.body_ax[k], w.body_ay[k]); break; }
    }
    ramp_from_.push_back(v.x());
    ramp_from_.push_back(v.y());
  }
}

// The ramped settings at the coming step: linear in time over the stage's duration.
void Simulation::apply_ramps(const StageSpec& st) {
  World& w = world_;
  const double u = std::min(1.0, double(w.step - stage_start_step_) * w.dt / st.end.duration);
  std::size_t k = 0;
  for (const auto& ch : st.changes) {
    if (!ch.ramp) continue;
    SettingChange now = ch;
    for (std::size_t d = 0; d < 2; ++d) now.values[d] = ramp_from_[2 * k + d] + u * (ch.values[d] - ramp_from_[2 * k + d]);
    apply_change(w, scene_, now);
    ++k;
  }
}

template <class Model>
void Simulation::run_stages(RunSummary& sum, const StepHook& hook) {
  using S = Stepper<Model>;
  World& w = world_;
  const auto t_start = clock_type::now();
  auto last_print = t_start;
  // Each stage's longest duration, for the ETA: its duration, or with a quantity end its
  // max_duration; a stage that ends on a quantity with no max_duration, or on its program's
  // own test alone, has none (< 0), and the ETA then covers the current stage only, or is unknown.
  std::vector<double> stage_bound;
  for (std::size_t k = 0; k < scene_.stages.size(); ++k) {
    const EndCondition& e = scene_.stages[k].end;
    const bool program_only = k < hooks_.size() && hooks_[k].done && e.quantity.empty() && e.duration <= 0;
    stage_bound.push_back(program_only ? -1.0 : e.quantity.empty() ? e.duration : e.max_duration > 0 ? e.max_duration : -1.0);
  }
  const long long snap_every =
      scene_.output.snapshot_every > 0 ? steps_of(scene_.output.snapshot_every, w.dt, "output.snapshot_every") : 0;
  const long long step0 = w.step;
  // what the observer does at step k; the step is told beforehand (the steps it skips run fused)
  auto snapshot_due = [&](long long k) { return out_ && ((snap_every && k >= next_snapshot_step_) || snapshots_ == 0); };
  // the current stage's own observer is due on its first step and every observe_every after
  auto stage_observe_due = [&](long long k) {
    const StageHooks* h = stage_hooks();
    return h && h->observe && (k - stage_start_step_) % std::max(1LL, h->observe_every) == 0;
  };
  auto observed = [&](long long k) {
    bool due = hook || !energy0_set_ || snapshot_due(k) || stage_observe_due(k);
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
    if (stage_ < int(scene_.stages.size()) && stage_observe_due(ww.step)) stage_hooks()->observe(ww);
  };
  for (; stage_ < int(scene_.stages.size()); ++stage_) {
    const StageSpec& st = scene_.stages[std::size_t(stage_)];
    if (!stage_started_) {
      start_ramps(st);
      for (const auto& ch : st.changes)
        if (!ch.ramp) apply_change(w, scene_, ch);
      if (const StageHooks* h = stage_hooks(); h && h->on_start) h->on_start(w);
      stage_start_step_ = w.step;
      stage_started_ = true;
      if (!opt_.quiet) fmt::print(stderr, "stage {} '{}' at t = {:.6g} s\n", stage_ + 1, st.name, w.t);
    }
    while (!stage_done(st)) {
      if (!ramp_from_.empty()) apply_ramps(st);
      const StepFlags fl = S::step(w, observer, observed(w.step));
      if (fl.overlap_too_large || fl.not_finite) fail_unstable(fl.overlap_too_large, fl.not_finite);
      if (w.step % opt_.guard_every == 0) {
        check_guards();
        if (w.step % (16 * opt_.guard_every) == 0) check_disk_space();  // series rows grow the file too
      }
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
          // the rest of the current stage and of the later ones, as far as they are bounded
          const std::size_t k0 = std::size_t(stage_);
          double left = stage_bound[k0] - double(w.step - stage_start_step_) * w.dt;
          bool later_known = true;
          for (std::size_t k = k0 + 1; k < stage_bound.size(); ++k) {
            later_known = later_known && stage_bound[k] >= 0;
            left += later_known ? stage_bound[k] : 0.0;
          }
          const std::string eta =
              stage_bound[k0] < 0 ? std::string("ETA unknown (the stage ends on a condition with no max_duration)")
                                  : fmt::format("ETA {:.0f} s{}", std::max(0.0, left) / w.dt / sps,
                                                later_known ? "" : " for this stage (a later one has no bound)");
          fmt::print(stderr, "\r  t = {:.5g} s  stage {}/{}  {:.3g} steps/s  {}   ", w.t, stage_ + 1,
                     scene_.stages.size(), sps, eta);
        }
      }
    }
    if (!ramp_from_.empty()) {  // a ramp ends at its target
      for (const auto& ch : st.changes)
        if (ch.ramp) apply_change(w, scene_, ch);
      ramp_from_.clear();
    }
    stage_started_ = false;
    ++sum.stages_done;
  }
  // final state: forces at the last time, one last probe row and snapshot
  S::forces(w);
  for (auto& p : probes_) p.next_step = std::min(p.next_step, w.step);
  observer(w);  // stage_ is past the last stage: no stage observer here
  if (out_) write_snapshot();
  (void)sum;
}

// Marks the file complete (or not: interrupted), closes it and renames '<out>.partial' to
// '<out>'. An interrupted run is renamed too: its checkpoint is what --resume reads.
void Simulation::finish_output(bool complete) {
  out_->set_attr("/", "complete", complete ? 1LL : 0LL);
  out_->flush();
  out_.reset();
  if (opt_.out_file != final_file_) {
    rename_file(opt_.out_file, final_file_);
    opt_.out_file = final_file_;
  }
  lock_.release();
}

// The energy the leapfrog keeps, at the step whose forces were just used (t_k): for a linear
// spring x'' = -w^2 x the scheme conserves v_{k-1/2} v_{k+1/2} + w^2 x_k^2 exactly (not
// (v_k)^2 + w^2 x_k^2, which swings within each period by O((w dt)^2) and more near the
// limit), and the body forces' potential at x_k. So the kinetic part is m v_{k-1/2}.v_{k+1/2}/2
// with v_{k-1/2} = v_{k+1/2} - a_k dt, and positions are taken back to x_k = x_{k+1} - v_{k+1/2} dt.
// The elastic part is the contacts' springs as last evaluated (at x_k): normal, tangential and
// the rolling spring, k_r theta^2 / 2 with k_r = stiffness ks r_eff^2
// (contact/rolling_shifted_normal.hpp). `scale` is the plain kinetic plus elastic energy.
Simulation::GuardEnergy Simulation::guard_energy() const {
  const World& w = world_;
  const Grains& g = w.g;
  const double dt = w.dt;
  const bool body = !w.body_ax.empty();
  double kin = 0.0, plain = 0.0, pot = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double vx = g.vx[k], vy = g.vy[k], om = g.omega[k];
    const double vxm = vx - w.ax[k] * dt, vym = vy - w.ay[k] * dt, omm = om - w.alpha[k] * dt;
    kin += 0.5 * g.mass[k] * (vx * vxm + vy * vym) + 0.5 * g.inertia[k] * om * omm;
    plain += 0.5 * g.mass[k] * (vx * vx + vy * vy) + 0.5 * g.inertia[k] * om * om;
    if (body) pot -= g.mass[k] * (w.body_ax[k] * (g.x[k] - vx * dt) + w.body_ay[k] * (g.y[k] - vy * dt));
  }
  double el = w.elastic_energy();
  if (w.rolling == RollingLawKind::shifted_normal) {
    for (std::size_t p = 0; p < w.pairs.size() && p < w.cg.theta.size(); ++p) {
      const double ri = g.r[w.pairs.i[p]], rj = g.r[w.pairs.j[p]], re = ri * rj / (ri + rj);
      const ContactParams& c = w.params(w.pairs.i[p], w.pairs.j[p]);
      el += 0.5 * c.rolling.stiffness * c.tangential.ks * re * re * w.cg.theta[p] * w.cg.theta[p];
    }
    for (std::size_t p = 0; p < w.wgrain.size() && p < w.cw.theta.size(); ++p) {
      const double re = g.r[w.wgrain[p]];
      const ContactParams& c = w.walls[w.wwall[p]].params;
      el += 0.5 * c.rolling.stiffness * c.tangential.ks * re * re * w.cw.theta[p] * w.cw.theta[p];
    }
  }
  return {kin + el + pot, plain + el};
}

// Cheap checks at every guard_every-th step, outside the step itself (world/step.hpp):
//  - tunnelling: a grain that moved more than max_step_move_fraction of the smallest radius
//    per step since the last check would cross a contact between two force evaluations;
//  - a non-finite position or spin, reported as such (the step's own flag names dt);
//  - energy: the leapfrog's discrete energy (guard_energy) rising above its lowest value by
//    more than a tenth of the grains' kinetic plus elastic energy, two checks in a row, with
//    no wall moving and no driven grain, is the scheme diverging
//    (reports/verification/stability.md: a pressed pair above its stable step).
void Simulation::check_guards() {
  const World& w = world_;
  const Grains& g = w.g;
  const std::size_t n = g.size();
  if (n == 0) return;
  double rmin = g.r[0];
  for (std::size_t k = 1; k < n; ++k) rmin = std::min(rmin, g.r[k]);
  if (guard_step_ >= 0 && guard_x_.size() == n && w.step > guard_step_) {
    const double per_step = 1.0 / double(w.step - guard_step_);
    const double limit = opt_.max_step_move_fraction * rmin;
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = g.x[k] - guard_x_[k], dy = g.y[k] - guard_y_[k];
      const double move = std::sqrt(dx * dx + dy * dy) * per_step;
      if (!std::isfinite(move) || !std::isfinite(g.omega[k])) {
        if (out_) write_snapshot();
        throw InstabilityError(fmt::format("unstable at step {} (t = {:.6g} s), grain {}: its position or spin became "
                                           "{} (x = {}, y = {}, omega = {}). dt/dt_critical = {:.3g}",
                                           w.step, w.t, k, "not finite", g.x[k], g.y[k], g.omega[k],
                                           w.dt / report_.time_step.dt_critical),
                               w.step, index_t(k));
      }
      if (move > limit) {
        if (out_) write_snapshot();
        throw InstabilityError(
            fmt::format("unstable at step {} (t = {:.6g} s), grain {}: it moves {:.3g} m per step ({:.3g} m/s), more "
                        "than {} of the smallest radius {:.3g} m; it would pass through grains or walls between two "
                        "force evaluations (tunnelling). Cause: a speed too high for dt = {:.4g} s (a grain velocity, a "
                        "wall's velocity or servo max_speed, or an impact too fast for the stiffness); lower dt or "
                        "the speed. The output written so far is kept{}",
                        w.step, w.t, k, move, move / w.dt, opt_.max_step_move_fraction, rmin, w.dt,
                        out_ ? " in '" + opt_.out_file + "'" : ""),
            w.step, index_t(k));
      }
    }
  }
  // body forces are counted in the potential energy; a wall that moves or a driven grain
  // does work that no energy of the grains accounts for, so the check is off then
  bool external = false;
  for (const auto& wl : w.walls) external = external || wl.motion != WallMotionKind::fixed;
  for (std::size_t k = 0; k < n && !external; ++k)  // a grain driven at a set velocity does work too
    external = ((g.inv_mx[k] == 0 || g.inv_my[k] == 0) && (g.vx[k] != 0 || g.vy[k] != 0)) ||
               (g.inv_i[k] == 0 && g.omega[k] != 0);
  // a body force changed since the last check (a stage setting, a ramp) did work too
  external = external || w.body_force_version != guard_body_version_;
  guard_body_version_ = w.body_force_version;
  if (external) {
    guard_energy_set_ = false;  // a new reference once the work stops
  } else {
    const GuardEnergy ge = guard_energy();
    if (!guard_energy_set_ || ge.e < guard_energy_) {
      guard_energy_ = ge.e;
      guard_energy_set_ = true;
    }
    // A rise above the lowest energy seen of more than a tenth of the grains' present kinetic
    // plus elastic energy, at two checks in a row. The discrete energy is exact for linear
    // springs and body forces, so a stable run only loses it (dissipation) or moves it by the
    // scheme's error where contacts open and close, O((w dt)^2) of a contact's energy; an
    // unstable mode grows by a factor per step, so its energy passes any fraction of itself
    // within a few checks. The round-off floor: 1e-12 of the energies compared.
    const double rise = ge.e - guard_energy_;
    if (rise > 0.1 * ge.scale + 1e-12 * (std::abs(ge.e) + std::abs(guard_energy_))) ++guard_rises_;
    else guard_rises_ = 0;
    if (guard_rises_ >= 2) {
      if (out_) write_snapshot();
      const double ratio = w.dt / report_.time_step.dt_critical;
      throw InstabilityError(
          fmt::format("unstable at step {} (t = {:.6g} s): the grains' energy (kinetic, elastic and potential, "
                      "{:.4g} J/m) rose {:.3g} J/m above its lowest value with no wall moving and no driven grain, "
                      "{:.3g} times their kinetic plus elastic energy: the scheme diverges. dt = {:.4g} s = {:.3g} x "
                      "the scheme's critical step {:.4g} s ({}){}",
                      w.step, w.t, ge.e, rise, rise / ge.scale, w.dt, ratio, report_.time_step.dt_critical,
                      report_.time_step.limiting,
                      ratio > 1 ? "; dt is above it (time_step.force): lower dt or eps"
                      : ratio > 0.3
                          ? "; a packing is stiffer than one contact (a grain pressed from several sides): lower dt "
                            "or eps"
                          : "; far below it, so look for a stiffness or damping out of proportion to the masses, or a "
                            "contact law's parameters (nu_n, nu_s, the rolling dashpot)"),
          w.step, -1);
    }
  }
  guard_x_.assign(g.x.begin(), g.x.end());
  guard_y_.assign(g.y.begin(), g.y.end());
  guard_step_ = w.step;
}

RunSummary Simulation::run(const StepHook& hook) {
  RunSummary sum;
  if (!opt_.quiet) {
    fmt::print(stderr, "dem2d {}: {} grains, {} walls, {} stages; neighbour search: {}\n", build_version(),
               world_.n_grains(), world_.walls.size(), scene_.stages.size(), report_.neighbour);
    const double ratio = world_.dt / report_.time_step.dt_critical;
    fmt::print(stderr, "dt = {:.6g} s = {:.3g} x the scheme's single-contact critical step {:.6g} s ({})\n", world_.dt,
               ratio, report_.time_step.dt_critical, report_.time_step.limiting);
    if (ratio > 1)
      fmt::print(stderr, "warning: dt is above the critical step (time_step.force = true): a contact of that kind "
                         "diverges; the guards stop the run when they see it\n");
  }
  check_state_finite(world_.step > 0 ? fmt::format("when the run resumes at step {}", world_.step)
                                      : std::string("at the start of the run"));
  const auto t0 = clock_type::now();
  const long long s0 = world_.step;
  try {
    with_model(world_, [&](auto model) { this->run_stages<decltype(model)>(sum, hook); });
  } catch (const h5::WriteError& e) {
    // The disk filled up or failed: nothing more is written (File skips its buffered rows),
    // the file is closed as it was at the last flush, and the run stops as a stopped run.
    const std::string path = opt_.out_file;
    try {
      out_.reset();
    } catch (...) {
    }
    throw InstabilityError(fmt::format("writing the output failed at step {} (t = {:.6g} s): {}. '{}' is readable up "
                                       "to its last flush{}",
                                       world_.step, world_.t, e.what(), path,
                                       path != final_file_ ? fmt::format("; '{}' is untouched", final_file_) : ""),
                           world_.step, -1);
  }
  sum.steps = world_.step - s0;
  sum.wall_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  sum.t_end = world_.t;
  sum.contacts = world_.count_contacts() + world_.count_wall_contacts();
  if (out_) {
    out_->set_attr("/", "wall_time_s", sum.wall_s);
    out_->set_attr("/", "steps", (long long)world_.step);
    finish_output(!sum.interrupted);
  }
  if (!opt_.quiet)
    fmt::print(stderr, "\ndone: {} steps in {:.3f} s ({:.3g} steps/s), t = {:.6g} s, {} contacts, {} rebuilds{}\n",
               sum.steps, sum.wall_s, sum.wall_s > 0 ? double(sum.steps) / sum.wall_s : 0.0, sum.t_end, sum.contacts,
               world_.rebuilds, out_ ? ", output '" + opt_.out_file + "'" : "");
  return sum;
}

}  // namespace dem2d
