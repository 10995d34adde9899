#include "verification/case.hpp"
#include <cmath>

namespace dem2d::verify {

Result Result::compare(std::string q, double dt, double value, double reference, double tol,
                       double wall_s, std::string note, bool absolute) {
  Result r;
  r.quantity = std::move(q);
  r.dt = dt;
  r.value = value;
  r.reference = reference;
  r.absolute = absolute || reference == 0.0;
  r.error = r.absolute ? std::fabs(value - reference)
                                           : std::fabs(value - reference) / std::fabs(reference);
  r.tolerance = tol;
  r.wall_s = wall_s;
  r.pass = std::isfinite(value) && r.error <= tol;
  r.note = std::move(note);
  return r;
}

}  // namespace dem2d::verify
