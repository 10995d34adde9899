// What the laws study keeps of its runs for its figures (the Report carries numbers only):
// the series of the three scenes, reduced to what the thesis's figures plot.
#pragma once
#include "verification/binned_series.hpp"
#include "verification/tangential_laws_tray.hpp"
#include "verification/tangential_stick_slip_driven.hpp"

#include <string>
#include <vector>

namespace dem2d::laws {

struct TrayLaw {
  std::string name;   // "coulomb", "visco_plastic", "visco_elastic", "stick_slip"
  std::string title;  // for the key
  verify::TrayRun run;
};

// The tilting plate, in the frame of the thesis's Fig. 3.14-3.15.
struct InclineFigures {
  double P = 0, mu_s = 0, mu_k = 0, g = 0;
  double t_stop = 0;        // the plate stops turning
  double beta_hold = 0;     // angle it is held at
  double t_first_slip = 0;  // first slip of the contact
  double t_steady = 0;      // start of steady sliding (every step slips from here on)
  double v_steady = 0;      // down-slope velocity then [m/s]
  double fn_hold = 0;       // mean normal force over the steady sliding [N/m]
  verify::BinnedSeries fs_over_p, tan_beta;  // whole test, Fs / P and tan(beta)
  verify::BinnedSeries v_hold;               // from the stop on: down-slope velocity [m/s]
  // the first milliseconds after the stop (transition, stick-slip, start of steady sliding),
  // two steps per bin: Fs [N/m] and the down-slope velocity [m/s]
  verify::BinnedSeries fs_zoom, v_zoom;
};

struct Data {
  std::string out;  // the report folder the series belong to
  verify::DrivenGrainRun driven;
  std::vector<TrayLaw> tray;
  verify::TrayGeometry geo;
  InclineFigures incline;
};

// Draws the figures of the study from its data into out (laws_figures.cpp).
void draw_figures(const Data& d, const std::string& out);

}  // namespace dem2d::laws
