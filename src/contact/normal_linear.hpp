// Normal law: linear spring + dashpot (thesis eq. 2.5, 3.3), with the attractive part clipped
// to zero as the thesis recommends after eq. 2.5. Clip = false keeps the textbook formula so
// both restitution references can be verified (Schwager and Poeschel 2007, Granular Matter 9).
#pragma once
#include "core/simd.hpp"

namespace dem2d {

struct NormalParams {
  double kn = 0.0;    // normal stiffness [N/m per m]
  double nu_n = 0.0;  // normal damping [kg/s per m]
};

// Returns the repulsive normal force magnitude (>= 0 when clipped). T: double or vdouble.
template <bool Clip>
struct NormalLinear {
  template <class T>
  static T force(const NormalParams& p, T delta, T vn) {
    const T f = p.kn * delta + p.nu_n * vn;
    if constexpr (Clip) return max_of(f, splat<T>(0.0));
    else return f;
  }
};

}  // namespace dem2d
