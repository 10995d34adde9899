#include "sample/equilibrium_stage.hpp"

#include "measure/packing.hpp"
#include "walls/wall_motion.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace dem2d::sample {

double servo_wall_stress(const Wall& w, const std::vector<Wall>& all) {
  return -w.force.dot(w.servo.direction) / servo_loaded_length(w, all);
}

StageHooks equilibrium_stage(const EquilibriumCriterion& c, std::shared_ptr<EquilibriumState> st,
                             std::function<void(const World&, const EquilibriumState&)> progress) {
  StageHooks h;
  // The world the stage runs in, known from on_start on (the hooks outlive no run).
  auto world = std::make_shared<const World*>(nullptr);
  h.on_start = [c, st, world](World& w) {
    *world = &w;
    st->walls.clear();
    for (std::size_t k = 0; k < w.walls.size(); ++k)
      if (w.walls[k].motion == WallMotionKind::servo) st->walls.push_back(int(k));
    if (st->walls.empty())
      throw InputError(fmt::format("{}: no servo-controlled wall to bring to its target stress", c.label));
    st->stress.assign(st->walls.size(), 0.0);
    st->unbalanced = std::numeric_limits<double>::infinity();
    st->reached = false;
    st->t_start = w.t;
  };
  h.observe_every = c.check_every;
  h.observe = [c, st](const World& w) {
    bool ok = true;
    for (std::size_t k = 0; k < st->walls.size(); ++k) {
      const Wall& wl = w.walls[std::size_t(st->walls[k])];
      st->stress[k] = servo_wall_stress(wl, w.walls);
      const double target = wl.servo.target_stress;
      ok = ok && std::abs(st->stress[k] - target) <= c.stress_tolerance * target;
    }
    // The contact list is only needed once the walls carry their targets.
    if (!ok) {
      st->unbalanced = std::numeric_limits<double>::infinity();
      return;
    }
    st->unbalanced = measure::unbalanced_force_ratio_loaded(w.g, w.contact_records(true));
    if (st->unbalanced < c.unbalanced_tolerance) {
      st->reached = true;
      if (c.keep_state) st->state = w;  // the state at t_k
    }
  };
  h.done = [c, st, world, progress]() {
    const World& w = **world;
    if (progress) progress(w, *st);
    if (st->reached) return true;
    if (w.t - st->t_start >= c.max_time) {
      std::string walls;
      for (std::size_t k = 0; k < st->walls.size(); ++k)
        walls += fmt::format("{}{} {:.4g} kPa (target {:.4g})", k ? ", " : "", w.walls[std::size_t(st->walls[k])].name,
                             st->stress[k] / 1e3, w.walls[std::size_t(st->walls[k])].servo.target_stress / 1e3);
      throw InputError(fmt::format(
          "{}: no static equilibrium after {} = {} s of simulated time (step {}): unbalanced force ratio {:.3g} "
          "(tolerance {}; inf: not evaluated while a wall is off its target by more than {:.3g} %), wall stresses {}{}",
          c.label, c.max_time_key, c.max_time, w.step, st->unbalanced, c.unbalanced_tolerance, 100 * c.stress_tolerance, walls,
          c.hint.empty() ? "" : "; " + c.hint));
    }
    return false;
  };
  return h;
}

}  // namespace dem2d::sample
