// tangential_laws_tray: thesis 3.5.2, Fig. 3.10-3.12. Two grains r1 = r2 = 5 mm (Table 3.2)
// in a tray: a floor and two vertical side walls, inner width L < 4 r. Grain 2 sits on the
// floor against the left wall; grain 1 touches the right wall and grain 2, above it. Gravity
// acts from t = 0; both grains translate only (thesis 3.5: rotation locked). Four laws:
//   - Coulomb and visco-plastic: friction cannot hold grain 1, which reaches the bottom;
//   - visco-elastic and stick-slip: grain 1 comes to rest above the bottom, wedged between
//     grain 2 and the right wall; its contact forces balance its weight and the grain-grain
//     tangential force stays constant (thesis: near 0.6 N, reported here as information).
//
// Choice of L. For rigid grains any L < 4 r would wedge grain 1 on normal forces alone (the
// line of centres makes an angle alpha > 0 with the horizontal, N sin(alpha) = m g), so the
// comparison of alpha with the friction angle does not decide the test; deformability does.
// "L is selected sufficiently large so that the normal forces alone cannot support the weight
// of grain 1" (thesis 3.5.2). Derived here: write L = 4 r - e and let grain 1 sit a height y
// above grain 2. Frictionless, the three horizontal contacts (left wall, grain-grain, right
// wall) carry about the same force N = kn delta, and closing the geometry gives
// y^2 = 4 r (e - 3 delta) with N y / (2 r) = m g. Eliminating delta, a supported position
// exists only if e >= 3 y*^2 / (4 r) with y* = (12 r^2 m g / kn)^(1/3): e >= 20.3 um for
// Table 3.2 (checked by running the scene without friction: e = 10 and 18 um fall, 30 um is
// held). We take e = 10 um, half that limit: L = 19.99 mm, alpha = 2.6 deg, and grain 1
// starts 0.447 mm above the bottom position. With friction (mu_s = 0.5 at the two contacts of
// grain 1) the weight needs only N >= m g / (2 mu_s + sin alpha) = 2 N/m, which the wedge
// gives after a fall of about 2.5 % of that height: the spring laws can hold it.
//
// Coulomb (Fs = -mu_k Fn sign(Vs), sign(0) = 0) has no friction at rest. Wedged, grain 1 is
// brought almost to rest, then Vs changes sign nearly every step and Fs jumps between
// +mu_k Fn and -mu_k Fn (thesis Fig. 3.12a). The explicit step resolves this chatter only to
// O(dt): grain 1 creeps down at a speed proportional to dt (measured: the bottom is reached
// after 0.73, 2.9 and 11.6 s at dt x4, x1, x0.25). So the thesis's Coulomb result holds at
// any finite step, but as dt -> 0 the creep vanishes (the exact Coulomb solution would stick);
// the Coulomb run is therefore given a time budget proportional to 1/dt.
#include "verification/tangential_laws_tray.hpp"

#include "verification/case_support.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace dem2d::verify {

double TrayGeometry::dy0() const { return std::sqrt(4 * r * r - dx() * dx()); }

Scene tray_scene(TangentialLawKind law, double dt_factor, const TrayGeometry& geo, double hold_time) {
  const ContactParams c = table_3_2();
  const double rho = 2600.0, g = 9.81, r = geo.r, L = geo.L(), dy0 = geo.dy0();
  Scene s = base_scene(c, rho);
  s.tangential = law;
  s.gravity = Vec2(0.0, -g);
  s.groups[0].lock_rotation = true;
  s.time_step.eps = 0.02 * dt_factor;  // dt = 2.6e-6 s at the default (thesis eq. 2.27)
  // grain 1 (index 0) touching the right wall and grain 2 (index 1); grain 2 touching the
  // floor and the left wall; all at zero overlap ("almost touching").
  s.grains.inline_grains = {grain(L - r, r + dy0, r), grain(r, r, r)};
  s.walls = {wall("floor", Vec2(0, 0), Vec2(L, 0), c), wall("left", Vec2(0, 0), Vec2(0, 0.03), c),
             wall("right", Vec2(L, 0), Vec2(L, 0.03), c)};
  // Fall until grain 1 touches the floor (y1 < r), or hold_time; then 0.2 s at rest.
  StageSpec fall = stage("fall", 0.0);
  fall.end.quantity = "grains.0.y";
  fall.end.compare = Compare::below;
  fall.end.value = r;
  fall.end.max_duration = hold_time;
  s.stages = {fall, stage("rest", 0.2)};
  return s;
}

