// The friction laws study (thesis 3.4-3.5, Figs. 3.9, 3.11-3.12, 3.14-3.15): the three
// single-grain and two-grain scenes of the verification cases (verification/
// tangential_stick_slip_driven.hpp, tangential_laws_tray.hpp, tangential_incline_onset.hpp),
// drawn as the thesis draws them, with the analytic curves beside ours and the thesis's
// numbers in the metric table.
//
//   dem2d reproduce laws [--size smoke|full] [--jobs N] [--out DIR]
#pragma once
#include "validation/study/study.hpp"

namespace dem2d::laws {

study::Study study();

}  // namespace dem2d::laws
