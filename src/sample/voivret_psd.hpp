// Grain size distribution of Voivret et al. 2007 (Phys. Rev. E 76, 021301) and its sampling
// (Radjai and Dubois 2011, Discrete-Element Modeling of Granular Materials, eq. 5.15-5.24).
// The thesis sizes its samples with it, d in [1, 2] mm (thesis 3.4, Fig. 3.16). Diameters in
// metres.
#pragma once
#include <utility>
#include <vector>

namespace dem2d::sample {

// Cumulative area (volume in 2D) fraction h(x) = I_x(a, b), x = (d - dmin)/(dmax - dmin),
// I_x the regularized incomplete beta function. a = b = 1: h(x) = x, uniform by area.
struct VoivretPsd {
  double dmin, dmax, a = 1.0, b = 1.0;
  // Throws InputError unless 0 < dmin < dmax and a, b > 0. d outside [dmin, dmax] is clamped
  // (h = 0 below dmin, 1 above dmax).
  double cumulative_area_fraction(double d) const;
  void validate() const;
};

// Draws diameters whose total area is target_area [m^2] (the count follows from it):
// [dmin, dmax] split in nclass equal classes, class i gets area fraction dh_i and
// n_i = target_area dh_i / (pi dl du / 4) grains, and each grain of class [dl, du] is
// d = dl du / (du + y (dl - du)), y uniform in (0, 1), uniform by area within the class.
// GSL rng gsl_rng_mt19937 seeded with seed. Returned sorted descending (large first).
std::vector<double> draw_diameters(const VoivretPsd& psd, double target_area, unsigned long seed,
                                   int nclass = 20);

// sup_d |F(d) - h(d)|, F the empirical cumulative AREA fraction (weights d^2) of diameters.
double ks_distance_area(const VoivretPsd& psd, const std::vector<double>& diameters);

// Pairs (d, cumulative area fraction of the grains with diameter <= d), sorted by d
// ascending; the last fraction is 1 (Fig. 3.16 picture).
std::vector<std::pair<double, double>> empirical_cumulative(const std::vector<double>& diameters);

}  // namespace dem2d::sample