TrayRun tray_run(TangentialLawKind law, double dt_factor, const TrayGeometry& geo, double hold_time,
                 std::size_t bin_steps, const ScenePatchPtr& patch) {
  const double r = geo.r;
  const Scene s = tray_scene(law, dt_factor, geo, hold_time);
  TrayRun o;
  o.height = o.ft_gg = o.fn_gg = BinnedSeries(bin_steps);
  double t_end = 0;
  std::vector<std::pair<double, double>> ft_hist;  // (t, grain-grain ft)
  auto hook = [&](const World& w) {
    o.dt = w.dt;
    t_end = w.t;
    o.y_end = w.g.y[0];
    if (o.t_bottom < 0 && w.g.y[0] < r) o.t_bottom = w.t;
    // vertical contact force on grain 1, summed from its contacts (force on the first body
    // of a pair is (fx, fy); grain 1 is index 0, so always the first body)
    double fy = 0, ft_gg = 0, fn_gg = 0, fw = 0;
    for (std::size_t p = 0; p < w.pairs.size(); ++p)
      if (w.pairs.i[p] == 0 && w.cg.normal_force(p) > 0) {
        const PairState ps = w.pair_state(p);
        fy += w.cg.force[p].fy; ft_gg = ps.ft; fn_gg = ps.fn;
        // force on i is -Fn n + Ft s, s = (-ny, nx): vertical parts -Fn ny and Ft nx
        o.w_normal_gg = -ps.fn * ps.ny;
        o.w_friction_gg = ps.ft * ps.nx;
      }
    for (std::size_t p = 0; p < w.wgrain.size(); ++p)
      if (w.wgrain[p] == 0) { fy += w.cw.fy[p]; fw += w.cw.fy[p]; }
    o.fy_contacts = fy;
    o.w_walls = fw;
    ft_hist.push_back({w.t, ft_gg});
    if (bin_steps > 0) {
      o.height.add(w.t, w.g.y[0] - r);
      o.ft_gg.add(w.t, ft_gg);
      o.fn_gg.add(w.t, fn_gg);
    }
  };
  o.wall_s = run_in_memory(s, hook, patch);
  if (bin_steps > 0) { o.height.finish(); o.ft_gg.finish(); o.fn_gg.finish(); }
  o.ft_gg_end = ft_hist.back().second;
  // constancy of the grain-grain tangential force over the last second
  for (const auto& [t, f] : ft_hist)
    if (t >= t_end - 1.0) o.ft_gg_dev = std::max(o.ft_gg_dev, std::fabs(f - o.ft_gg_end));
  return o;
}

