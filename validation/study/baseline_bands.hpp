// The bands of `dem2d audit` from an ensemble: for every metric of a study, the value of the
// first sample (seed 1, what a plain `dem2d reproduce STUDY` computes and the audit reruns)
// and a band of ensemble_band_sds sample standard deviations over the ensemble, in the
// audit's baseline format (data/baselines/<study>.<size>.json, format 1, band_kind
// "ensemble_sd" with "sd" and "samples").
//
// Why 4 sd: a change that moves a run's bits without changing its physics (another summation
// order, a new compiler) makes the chaotic dynamics of a packing diverge, and the rerun is
// then another draw from the ensemble: its difference from the baseline has sd sqrt(2) sd,
// and 4 sd is 2.8 times that (a false alarm about once in 200 metrics for a normal spread),
// while a change of the physics by more than a few sd is flagged.
#pragma once
#include <string>
#include <vector>

namespace dem2d::study {

inline constexpr double ensemble_band_sds = 4.0;

struct BandInput {
  std::string name, unit;
  double value;  // of the first sample
  double sd;     // over the samples
  int samples;
};

// Writes the baseline file; metrics without a finite value or a positive sd are left out (no
// value to compare, or no spread: a quantity that does not depend on the sample keeps the
// band the audit's other rules give it). first_run names the sample the values come from.
void write_baseline_bands(const std::string& study, const std::string& size, const std::string& commit,
                          const std::string& first_run, const std::vector<BandInput>& bands, const std::string& path);

}  // namespace dem2d::study
