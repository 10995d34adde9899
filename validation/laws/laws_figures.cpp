// The laws study's figures, one per thesis figure (and a zoom or second panel where the
// thesis has two), each with the analytic curve where the law gives one.
#include "validation/laws/laws_data.hpp"

#include "plot/pictures.hpp"

#include <algorithm>
#include <cmath>

namespace dem2d::laws {

namespace {


plot::Line level(std::string title, double x0, double x1, double y, std::string style = "lines dt 2") {
  return plot::make_line(std::move(title), {x0, x1}, {y, y}, std::move(style));
}

// Fig. 3.9: friction force and slip against the relative displacement of the driven grain.
void draw_driven(const verify::DrivenGrainRun& d, const std::string& out) {
  const double hi = d.mu_s * d.Fn, lo = (2 * d.mu_k - d.mu_s) * d.Fn;
  std::vector<double> X, F, S;
  for (std::size_t k = 0; k < d.x.size(); ++k) {
    const double u = d.x[k] - d.x[0];
    X.push_back(u * 1e9);
    F.push_back(d.ft[k]);
    S.push_back((u - std::abs(d.ds[k])) * 1e9);
  }
  const double x_end = X.back() * 1e-9;
  // The law's continuous sawtooth (thesis 3.4 with eq. 3.5 and 3.8): Fs = Ks u + nu_s V up
  // to mu_s Fn at u = x_first, then each tooth from Fs_min + nu_s V back up to mu_s Fn over
  // period_law; the slip is a staircase of steps period_law at the same displacements.
  std::vector<double> ax, ay, sx, sy;
  ax = {0.0, d.x_first * 1e9, d.x_first * 1e9};
  ay = {d.nu_s * d.V, hi, lo};
  sx = {0.0, d.x_first * 1e9};
  sy = {0.0, 0.0};
  double slip = 0;
  for (double u = d.x_first; u < x_end;) {
    const double u1 = std::min(u + d.period_law, x_end);
    ax.push_back(u * 1e9); ay.push_back(lo + d.nu_s * d.V);
    ax.push_back(u1 * 1e9); ay.push_back(lo + d.nu_s * d.V + d.ks * (u1 - u));
    slip += d.period_law;
    sx.push_back(u * 1e9); sy.push_back(slip * 1e9);
    sx.push_back(u1 * 1e9); sy.push_back(slip * 1e9);
    if (u1 < x_end) { ax.push_back(u1 * 1e9); ay.push_back(lo); }
    u = u1;
  }
  const double x1 = X.back();
  plot::plot_lines({plot::make_line("simulation", X, F), plot::make_line("analytic sawtooth (eq. 3.5-3.8)", ax, ay, "lines dt 3 lc rgb 'black'"),
                    level("mu_s Fn", 0, x1, hi), level("mu_k Fn (mean)", 0, x1, d.mu_k * d.Fn),
                    level("(2 mu_k - mu_s) Fn", 0, x1, lo)},
                   "relative displacement [nm]", "friction force Fs [N/m]", out + "/fig_3_09_friction.png", false, false,
                   "Fig. 3.9: driven grain, V = 1e-5 m/s, stick-slip law");
  plot::plot_lines({plot::make_line("simulation", X, S), plot::make_line("analytic staircase", sx, sy, "lines dt 3 lc rgb 'black'")},
                   "relative displacement [nm]", "slip (displacement - spring) [nm]", out + "/fig_3_09_slip.png", false, false,
                   "Fig. 3.9: slip of the driven grain");
}

// Figs. 3.11-3.12: height of grain 1 and the grain-grain friction against time, every law.
void draw_tray(const std::vector<TrayLaw>& laws, const std::string& out) {
  std::vector<plot::Line> h, f;
  double t_end = 0;
  for (const auto& l : laws) {
    const auto& H = l.run.height;
    std::vector<double> y;
    for (double v : H.last) y.push_back(v * 1e3);
    h.push_back(plot::make_line(l.title, H.t, y));
    t_end = std::max(t_end, H.t.back());
    // friction on grain 1 holding it up is -Ft (the grain-grain normal points down-left from
    // grain 1, so s has a negative vertical part); Coulomb changes sign nearly every step, so
    // it is drawn as the band it fills in each bin
    const auto& B = l.run.ft_gg;
    std::vector<double> x, v;
    if (l.name == "coulomb") {
      B.band(x, v);
      for (double& q : v) q = -q;
      f.push_back(plot::make_line(l.title + " (band of each 1.3 ms)", x, v, "lines"));
    } else {
      for (double q : B.mean) v.push_back(-q);
      f.push_back(plot::make_line(l.title, B.t, v));
    }
  }
  h.push_back(level("floor", 0, t_end, 0.0, "lines dt 2 lc rgb 'black'"));
  plot::plot_lines(h, "time [s]", "height of grain 1 above the floor, y1 - r [mm]", out + "/fig_3_11_height.png", false, false,
                   "Fig. 3.11: two grains in a tray (r = 5 mm)");
  plot::plot_lines(f, "time [s]", "grain-grain tangential force holding grain 1 [N/m]", out + "/fig_3_12_ft.png", false, false,
                   "Fig. 3.12: grain-grain tangential force");
  // the thesis's panels b-c: the other laws at their own scale
  std::vector<plot::Line> small;
  for (std::size_t k = 0; k < laws.size(); ++k)
    if (laws[k].name != "coulomb") small.push_back(f[k]);
  if (!small.empty())
    plot::plot_lines(small, "time [s]", "grain-grain tangential force holding grain 1 [N/m]", out + "/fig_3_12b_ft_small.png",
                     false, false, "Fig. 3.12b: visco-plastic and spring laws");
}

// Figs. 3.14-3.15: the tilting plate.
void draw_incline(const InclineFigures& F, const std::string& out) {
  // Fig. 3.14a: Fs / P and tan(beta) against time, with sin(beta) (Fs = P sin beta before
  // the onset) and the steady level (2 mu_k - mu_s) Fn / P during the hold
  std::vector<double> sb_t, sb;
  for (std::size_t k = 0; k < F.tan_beta.size(); ++k)
    if (F.tan_beta.t[k] <= F.t_stop) {
      sb_t.push_back(F.tan_beta.t[k]);
      sb.push_back(std::sin(std::atan(F.tan_beta.last[k])));
    }
  std::vector<double> bx, by;
  F.fs_over_p.band(bx, by);
  const double t1 = F.tan_beta.t.back();
  plot::plot_lines({plot::make_line("Fs / P (simulation)", bx, by, "lines"), plot::make_line("tan(beta)", F.tan_beta.t, F.tan_beta.last),
                    plot::make_line("analytic sin(beta) (Fs = P sin beta)", sb_t, sb, "lines dt 3 lc rgb 'black'"),
                    level("mu_s", 0, t1, F.mu_s, "lines dt 2 lc rgb 'gray'"),
                    level("(2 mu_k - mu_s) Fn / P, steady sliding", F.t_stop, t1, (2 * F.mu_k - F.mu_s) * F.fn_hold / F.P)},
                   "time [s]", "Fs / P,  tan(beta)", out + "/fig_3_14_friction_tanb.png", false, false,
                   "Fig. 3.14a: friction force and tan(beta), plate turned at 0.5 rad/s then held");
  // Fig. 3.14b: zoom on the hold
  std::vector<double> zx, zy;
  F.fs_zoom.band(zx, zy);
  for (double& t : zx) t = (t - F.t_stop) * 1e3;
  const double z1 = zx.back();
  const double fn = F.fn_hold;
  plot::plot_lines({plot::make_line("Fs (simulation)", zx, zy, "lines"), level("mu_s Fn", 0, z1, F.mu_s * fn),
                    level("mu_k Fn", 0, z1, F.mu_k * fn), level("(2 mu_k - mu_s) Fn", 0, z1, (2 * F.mu_k - F.mu_s) * fn)},
                   "time after the plate stops [ms]", "friction force Fs [N/m]", out + "/fig_3_14b_zoom.png", false, false,
                   "Fig. 3.14b: transition, stick-slip and steady sliding at tan(beta) = mu_s");
  // Fig. 3.15: velocity, with the slopes of the resolved stick-slip (mean mu_k Fn) from the
  // first slip and of steady sliding (Fs_min) from its start
  std::vector<double> vx, vy;
  for (std::size_t k = 0; k < F.v_hold.size(); ++k) {
    vx.push_back((F.v_hold.t[k] - F.t_stop) * 1e3);
    vy.push_back(F.v_hold.last[k] * 1e3);
  }
  const double b = F.beta_hold;
  const double a_k = F.g * (std::sin(b) - F.mu_k * std::cos(b));
  const double a_s = F.g * (std::sin(b) - (2 * F.mu_k - F.mu_s) * std::cos(b));
  const double ts = (F.t_first_slip - F.t_stop) * 1e3, tq = (F.t_steady - F.t_stop) * 1e3, te = vx.back();
  plot::plot_lines({plot::make_line("simulation", vx, vy),
                    plot::make_line("g (sin b - mu_k cos b): mean friction mu_k Fn", {ts, te}, {0.0, a_k * (te - ts)}, "lines dt 2"),
                    plot::make_line("g (sin b - (2 mu_k - mu_s) cos b): steady sliding", {tq, te},
                         {F.v_steady * 1e3, F.v_steady * 1e3 + a_s * (te - tq)}, "lines dt 3 lc rgb 'black'")},
                   "time after the plate stops [ms]", "down-slope velocity [mm/s]", out + "/fig_3_15_velocity.png", false, false,
                   "Fig. 3.15: translation velocity at tan(beta) = mu_s");
  // its first milliseconds: the stick-slip phase, where the acceleration grows
  std::vector<double> wx, wy;
  for (std::size_t k = 0; k < F.v_zoom.size(); ++k) {
    wx.push_back((F.v_zoom.t[k] - F.t_stop) * 1e3);
    wy.push_back(F.v_zoom.last[k] * 1e3);
  }
  const double we = wx.back();
  plot::plot_lines({plot::make_line("simulation", wx, wy),
                    plot::make_line("g (sin b - mu_k cos b): mean friction mu_k Fn", {ts, we}, {0.0, a_k * (we - ts)}, "lines dt 2"),
                    plot::make_line("g (sin b - (2 mu_k - mu_s) cos b): steady sliding", {tq, we},
                         {F.v_steady * 1e3, F.v_steady * 1e3 + a_s * (we - tq)}, "lines dt 3 lc rgb 'black'")},
                   "time after the plate stops [ms]", "down-slope velocity [mm/s]", out + "/fig_3_15b_velocity_start.png", false,
                   false, "Fig. 3.15: the first milliseconds (transition, stick-slip, steady sliding)");
}

}  // namespace

void draw_figures(const Data& d, const std::string& out) {
  draw_driven(d.driven, out);
  draw_tray(d.tray, out);
  draw_incline(d.incline, out);
}

}  // namespace dem2d::laws
