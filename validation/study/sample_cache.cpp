#include "validation/study/sample_cache.hpp"

#include "sample/sample_file.hpp"
#include "validation/study/progress.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace dem2d::study {

SampleUse prepared_sample(const sample::Recipe& recipe, const std::string& path, const Options& o,
                          const std::string& label) {
  sample::Recipe rc = recipe;
  if (o.seed != 0) rc.seed = o.seed;  // the ensemble's k-th sample; 0 keeps the study's own seed
  SampleUse u;
  if (o.reuse_sample && std::filesystem::exists(path)) {
    sample::Prepared p = sample::load_sample(path);
    if (sample::same_recipe(p.recipe, rc)) {
      u.reused = true;
      u.wall_s = p.wall_s;
      say(o, fmt::format("{}: reusing the sample in {} ({} grains)", label, path, p.grains.size()));
      u.sample = std::move(p);
      return u;
    }
    say(o, fmt::format("{}: {} holds another recipe; preparing a new sample", label, path));
  }
  say(o, fmt::format("{}: preparing a {:.0f} x {:.0f} mm sample at {:.0f} kPa", label, rc.width * 1e3,
                     rc.height * 1e3, rc.pressure / 1e3));
  u.sample = sample::compress_isotropic(rc, o.progress, o.patch);
  u.wall_s = u.sample.wall_s;
  sample::save_sample(path, u.sample);
  return u;
}

}  // namespace dem2d::study
