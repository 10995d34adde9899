// Fabric tensor of contact normals and its anisotropy measures.
#pragma once
#include "core/contact_record.hpp"
#include "core/types.hpp"
#include <vector>

namespace dem2d::measure {

// Fabric tensor, thesis eq. 4.8: Phi = (1/Nc) sum n (x) n over grain-grain contacts (wall
// contacts excluded unless include_walls). Trace 1; the zero tensor when there is no contact.
Mat2 fabric_tensor(const std::vector<ContactRecord>& contacts, bool include_walls = false);

// Degree of fabric anisotropy F = Phi_xx / Phi_yy (thesis section 4.5.1, Fig. 4.6).
// +inf when Phi_yy = 0 and Phi_xx > 0, NaN for the zero tensor.
double anisotropy_ratio(const Mat2& phi);

// Satake anisotropy a = 2 (Phi_1 - Phi_2) from the principal values of Phi, the amplitude of
// E(theta) = (1/2 pi)[1 + a cos 2(theta - theta_a)] (Satake 1982).
double fabric_anisotropy(const Mat2& phi);

}  // namespace dem2d::measure
