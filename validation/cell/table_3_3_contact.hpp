// The material of the biaxial family: the grain-grain contact of thesis Table 3.3 and the
// smooth walls of its test cells (biaxial, oedometer, retaining wall).
#pragma once
#include "contact/contact_params.hpp"

namespace dem2d::cell {

// Thesis Table 3.3 with the stick-slip law (mu_s 0.5, mu_k 0.4) and the shifted-normal
// rolling resistance psi = 0.5 (thesis eq. 4.5-4.6, used from chapter 4 on).
ContactParams table_3_3_contact();
// The walls: Table 3.3 stiffness and damping, frictionless and without rolling resistance
// (rigid smooth platens and lateral walls, so sigma_1 and sigma_3 stay the principal stresses
// the walls measure). The thesis does not say; this is our choice.
ContactParams smooth_wall_contact();

}  // namespace dem2d::cell
