// The parameters of a bond between two grains (the flexible loading chain, thesis 5.5.2,
// Fig. 5.10, Table 5.2). Per unit thickness, as every stiffness of the engine: kn and ks in
// N/m per m, nu_n and nu_s in kg/s per m, kr in N m/rad per m.
#pragma once

namespace dem2d {

struct BondParams {
  double kn = 1.2e6;   // K_Cn, normal spring (tension and compression)
  double ks = 9.6e5;   // K_Cs, shear spring
  double nu_n = 41.38; // nu_Cn, normal dashpot
  double nu_s = 33.10; // nu_Cs, shear dashpot
  // K_Cr, bending spring M_b = K_Cr theta. Table 5.2 gives 0.5 without a unit; read as
  // 0.5 N m/rad per metre of thickness (the SI unit of a 2D moment per radian), docs/model.md.
  double kr = 0.5;
};

}  // namespace dem2d