namespace {

std::vector<Result> run_case(const Options& opt) {
  const TrayGeometry geo;
  const double r = geo.r, dy0 = geo.dy0();
  const double m = 2600.0 * pi * r * r, g = 9.81;
  std::vector<Result> out;
  struct Law { const char* name; TangentialLawKind kind; bool held; };
  const Law laws[] = {{"coulomb", TangentialLawKind::coulomb, false},
                      {"visco_plastic", TangentialLawKind::visco_plastic, false},
                      {"visco_elastic", TangentialLawKind::visco_elastic, true},
                      {"stick_slip", TangentialLawKind::stick_slip, true}};
  for (const auto& law : laws) {
    // Coulomb's creep speed scales with dt (header): 8 s / dt_factor, where it needs 2.9 s /
    // dt_factor. The others are run for the 3 s of the thesis's Fig. 3.11.
    const double hold = law.kind == TangentialLawKind::coulomb ? 8.0 / opt.dt_factor : 3.0;
    const TrayRun o = tray_run(law.kind, opt.dt_factor, geo, hold, 0, opt.patch);
    // Fall fraction: 0 at the start, 1 when grain 1 touches the floor (y1 = r).
    const double frac = (r + dy0 - o.y_end) / dy0;
    const std::string tb = o.t_bottom >= 0 ? fmt::format("bottom reached at t = {:.4g} s", o.t_bottom) : "bottom not reached";
    if (!law.held) {
      // Resting on the floor, grain 1 sinks into it by at most m g / kn = 0.17 um, 3.7e-4 of
      // the fall: tolerance 1e-3 on the fraction.
      std::string note = fmt::format("fall fraction 1 = reaches the bottom (thesis Fig. 3.11); {}", tb);
      if (law.kind == TangentialLawKind::coulomb)
        note += "; creep by sign chatter, time ~ 1/dt (thesis: 'cannot remain suspended')";
      else
        note += "; thesis: t = 2.65 s";
      out.push_back(Result::compare(std::string(law.name) + "_fall_fraction", o.dt, frac, 1.0, 1e-3, o.wall_s, note, true));
    } else {
      // Held: the frictional hold needs a fall of about 2.5 % (header); the tangential springs
      // stretch on top of that. 0.1 is four times that estimate and ten times below the
      // fraction 1 of a grain that reaches the bottom.
      out.push_back(Result::compare(std::string(law.name) + "_fall_fraction", o.dt, frac, 0.0, 0.1, o.wall_s,
                                    fmt::format("fall fraction 0 = held above the bottom (thesis Fig. 3.11); {}; "
                                                "y1 - r = {:.4g} m at the end", tb, o.y_end - r), true));
      // At rest the contact forces on grain 1 carry its weight; the overlaps (~0.3 um) are
      // differences of positions 1e4 times larger, so round-off is ~1e-12: tolerance 1e-9.
      out.push_back(Result::compare(std::string(law.name) + "_vertical_balance", o.dt, o.fy_contacts, m * g, 1e-9,
                                    o.wall_s, fmt::format("sum of vertical contact forces on grain 1 = m g at the end; "
                                                          "grain-grain normal {:.3g}, grain-grain friction {:.3g}, right "
                                                          "wall {:.3g} N/m", o.w_normal_gg, o.w_friction_gg, o.w_walls)));
      // Stuck contacts at rest: the grain-grain tangential force is constant over the last
      // second, to round-off of the spring (1e-9 relative).
      out.push_back(Result::compare(std::string(law.name) + "_ft_grain_grain_constant", o.dt,
                                    o.ft_gg_dev / std::fabs(o.ft_gg_end), 0.0, 1e-9, o.wall_s,
                                    fmt::format("max |Ft - Ft_end| / |Ft_end| over the last 1 s; Ft_end = {:.4g} N/m "
                                                "(thesis Fig. 3.12: near 0.6 N; here the wedge angle is "
                                                "2.6 deg, so friction carries nearly all of m g = {:.3g} N/m over two "
                                                "contacts)", o.ft_gg_end, m * g), true));
    }
  }
  return out;
}

}  // namespace

Case case_tangential_laws_tray() {
  Case k{"tangential_laws_tray",
         "Two grains r = 5 mm in a tray of width 4r - 10 um under gravity, four friction laws (Table 3.2): Coulomb and "
         "visco-plastic let the upper grain reach the bottom, visco-elastic and stick-slip hold it; weight balance, "
         "constant grain-grain friction.",
         "Thesis 3.5.2 and Fig. 3.10-3.12",
         run_case};
  return k;
}

}  // namespace dem2d::verify
