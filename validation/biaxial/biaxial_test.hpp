// One biaxial test on a prepared sample: friction switched on (Table 3.3, stick-slip,
// shifted-normal rolling resistance), isotropic consolidation from the preparation pressure
// to sigma_3 on four servo-controlled walls, then one of two stress paths (thesis Fig. 5.20):
//  - compression (CBCT, thesis 3.7, Fig. 3.17, path OA): the platens move towards each other
//    at a constant speed while the lateral walls hold sigma_3;
//  - lateral unloading (BUCT, thesis 5.9.2, path OE): the platens hold sigma_1 = sigma_3 of
//    the consolidation while the lateral walls' target stress falls at a constant rate.
// Everything the report needs is recorded here; nothing is written to disk.
#pragma once
#include "contact/contact_params.hpp"
#include "sample/isotropic_compression.hpp"
#include "validation/cell/table_3_3_contact.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem2d::biaxial {

enum class StressPath {
  compression,        // CBCT: delta sigma_1 > 0, delta sigma_3 = 0
  lateral_unloading,  // BUCT: delta sigma_1 = 0, delta sigma_3 < 0
};

struct TestSpec {
  std::string name;              // e.g. "s3_100kPa"
  StressPath path = StressPath::compression;
  double sigma3 = 100e3;         // [Pa] confining stress held by the lateral walls (BUCT: the
                                 // isotropic stress sigma_0 of the consolidation, then sigma_1)
  double strain_rate = 0.3;      // [1/s] platen closing speed / height at the start of shearing;
                                 // BUCT: the cap on the lateral strain rate (the lateral walls
                                 // move out at most at strain_rate W0 / 2 each)
  double max_axial_strain = 0.2;
  // BUCT only: the lateral target falls as sigma_0 (1 - unloading_rate t), t from the start of
  // the path, down to lateral_floor sigma_0; the test ends at max_lateral_strain (W - W0)/W0.
  double unloading_rate = 2.0;     // [1/s]
  double lateral_floor = 0.05;
  double max_lateral_strain = 0.15;
  double eps = 0.1;              // dt = eps sqrt(m_min / kn) (thesis eq. 2.27)
  double record_every = 2.5e-4;  // axial strain between two recorded rows
  ContactParams grain_contact = cell::table_3_3_contact();
  ContactParams wall_contact = cell::smooth_wall_contact();
  // The lever radius of eq. 4.6 for two grains (contact/rolling_shifted_normal.hpp).
  RollingLeverKind lever = RollingLeverKind::harmonic;
  // The rolling law: the elastic-plastic spring capped at lambda Fn (the headline), or eq. 4.5
  // read literally (a reading; contact/rolling_shifted_normal_literal.hpp).
  RollingLawKind rolling = RollingLawKind::shifted_normal;
  // Rough platens: the top and bottom walls get the grains' friction (mu_s, mu_k, ks, nu_s);
  // the lateral walls stay smooth. A sensitivity row; the headline uses smooth platens.
  bool rough_platens = false;
  // Consolidation to sigma_3 (friction on): every wall within stress_tolerance of sigma_3 and
  // the unbalanced force ratio below unbalanced_tolerance, within max_consolidation_time.
  // With the literal rolling law (as run, after a reading or --set) the unbalanced force never
  // falls to 1e-3: the torques flip between +-lambda Fn every step and keep the grains'
  // moments unbalanced (0.0105 after 3 s simulated on the smoke sample). Its consolidation
  // ends at literal_unbalanced_tolerance instead, and the report says so.
  double stress_tolerance = 0.01, unbalanced_tolerance = 1e-3;
  double max_consolidation_time = 3.0;  // [s] simulated
  // Speed cap of the servo walls during the consolidation, from an inertial number (the
  // walls close at most at eps_dot = I / (d_mean sqrt(rho / sigma_3)), as the preparation).
  double consolidation_inertial_number = 1e-3;
  // Keep a copy of the grains every this much axial strain (0: none; peak and end are kept
  // anyway).
  double snapshot_every = 0.0;
  // Keys of this test's deliberate variation (Scene::own_keys): a reading or --set applied to
  // every scene leaves them at this spec's value.
  std::vector<std::string> own_keys;
};

