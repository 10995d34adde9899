// The rolling law where it is used: in the solver, with several contacts, the relative
// rotation imposed and sustained by the neighbours, at slow and fast rates and two time
// steps. At every contact that rolls the torque must be lambda Fn of thesis eq. 4.5-4.6 to
// round-off, whatever the rate and dt.
#include "contact/rolling_shifted_normal.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <boost/test/unit_test.hpp>
#include <cmath>

using namespace dem2d;

namespace {

MaterialSpec sand() {
  MaterialSpec m;
  m.name = "sand";
  m.contact.normal = {1.2e7, 41.38};
  m.contact.tangential = {9.6e6, 33.10, 0.5, 0.4};
  m.contact.rolling = {0.0, 0.5, 1.0};
  return m;
}

GroupSpec group(const char* name, std::optional<double> omega, bool fixed) {
  GroupSpec g;
  g.name = name; g.material = "sand";
  g.omega = omega;
  if (fixed) g.velocity = Vec2(0, 0);
  return g;
}

// A grain of radius 0.5 mm turned at a prescribed spin inside a ring of three fixed, non-
// turning grains of radii 0.4, 0.7 and 1.0 mm, each pressed by a different overlap: three
// contacts of different lambda Fn, with a relative spin the law cannot stop.
Scene spun_grain(double spin, double dt, RollingLeverKind lever) {
  Scene s;
  s.source_file = "(test)";
  s.materials.push_back(sand());
  s.groups.push_back(group("spun", spin, true));
  s.groups.push_back(group("ring", 0.0, true));
  s.tangential = TangentialLawKind::stick_slip;
  s.rolling = RollingLawKind::shifted_normal;
  s.rolling_lever = lever;
  s.neighbour = NeighbourKind::all_pairs;
  const double rc = 0.5e-3;
  GrainSpec c; c.r = rc; c.group = "spun";
  s.grains.inline_grains.push_back(c);
  const double radii[3] = {0.4e-3, 0.7e-3, 1.0e-3}, overlaps[3] = {1e-6, 3e-6, 6e-6};
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0, d = rc + radii[k] - overlaps[k];
    GrainSpec g; g.r = radii[k]; g.x = d * std::cos(a); g.y = d * std::sin(a); g.group = "ring";
    s.grains.inline_grains.push_back(g);
  }
  StageSpec st; st.name = "spin"; st.end.duration = 1.0;
  s.stages.push_back(st);
  s.time_step.dt = dt;
  return s;
}

struct Seen {
  long contacts = 0, at_cap = 0;
  double worst = 0.0;  // largest | |M| / (lambda Fn) - 1 | over the contacts that roll
};

