// One oedometric test (thesis 4.3.1, Fig. 4.3) on a prepared sample: the left and right walls
// fixed and smooth (the K0 condition), the bottom fixed, a rigid top plate servo-controlled to
// a prescribed vertical stress path. Friction is switched on (Table 3.3, stick-slip, shifted-
// normal rolling resistance) and the sample brought to rest at the preparation pressure under
// the plate; then the plate's target follows the path at a constant stress rate, and at the end
// the sample is brought to rest again at the last target. Everything the report needs is
// recorded here; nothing is written to disk.
#pragma once
#include "contact/contact_params.hpp"
#include "measure/contact_orientation.hpp"
#include "sample/isotropic_compression.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem2d::oedometer {

struct TestSpec {
  std::string name;                  // e.g. "cycle_100kPa"
  // The plate's target vertical stress [Pa] at the path's nodes, joined by straight lines
  // at stress_rate; the first node is the preparation pressure.
  std::vector<double> path;
  double stress_rate = 450e3;        // [Pa/s] |d sigma_target / dt|
  double eps = 0.1;                  // dt = eps sqrt(m_min / kn) (thesis eq. 2.27)
  double record_every = 0.5e3;       // [Pa] of target stress between two recorded rows
  ContactParams grain_contact;       // Table 3.3 (cell::table_3_3_contact)
  ContactParams wall_contact;        // smooth walls (cell::smooth_wall_contact)
  // Rough plate and bottom: they get the grains' friction (mu_s, mu_k, ks, nu_s); the side
  // walls stay smooth (the K0 condition). A sensitivity run; the study's cell is smooth.
  bool rough_plates = false;
  // The plate's speed cap, from an inertial number at the preparation pressure (the plate
  // moves at most at eps_dot = I / (d_mean sqrt(rho / sigma_0)) times the height).
  double plate_inertial_number = 1e-3;
  // The two rests (friction on at the start, the last target at the end): the plate within
  // stress_tolerance of its target and the unbalanced force ratio below unbalanced_tolerance.
  double stress_tolerance = 0.01, unbalanced_tolerance = 1e-3;
  double max_rest_time = 3.0;        // [s] simulated
};

// One recorded row. Stresses compression positive [Pa]. The Love-Weber stress (thesis eq.
// 4.7) is that of the contacts at the row; the wall stresses are the mean over the steps since
// the previous row (the per-step loads are noisy at the grain scale).
struct Row {
  double t;                 // since the start of the path [s]
  double target;            // the plate's target stress
  int leg;                  // 0, 1, ...: the path's segments (even: loading, odd: unloading)
  bool loading;
  double sxx, syy, sxy;     // Love-Weber stress of the sample, symmetric part
  double k0;                // sxx / syy
  double wall_h, wall_v;    // side walls (mean of left and right over the height), plate and bottom
  double k0_wall;           // wall_h / wall_v
  double ocr;               // max syy so far / syy
  double phi_xx, phi_yy, phi_xy;  // fabric tensor, thesis eq. 4.8 (grain-grain contacts)
  double anisotropy;        // F = phi_xx / phi_yy
  double n_0_10, n_80_90;   // grain-grain contacts with normals 0-10 / 80-90 deg from the horizontal
  double contacts;          // grain-grain contacts
  double coordination;      // 2 Nc / N
  double porosity;
  double eps_v;             // vertical strain (H0 - H) / H0, compression positive
  double inertial_number;   // |dH/dt| / H d_mean sqrt(rho / syy) since the previous row
  double kinetic_energy;    // [J/m]
  double sliding_fraction;  // grain-grain contacts slipping at the row
};
const std::vector<std::string>& row_columns();
std::vector<double> row_values(const Row& r);

// A state at rest: its stress and fabric and the rose diagrams (10 deg bins, 0-180 deg).
struct RestState {
  double time = 0;          // simulated time the rest took [s]
  double sxx = 0, syy = 0, k0 = 0, k0_wall = 0, anisotropy = 0, unbalanced = 0;
  double contacts = 0, porosity = 0;
  measure::Rose rose;
};

struct TestResult {
  TestSpec spec;
  std::size_t grains = 0;
  double dt = 0, d_mean = 0, density = 0;
  double width = 0, height0 = 0;  // cell at the start of the path [m]
  RestState initial, final;       // after the first rest (friction on) and after the last
  std::vector<Row> rows;
  long long steps = 0;
  double wall_s = 0;
};

using Progress = std::function<void(const std::string&)>;

// Runs one test. Single-threaded when the caller has set omp_set_num_threads(1). Throws
// InputError (a rest not reached, a bad spec) or InstabilityError.
// patch: the study's reading and --set (study::Options::patch).
TestResult run_test(const sample::Prepared& sample, const TestSpec& spec, const ScenePatchPtr& patch,
                    const Progress& progress = nullptr);

}  // namespace dem2d::oedometer
