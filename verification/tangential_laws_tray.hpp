// The scene of thesis 3.5.2 (Figs. 3.10-3.12): two grains r = 5 mm (Table 3.2, rotation
// locked) in a tray of inner width L = 4 r - e, gravity from t = 0, one tangential law; and
// what is recorded of it. The verification case tangential_laws_tray and the laws study
// both run it through tray_run (the choice of e is argued in tangential_laws_tray.cpp).
#pragma once
#include "scene/scene_patch.hpp"
#include "scene/scene.hpp"
#include "verification/binned_series.hpp"

namespace dem2d::verify {

struct TrayGeometry {
  double r = 5e-3;     // both grains
  double e = 10e-6;    // 4 r - L: half the least gap at which normal forces alone hold grain 1
  double L() const { return 4 * r - e; }
  double dx() const { return L() - 2 * r; }
  // height of grain 1's centre above grain 2's at the start (the two touching)
  double dy0() const;
};

struct TrayRun {
  double y_end = 0, t_bottom = -1, fy_contacts = 0, ft_gg_end = 0, ft_gg_dev = 0;
  double wall_s = 0, dt = 0;
  double w_normal_gg = 0, w_friction_gg = 0, w_walls = 0;  // shares of the weight at the end
  // per bin of steps (empty when bin_steps = 0): grain 1's height above the floor y1 - r,
  // the grain-grain tangential and normal forces (force on grain 1 along s)
  BinnedSeries height, ft_gg, fn_gg;
};

// The scene: grain 1 (index 0) touching the right wall and grain 2; grain 2 on the floor in
// the left corner; a stage "fall" until grain 1 touches the floor or hold_time, then "rest"
// for 0.2 s.
Scene tray_scene(TangentialLawKind law, double dt_factor, const TrayGeometry& geo, double hold_time);

// Runs it; bin_steps > 0 also keeps the series, one bin per bin_steps steps.
TrayRun tray_run(TangentialLawKind law, double dt_factor, const TrayGeometry& geo, double hold_time,
                 std::size_t bin_steps = 0, const ScenePatchPtr& patch = nullptr);

}  // namespace dem2d::verify