// Steps until every spring has rolled past its elastic angle, then compares each contact's
// torque with lambda Fn over `check` further steps.
template <class Lever>
Seen run_and_compare(World& w, long steps, long check) {
  Seen seen;
  with_model(w, [&](auto model) {
    using S = Stepper<decltype(model)>;
    for (long n = 0; n < steps + check; ++n) {
      const bool due = n >= steps;
      S::step(w, [&](const World& v) {
        for (std::size_t p = 0; p < v.pairs.size(); ++p) {
          const PairState ps = v.pair_state(p);
          if (ps.fn <= 0) continue;
          const double ri = v.g.r[v.pairs.i[p]], rj = v.g.r[v.pairs.j[p]];
          const double spin = v.hot[v.pairs.i[p]].w - v.hot[v.pairs.j[p]].w;
          ++seen.contacts;
          double cap_i, cap_j;
          if constexpr (Lever::same) {
            cap_i = cap_j = shifted_normal_lever(0.5, 2.0 * ri * rj / (ri + rj), ps.delta) * ps.fn;
          } else {
            cap_i = shifted_normal_lever(0.5, ri, ps.delta) * ps.fn;
            cap_j = shifted_normal_lever(0.5, rj, ps.delta) * ps.fn;
          }
          // against the relative spin: -cap on i, +cap on j for spin > 0
          const double s = spin > 0 ? 1.0 : -1.0;
          const double ei = std::fabs(ps.torque / (-s * cap_i) - 1.0), ej = std::fabs(ps.torque_j / (s * cap_j) - 1.0);
          seen.worst = std::max({seen.worst, ei, ej});
          seen.at_cap += (ei < 1e-9 && ej < 1e-9);
        }
      }, due);
    }
  });
  return seen;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(rolling_in_contact)

BOOST_AUTO_TEST_CASE(imposed_spin_gets_lambda_fn_at_every_contact_rate_and_dt) {
  for (RollingLeverKind lever : {RollingLeverKind::harmonic, RollingLeverKind::own})
    for (double dt : {1e-7, 5e-8})
      for (double spin : {0.05, 50.0, -0.05}) {
        World w = build_world(spun_grain(spin, dt, lever));
        // the largest elastic angle of the three contacts, at the larger of the two caps
        double theta = 0.0;
        for (std::size_t k = 1; k < 4; ++k) {
          const double ri = w.g.r[0], rj = w.g.r[k], re = ri * rj / (ri + rj);
          const double delta = ri + rj - std::hypot(w.g.x[k] - w.g.x[0], w.g.y[k] - w.g.y[0]);
          const double lam = std::max(shifted_normal_lever(0.5, std::max(ri, rj), delta),
                                      shifted_normal_lever(0.5, 2.0 * re, delta));
          theta = std::max(theta, lam * 1.2e7 * delta / (9.6e6 * re * re));
        }
        const long steps = long(1.1 * theta / (std::fabs(spin) * dt)) + 5;
        const Seen s = lever == RollingLeverKind::own ? run_and_compare<LeverOwn>(w, steps, 200)
                                                       : run_and_compare<LeverHarmonic>(w, steps, 200);
        BOOST_TEST_MESSAGE("lever " << int(lever) << " dt " << dt << " spin " << spin << ": " << s.at_cap << " of "
                                    << s.contacts << " contact-steps at lambda Fn, worst relative error " << s.worst);
        BOOST_TEST(s.contacts == 600);  // three contacts over 200 observed steps
        BOOST_TEST(s.worst < 1e-9);
      }
}

// A free grain rolled between two walls that move in opposite directions: its spin is not
// prescribed but imposed by friction at the walls, slowly. Both wall contacts roll, so each
// carries lambda Fn (the grain's own radius on a wall).
BOOST_AUTO_TEST_CASE(grain_rolled_by_moving_walls_gets_lambda_fn) {
  for (double dt : {1e-7, 5e-8})
    for (double v : {1e-3, 1e-1}) {
      Scene s;
      s.source_file = "(test)";
      s.materials.push_back(sand());
      s.groups.push_back(group("g", std::nullopt, false));
      s.tangential = TangentialLawKind::stick_slip;
      s.rolling = RollingLawKind::shifted_normal;
      const double r = 0.5e-3, delta = 3e-6;
      GrainSpec g; g.r = r; g.group = "g";
      s.grains.inline_grains.push_back(g);
      auto wall = [&](const char* name, double y, double vx) {
        WallSpec ws;
        ws.name = name; ws.a = Vec2(-0.05, y); ws.b = Vec2(0.05, y); ws.contact = sand().contact;
        ws.motion = WallMotionKind::translate;
        ws.velocity.push_back(VelocityPiece{0.0, Vec2(vx, 0.0)});
        s.walls.push_back(ws);
      };
      wall("bottom", -(r - delta), -v);
      wall("top", r - delta, v);
      StageSpec st; st.name = "roll"; st.end.duration = 1.0;
      s.stages.push_back(st);
      s.time_step.dt = dt;
      World w = build_world(s);
      // theta_cap = lambda Fn / (ks r^2) at the relative spin v / r, times 20 for the start
      const double theta = shifted_normal_lever(0.5, r, delta) * 1.2e7 * delta / (9.6e6 * r * r);
      const long steps = long(20.0 * theta / ((v / r) * dt)) + 2000;
      long rolling = 0, checked = 0;
      double worst = 0.0;
      with_model(w, [&](auto model) {
        using S = Stepper<decltype(model)>;
        for (long n = 0; n < steps + 500; ++n)
          S::step(w, [&](const World& x) {
            for (std::size_t q = 0; q < x.wgrain.size(); ++q) {
              const PairState ps = x.wall_state(q);
              if (ps.fn <= 0) continue;
              ++checked;
              const double cap = shifted_normal_lever(0.5, r, ps.delta) * ps.fn;
              const double e = std::fabs(std::fabs(ps.torque) / cap - 1.0);
              worst = std::max(worst, e);
              rolling += e < 1e-9;
            }
          }, n >= steps);
      });
      BOOST_TEST_MESSAGE("dt " << dt << " v " << v << ": " << rolling << " of " << checked
                               << " wall contact-steps at lambda Fn, worst " << worst << ", spin " << w.g.omega[0]
                               << " (v/r " << v / r << ")");
      BOOST_TEST(checked == 1000);
      BOOST_TEST(worst < 1e-9);
      BOOST_TEST(std::fabs(w.g.omega[0]) > 0.5 * v / r);  // it rolls
    }
}

BOOST_AUTO_TEST_SUITE_END()
