// The studies `dem2d reproduce` knows, in the thesis's order. A new study adds one line here
// and its folder under validation/.
#include "validation/biaxial/biaxial_study.hpp"
#include "validation/laws/laws_study.hpp"
#include "validation/oedometer/oedometer_study.hpp"
#include "validation/stress_path/stress_path_study.hpp"
#include "validation/study/study.hpp"
#include "validation/three_grains/three_grains_study.hpp"
#include "validation/wall/wall_study.hpp"

namespace dem2d::study {

const std::vector<Study>& registry() {
  static const std::vector<Study> all = {laws::study(),     three_grains::study(), biaxial::study(),
                                         oedometer::study(), wall::study(),         stress_path::study()};
  return all;
}

}  // namespace dem2d::study
