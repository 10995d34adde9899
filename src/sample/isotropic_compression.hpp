// Preparation of a dense granular sample by isotropic compression (thesis 3.7 and 4.3: "the
// sample is built by isotropic compression with a pressure of 10 kPa and without gravity
// acceleration ... the inter-granular friction is set to zero in the isotropic confining
// step"). Sizes from the Voivret distribution (sample/voivret_psd.hpp), placement on a grid
// (the thesis's method, 2.6) or at random, four servo-controlled walls, run until static
// equilibrium. The studies call compress_isotropic; `dem2d prepare` is its command line.
#pragma once
#include "contact/contact_params.hpp"
#include "core/contact_record.hpp"
#include "core/grains.hpp"
#include "scene/scene.hpp"
#include "scene/scene_patch.hpp"
#include "walls/wall.hpp"
#include <string>
#include <vector>

namespace dem2d::sample {

// Thesis Table 3.3 (granular samples) with the friction switched off for the compression:
// kn 1.2e7 N/m/m, ks 9.6e6, nu_n 41.38 kg/s/m, nu_s 33.10, mu_s = mu_k = 0, no rolling law.
ContactParams compression_contact();

// Everything needed to remake the sample; every field is stored in the sample file.
struct Recipe {
  // Box [m]: the size the compressed sample should have. The grains drawn fill
  // target_solid_fraction of it, so the sample ends at width x height (to the accuracy of
  // that guess: the porosity reached decides; the summary gives the final size).
  double width = 0.06, height = 0.12;
  // Voivret et al. 2007 grain sizes: d in [dmin, dmax], shape parameters a, b.
  double dmin = 1e-3, dmax = 2e-3, a = 1.0, b = 1.0;
  double pressure = 10e3;  // target isotropic stress [Pa] on all four walls
  unsigned long seed = 1;  // sizes use seed; the placement uses a stream derived from it
  std::string placement = "grid";  // grid (hexagonal rows, thesis 2.6) | random
  // Solid fraction of the initial box. 0: derived from the placement (grid: the box the grid
  // needs at the sample's aspect ratio, about 0.41 for d in [1, 2] mm; random: 0.35).
  double initial_solid_fraction = 0.0;
  // Frictionless polydisperse disks jam near 0.84 in 2D (random close packing, e.g. O'Hern
  // et al. 2003 and Voivret et al. 2007 for size span 2); used only to size the grain area.
  double target_solid_fraction = 0.84;
  ContactParams contact = compression_contact();
  double density = 2600;  // [kg/m^3]
  // dt = eps sqrt(m_min / kn) (thesis eq. 2.27). 0.1 gives about 44 steps per period of the
  // stiffest normal oscillator, 2 pi sqrt(m_min / (2 kn)) (the thesis's "50 steps per period"
  // reading; its literal "eps ~ 1/50" would be 5 times smaller and 5 times slower), 9 times
  // below the single-contact critical step (the tangential oscillator, world/time_step.hpp).
  // What matters here is the static state reached, whose statistics do not follow dt: on
  // 3 x 3 cm samples (3 seeds) eps = 0.05 gave porosity 0.171 +- 0.003 and Z_mech 3.83
  // against 0.173 +- 0.002 and 3.84 at 0.1 (the positions themselves differ: the
  // compression is chaotic).
  double eps = 0.1;
  // Equilibrium: mean unbalanced force over mean contact force below unbalanced_tolerance,
  // and every wall's stress within stress_tolerance (relative) of the target.
  double unbalanced_tolerance = 1e-3, stress_tolerance = 0.01;
  double max_time = 5.0;  // [s] simulated; give up with an error after this
  // The walls' speed cap: the vertical strain rate of the box is held to
  // eps_dot = inertial_number / (d_mean sqrt(rho / pressure)) (GDR MiDi 2004 inertial number;
  // quasi-static below 1e-3): top and bottom walls at eps_dot H0 / 2, the sides so that both
  // pairs reach the asked size together. Porosity on 3 x 3 cm samples (3 seeds): 0.174,
  // 0.173, 0.173 for 5e-4, 1e-3, 2e-3, so 1e-3 is slow enough; the servo slows the walls
  // further as the stress builds up.
  double inertial_number = 1e-3;
};

// Throws InputError naming the field, its value and what is expected.
void validate(const Recipe& r);

struct Prepared {
  Grains grains;
  std::vector<Wall> walls;  // left, right, bottom, top
  std::vector<ContactRecord> contacts;  // grain-grain and grain-wall, at the final state
  double porosity = 0, void_ratio = 0;  // of the box the four walls enclose
  double coordination = 0;       // Z = 2 Nc / N, grain-grain contacts, all grains
  double coordination_mech = 0;  // rattlers (< 2 contacts) excluded (measure::coordination)
  double ks_distance = 0;        // KS distance of the drawn sizes to the Voivret target
  double sim_time = 0, wall_s = 0;
  long long steps = 0;
  std::vector<double> diameters;  // of grain k, in grain order [m]
  Recipe recipe;
  // Also reported (not needed to remake the sample):
  double unbalanced = 0;                 // final unbalanced force ratio
  std::vector<double> wall_stress;       // final stress on each wall [Pa]
  double dt = 0;
  std::size_t rattlers = 0;
};

// Runs the preparation. progress prints a line every ~2 s (stderr); summary(p) gives the
// figures (porosity, void ratio, coordination, steps, times).
// Deterministic: the same recipe gives the same bits on any thread count.
// Throws InputError for a bad recipe or when max_time passes before equilibrium.
// patch: the run's reading or --set, applied to the compression's scene as to every scene of
// the run (scene/scene_patch.hpp).
Prepared compress_isotropic(const Recipe& r, bool progress = true, const ScenePatchPtr& patch = nullptr);

// Index of each wall in Prepared::walls.
enum BoxWall { wall_left = 0, wall_right = 1, wall_bottom = 2, wall_top = 3 };
const char* box_wall_name(int k);

// The summary printed by dem2d prepare.
std::string summary(const Prepared& p);

// Wall k of the preparation from a to b: servo-controlled towards r.pressure along its
// inward direction, loaded length = separation of the two walls across it
// (ServoSpec::between), contact r.contact. Used by the builder and by load_sample.
WallSpec box_wall_spec(int k, const Vec2& a, const Vec2& b, const Recipe& r, double max_speed,
                       double alpha = 0.5);
// The same for any contact and target stress (the studies' consolidation and lateral walls).
WallSpec box_servo_wall(int k, const Vec2& a, const Vec2& b, const ContactParams& contact, double target_stress,
                        double max_speed, double alpha = 0.5);

// Servo gain (ServoSpec::alpha) that keeps the wall control stable with damped contacts.
// The servo rule (walls/wall_motion.hpp) assumes the wall load responds to the wall motion
// through the contact springs only, kn nc v dt per step; the dashpots add nu_n nc v at once,
// beta = nu_n / (kn dt) times more. With F_k the load and e_k its error, the loop is
//   e_{k+1} = (1 - alpha (1 + beta)) e_k + alpha beta e_{k-1},
// stable only for alpha < 2 / (1 + 2 beta): Table 3.3 at eps = 0.1 has beta = 2.65, so the
// default alpha = 0.5 oscillates from one step to the next at the speed cap. This returns
// alpha = 0.5 / (1 + beta): the spring and dashpot responses together remove half the
// error per step (roots 0.90 and -0.40 for beta = 2.65).
double servo_gain(const ContactParams& c, double dt);

}  // namespace dem2d::sample
