// Packing state: porosity, void ratio, coordination, strains from the walls, and the two
// equilibrium indicators (unbalanced force ratio, kinetic energy).
#pragma once
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "core/types.hpp"
#include "measure/stress_tensor.hpp"  // Box
#include <cstddef>
#include <vector>

namespace dem2d::measure {

// Porosity of a box: 1 - (area of grains whose centre is inside, exact disk area pi r^2) /
// box area. Grains cut by the box edge count whole or not at all, so use a box several
// diameters wide. Throws InputError if the box area is not positive.
double porosity(const Grains& g, const Box& box);
// Void ratio e = n / (1 - n).
double void_ratio(double porosity);

// Coordination: Z = 2 Nc / N over grain-grain contacts. z_mechanical excludes the rattlers,
// grains with fewer than 2 contacts (wall contacts count towards holding a grain), following
// Thornton (2000): the number of grain-grain contact ends on non-rattlers divided by the
// number of non-rattlers (= (2 Nc - N1)/(N - N0 - N1) without walls). Each record counts as a
// contact. Throws InputError if a contact names a grain >= n_grains.
struct Coordination {
  double z;
  double z_mechanical;
  std::size_t n_contacts;
  std::size_t n_rattlers;
};
Coordination coordination(const std::vector<ContactRecord>& contacts, std::size_t n_grains);

// Strains from wall positions (compression positive): axial = (h0 - h)/h0,
// lateral = (w0 - w)/w0, volumetric = 1 - (h w)/(h0 w0). Throws if h0 or w0 <= 0.
struct Strains {
  double axial, lateral, volumetric;
};
Strains strains(double h0, double w0, double h, double w);

// Unbalanced force ratio: mean over grains of |(fx, fy)| (the total force on each grain as the
// Grains arrays hold it) over the mean |contact force| = sqrt(fn^2 + ft^2) over all contacts.
// 0 when nothing acts; +inf when grains carry force but no contact does.
double unbalanced_force_ratio(const Grains& g, const std::vector<ContactRecord>& contacts);

// The same over the grains that touch something (a grain or a wall). With g = 0 a grain
// without contact carries exactly no force, so counting it would only lower the mean and
// make an equilibrium criterion easier to meet; grains with one contact are kept (they are
// not in equilibrium, and the criterion should see them). Used by the preparation and by
// the consolidation stage of the studies.
double unbalanced_force_ratio_loaded(const Grains& g, const std::vector<ContactRecord>& contacts);

// Kinetic energy per unit thickness: sum 1/2 m v^2 + 1/2 I omega^2 [J/m].
double kinetic_energy(const Grains& g);

}  // namespace dem2d::measure
