// The band of each quantity the audit compares: how far it may move before the audit calls it
// moved. Until the studies run ensembles of samples (then: a multiple of the seed-to-seed
// standard deviation, band_kind "ensemble_sd"), the bands come from what is measured today:
//
// - a verification row: its stated tolerance, in the value's unit (tolerance x |reference|
//   when the tolerance is relative);
// - a study metric covered by the study's own checks: a study that reruns a test at half the
//   strain rate or half the time step reports the differences as metrics
//   rate_check_<q>_diff / eps_check_<q>_diff (in <q>'s unit) or ..._rel_diff (in %); every
//   metric named <q> or <q>_<suffix> gets the largest |difference| of those checks as its band
//   (the longest <q> wins where two match; an absolute difference only covers metrics of its
//   unit);
// - a check metric itself: its own size (the difference may move by as much as it measures);
// - any other metric: default_fraction of |value| (at least default_floor), said so.
#pragma once
#include "validation/audit/baseline_file.hpp"
#include "validation/study/study.hpp"
#include "verification/case.hpp"

#include <string>
#include <vector>

namespace dem2d::audit {

inline constexpr double default_fraction = 0.02;
inline constexpr double default_floor = 1e-9;

// The study's metrics as quantities with their bands.
std::vector<Quantity> study_quantities(const std::vector<study::Metric>& metrics);

// One verification row as a quantity named "<case>/<quantity>" (a repeated name gets "#2",
// "#3", ... in its case's order).
Quantity verification_quantity(const std::string& case_name, const verify::Result& r);

}  // namespace dem2d::audit
