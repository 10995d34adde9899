// The band of each quantity the audit compares: how far it may move before the audit calls it
// moved. The paired bands, from one run of the study:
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
//
// A study run over an ensemble of samples (dem2d reproduce STUDY --seeds K) gives each metric
// its seed-to-seed standard deviation sd, and the band becomes max(ensemble_band_sds x sd, the
// paired band), band_kind "ensemble_sd", about the first sample's value (seed 1: what a plain
// run computes and the audit reruns). Why half an sd: the report compares the thesis with the
// mean of K = 5 samples, whose standard error is sd / sqrt(5) = 0.45 sd, so a move below half
// the scatter is below what the ensemble resolves, and a move above it is flagged. The paired
// band stays the floor: where the study's own rate or time-step check moves a metric by more
// (a residual stress, a final volumetric strain), a move of that size is not a change of the
// model. At smoke size (428 grains) model.rolling=none moves phi_peak and the sigma_1 peaks by
// 2.3-2.9 sd, well beyond the band.
#pragma once
#include "validation/audit/baseline_file.hpp"
#include "validation/study/study.hpp"
#include "verification/case.hpp"

#include <string>
#include <vector>

namespace dem2d::audit {

inline constexpr double default_fraction = 0.02;
inline constexpr double default_floor = 1e-9;
inline constexpr double ensemble_band_sds = 0.5;

// The study's metrics as quantities with their bands.
std::vector<Quantity> study_quantities(const std::vector<study::Metric>& metrics);

// `paired` (from study_quantities) with the ensemble's band: sd over `samples` samples, from
// `source` (the command, or the baseline it was carried from). sd <= 0 or fewer than 2
// samples: `paired` unchanged (a quantity the sample does not change keeps its paired band).
Quantity ensemble_quantity(Quantity paired, double sd, int samples, const std::string& source);

// One verification row as a quantity named "<case>/<quantity>" (a repeated name gets "#2",
// "#3", ... in its case's order).
Quantity verification_quantity(const std::string& case_name, const verify::Result& r);

}  // namespace dem2d::audit