// One recorded row. Stresses are compression positive [Pa]; the wall stresses are the mean
// over the steps since the previous row (the per-step loads are noisy at the grain scale).
struct Row {
  double t;          // time since the start of shearing [s]
  double target3;    // the lateral walls' target stress [Pa] (sigma_3 of the spec for a CBCT)
  double eps_a;      // axial strain (H0 - H) / H0
  double eps_v;      // volumetric strain (A - A0) / A0, dilation positive (as thesis Fig. 3.20)
  double eps_l;      // lateral strain (W - W0) / W0, extension positive
  double sigma1;     // platens: mean of |F_y| of top and bottom over the current width
  double sigma3;     // lateral walls: mean of |F_x| of left and right over the current height
  double q, p;       // sigma1 - sigma3, (sigma1 + sigma3) / 2
  double lw_s1, lw_s2, lw_angle;  // Love-Weber stress of the sample (thesis eq. 4.7) at the row
  double porosity;
  double coordination;      // Z = 2 Nc / N (grain-grain contacts)
  double sliding_fraction;  // grain-grain contacts that slipped in the step of the row
  double inertial_number;   // eps_dot d_mean sqrt(rho / sigma3), measured sigma3 (BUCT: eps_dot the
                            // larger of the measured axial and lateral rates since the last row)
  double kinetic_energy;    // [J/m]
  double rotational_energy; // the part of it in rotation, sum I omega^2 / 2 [J/m]
  double overlap_ratio;     // mean delta / r_h over grain-grain contacts (r_h harmonic mean radius)
  double rolling_lever;     // mean lambda / r_h of eq. 4.6 over those contacts
  // Mobilisation of the loaded grain-grain contacts: rolling |M_i| / (lambda Fn) (eq. 4.5-4.6)
  // and friction |Ft| / (mu_s Fn): medians, and the fraction of contacts at the rolling cap.
  double rolling_mob_median, rolling_at_cap, friction_mob_median;
};
// Column names of Row, in order (HDF5 "columns" attribute, text headers).
const std::vector<std::string>& row_columns();
std::vector<double> row_values(const Row& r);

// The grains at one moment (rotation pictures) and the box of the four walls.
struct Snapshot {
  double eps_a = 0, q = 0;
  std::vector<double> x, y, r, rot_accum;
  std::vector<double> rolling_mob;  // |M_i| / (lambda Fn) of every loaded grain-grain contact
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

// The unbalanced-force criterion of a consolidation with the literal rolling law (TestSpec).
inline constexpr double literal_unbalanced_tolerance = 0.03;

struct Consolidation {
  double unbalanced_tolerance = 0;  // the criterion it ended by
  double sim_time = 0;          // [s]
  long long steps = 0;
  double unbalanced = 0;
  double width = 0, height = 0; // box at the start of shearing [m]
  double porosity = 0, coordination = 0;
  double sigma_walls[4] = {0, 0, 0, 0};  // left, right, bottom, top [Pa]
};

struct TestResult {
  TestSpec spec;
  std::size_t grains = 0;
  double dt = 0, dt_critical = 0;
  double d_mean = 0, density = 0;
  Consolidation consolidation;
  std::vector<Row> rows;
  Snapshot peak, end;             // at the row of largest q, and at the end of the test
  std::vector<Snapshot> extra;    // every snapshot_every
  long long shear_steps = 0;
  double wall_s = 0;              // consolidation and shearing
  double ran_psi = 0;             // psi of the grain contacts as run (after a reading or --set)
  RollingLawKind ran_rolling = RollingLawKind::shifted_normal;  // the rolling law as run
};

// Progress: called about every 5 s of wall time with a one-line status.
using Progress = std::function<void(const std::string&)>;

// Runs one test. Single-threaded when the caller has set omp_set_num_threads(1).
// Throws InputError (consolidation not reached, bad spec) or InstabilityError.
// patch: the study's reading and --set (study::Options::patch), applied to the test's scene.
TestResult run_test(const sample::Prepared& sample, const TestSpec& spec, const ScenePatchPtr& patch,
                    const Progress& progress = nullptr);

}  // namespace dem2d::biaxial
