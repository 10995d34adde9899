// A study's sample: prepared by isotropic compression (sample/isotropic_compression.hpp) and
// saved in the report folder, or, with --reuse-sample, read back when the file holds the same
// recipe (sample::same_recipe compares every field). Options::seed, when set, replaces the
// recipe's seed: an ensemble's runs differ only in it.
#pragma once
#include "sample/isotropic_compression.hpp"
#include "validation/study/study.hpp"

#include <string>

namespace dem2d::study {

struct SampleUse {
  sample::Prepared sample;
  bool reused = false;
  double wall_s = 0;  // of the preparation (the stored one when reused)
};

// path: where the sample is kept (<out>/sample.h5); label names the study in messages.
SampleUse prepared_sample(const sample::Recipe& recipe, const std::string& path, const Options& o,
                          const std::string& label);

}  // namespace dem2d::study
