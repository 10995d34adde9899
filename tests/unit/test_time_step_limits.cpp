// The engine's single-contact step limits (world/time_step.cpp) against the eigenvalues of
// the one-step amplification matrix of its scheme (world/step.hpp): a leapfrog whose dashpots
// and accumulated springs see the eq. 2.20 velocity v_{k-1/2} + a_{k-1} dt/2. For each
// oscillator the spectral radius must stay <= 1 on the whole of (0, limit) and exceed 1 just
// above it (GSL's nonsymmetric eigensolver). Then the engine itself: a small perturbation of
// one persistent contact, stepped by world/step.hpp just below and just above each limit,
// must decay or stay bounded below it and grow above it, at the rate per step that the
// spectral radius of the model gives.
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include "world/time_step.hpp"
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <vector>

using namespace dem2d;

namespace {

using Map = std::function<std::vector<double>(const std::vector<double>&)>;

// Spectral radius of the linear map f on R^n, its matrix built column by column.
double spectral_radius(const Map& f, std::size_t n) {
  gsl_matrix* m = gsl_matrix_alloc(n, n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> e(n, 0.0);
    e[j] = 1.0;
    const std::vector<double> c = f(e);
    for (std::size_t i = 0; i < n; ++i) gsl_matrix_set(m, i, j, c[i]);
  }
  gsl_vector_complex* ev = gsl_vector_complex_alloc(n);
  gsl_eigen_nonsymm_workspace* ws = gsl_eigen_nonsymm_alloc(n);
  gsl_eigen_nonsymm(m, ev, ws);
  double r = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const gsl_complex z = gsl_vector_complex_get(ev, i);
    r = std::max(r, std::hypot(GSL_REAL(z), GSL_IMAG(z)));
  }
  gsl_eigen_nonsymm_free(ws);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(m);
  return r;
}

// One step of world/step.hpp on x'' = -w^2 x - 2 zeta w v (w = 1): the state is
// (x_k, v_{k-1/2}, a_{k-1}); u_k is the eq. 2.20 estimate.
Map position_spring(double h, double zeta) {
  return [=](const std::vector<double>& s) {
    const double u = s[1] + 0.5 * h * s[2];
    const double a = -s[0] - 2.0 * zeta * u;
    const double v = s[1] + h * a;
    return std::vector<double>{s[0] + h * v, v, a};
  };
}
// The tangential spring (contact/tangential_params.hpp): s_k = s_{k-1} + h u_k, then the
// force; the state is (s_{k-1}, v_{k-1/2}, a_{k-1}).
Map accumulated_spring(double h, double zeta) {
  return [=](const std::vector<double>& s) {
    const double u = s[1] + 0.5 * h * s[2];
    const double sk = s[0] + h * u;
    const double a = -sk - 2.0 * zeta * u;
    return std::vector<double>{sk, s[1] + h * a, a};
  };
}
// A dashpot alone, rate 1: the state is (v_{k-1/2}, a_{k-1}).
Map dashpot(double h) {
  return [=](const std::vector<double>& s) {
    const double a = -(s[0] + 0.5 * h * s[1]);
    return std::vector<double>{s[0] + h * a, a};
  };
}

// Stable on a fine scan of (0, limit), unstable at 1.001 x limit.
void check_limit(const std::function<Map(double)>& scheme, std::size_t n, double limit, double zeta) {
  double worst = 0.0;
  for (int k = 1; k <= 2000; ++k) worst = std::max(worst, spectral_radius(scheme(0.999 * limit * k / 2000.0), n));
  BOOST_TEST(worst <= 1.0 + 1e-9, "zeta " << zeta << ": radius " << worst << " below the limit");
  BOOST_TEST(spectral_radius(scheme(1.001 * limit), n) > 1.0 + 1e-6, "zeta " << zeta << ": stable above the limit");
}

const std::vector<double> zetas = {0.0, 0.0661, 0.0935, 0.1448, 0.3, 1.0, 3.0, 10.0, 30.0};

std::string fmt_case(bool tangential, double zeta, double f) {
  return std::string(tangential ? "tangential" : "normal") + " zeta " + std::to_string(zeta) + " at " +
         std::to_string(f) + " x limit";
}

// Two disks of radius 1 mm (rho = 2600 kg/m^3), thesis Table 3.2 stiffnesses, pressed together
// by opposite body forces of 100 g each (a persistent contact, equilibrium overlap m a / kn =
// 6.7e-7 m), centres held on the x axis. The
// relative normal motion is the oscillator of the normal law with m* = m/2: w^2 = 2 kn/m,
// zeta = nu_n/(2 m* w). With y locked the tangential force turns the disks only: the sliding
// velocity r(omega_a + omega_b) responds to Ft with 2 r^2/I = 4/m, so w^2 = 4 ks/m and the
// dashpot's rate is 4 nu_s/m.
constexpr double kRho = 2600.0, kR = 1e-3, kAccel = 981.0;
const double kMass = kRho * M_PI * kR * kR;

struct Perturbed {
  double rate = 0.0;  // measured growth of the perturbation per step, ln(A_end/A_start)/steps
  long steps = 0;
};

// Steps the pair at dt and records y_k, the overlap's deviation from equilibrium in units of
// a_eq, or the tangential force in units of mu Fn, from a perturbation of size `amp`. The
// envelope A of |y| is its maximum over windows of 8 steps; the rate is measured from the
// window at steps 16-23 (the faster-decaying modes gone) to the last full window. The run
// stops after 6000 steps, once A is below amp/1000, or above 1e-2 (still linear: the contact
// stays closed and the tangential force far below mu Fn). A decaying mode is started at
// amp = 1e-3 (so that it ends far above the round-off of the overlap, ~1e-12 a_eq), a growing
// one at 1e-9 (so that it grows 1e7-fold before it leaves the linear range).
Perturbed perturb(double kn, double nu_n, double ks, double nu_s, double dt, bool tangential, double amp) {
  Scene s;
  s.source_file = "(test)";
  MaterialSpec mat;
  mat.name = "m";
  mat.density = kRho;
  mat.contact.normal = {kn, nu_n};
  mat.contact.tangential = {ks, nu_s, 0.5, 0.45};
  mat.contact.rolling = {0.0, 0.5};
  s.materials.push_back(mat);
  for (int k = 0; k < 2; ++k) {
    GroupSpec g;
    g.name = k == 0 ? "left" : "right";
    g.material = "m";
    g.gravity = Vec2(k == 0 ? kAccel : -kAccel, 0.0);
    g.lock_y = true;
    s.groups.push_back(g);
  }
  s.tangential = tangential ? TangentialLawKind::visco_elastic : TangentialLawKind::none;
  s.neighbour = NeighbourKind::all_pairs;
  s.time_step.dt = dt;
  s.time_step.force = true;
  const double a_eq = kMass * kAccel / kn;
  // normal: amp a_eq more overlap; tangential: a spin whose spring amplitude ks r omega / w
  // is amp mu Fn
  const double cap = 0.5 * kMass * kAccel, unit = tangential ? cap : a_eq;
  const double overlap = tangential ? a_eq : a_eq * (1.0 + amp);
  GrainSpec a, b;
  a.r = b.r = kR;
  a.group = "left";
  b.group = "right";
  b.x = 2 * kR - overlap;
  if (tangential) a.omega = amp * cap * std::sqrt(4 * ks / kMass) / (ks * kR);
  s.grains.inline_grains = {a, b};
  StageSpec st;
  st.name = "press";
  st.end.duration = 1.0;
  s.stages.push_back(st);
  World w = build_world(s);
  std::vector<double> y;
  with_model(w, [&](auto model) {
    using S = Stepper<decltype(model)>;
    const std::size_t win = 8;
    for (long n = 0; n < 6000; ++n) {
      S::step(w, [&](const World& v) {
        const PairState ps = v.pair_state(0);
        y.push_back((tangential ? ps.ft : ps.delta - a_eq) / unit);
      });
      if (y.size() % win == 0) {
        double a1 = 0.0;
        for (std::size_t k = y.size() - win; k < y.size(); ++k) a1 = std::max(a1, std::fabs(y[k]));
        if (a1 > 1e-2 || a1 < 1e-3 * amp) break;
      }
    }
  });
  Perturbed p;
  p.steps = long(y.size());
  const std::size_t win = 8, first = 16, last = (y.size() / win - 1) * win;
  BOOST_REQUIRE(last > first);
  double a0 = 0.0, a1 = 0.0;
  for (std::size_t k = first; k < first + win; ++k) a0 = std::max(a0, std::fabs(y[k]));
  for (std::size_t k = last; k < last + win; ++k) a1 = std::max(a1, std::fabs(y[k]));
  p.rate = std::log(a1 / a0) / double(last - first);
  return p;
}

// The engine's growth rate at 0.98 and 1.02 of the limit against ln of the model's spectral
// radius: equal within 5 % of the rate above the limit (the envelope's sampling), no growth
// below it.
void check_engine(double w, double zeta, double limit_dt, const std::function<Map(double)>& scheme, double kn,
                  double nu_n, double ks, double nu_s, bool tangential) {
  double rate_above = 0.0;
  for (double f : {1.02, 0.98}) {
    const double dt = f * limit_dt;
    const Perturbed p = perturb(kn, nu_n, ks, nu_s, dt, tangential, f > 1 ? 1e-9 : 1e-3);
    const double model = std::log(spectral_radius(scheme(w * dt), 3));
    if (f > 1) rate_above = model;
    BOOST_TEST_MESSAGE(fmt_case(tangential, zeta, f) << ": measured " << p.rate << " per step over " << p.steps
                                                     << " steps, model " << model);
    BOOST_TEST(std::fabs(p.rate - model) <= 0.05 * rate_above,
               fmt_case(tangential, zeta, f) << ": measured " << p.rate << ", model " << model);
    if (f > 1) BOOST_TEST(p.rate > 0.0, fmt_case(tangential, zeta, f) << ": no growth above the limit");
    else BOOST_TEST(p.rate <= 1e-6, fmt_case(tangential, zeta, f) << ": growth " << p.rate << " below the limit");
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(time_step_limits)

BOOST_AUTO_TEST_CASE(normal_spring_with_dashpot_on_the_eq_2_20_velocity) {
  for (double z : zetas)
    check_limit([z](double h) { return position_spring(h, z); }, 3, scheme_limit_position_spring(1.0, z), z);
  // the thesis disk-disk damping ratio: 0.912 of the central-difference step
  const double z = 0.0935;
  BOOST_TEST(scheme_limit_position_spring(1.0, z) / critical_step_oscillator(1.0, z) == 0.9116, boost::test_tools::tolerance(1e-3));
  // heavy damping: half of it
  BOOST_TEST(scheme_limit_position_spring(1.0, 10.0) / critical_step_oscillator(1.0, 10.0) == 0.5007,
             boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(accumulated_spring_with_dashpot) {
  for (double z : zetas)
    check_limit([z](double h) { return accumulated_spring(h, z); }, 3, scheme_limit_accumulated_spring(1.0, z), z);
  BOOST_TEST(scheme_limit_accumulated_spring(1.0, 0.0) == std::sqrt(2.0), boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(dashpot_alone) {
  check_limit([](double h) { return dashpot(h); }, 2, scheme_limit_dashpot(1.0), 0.0);
  BOOST_TEST(scheme_limit_dashpot(4.0) == 0.25);
}

// The thesis Table 3.2 normal law (zeta = 0.0935) and undamped; the engine reports the
// normal limit as its dt_crit for this scene (tangential law none).
BOOST_AUTO_TEST_CASE(engine_normal_contact_grows_above_the_limit_only) {
  const double kn = 1.2e7, ms = 0.5 * kMass, w = std::sqrt(kn / ms);
  for (double nu : {41.38, 0.0}) {
    const double zeta = nu / (2 * ms * w), limit = scheme_limit_position_spring(w, zeta);
    check_engine(w, zeta, limit, [zeta](double h) { return position_spring(h, zeta); }, kn, nu, 9.6e6, 0.0, false);
  }
  Scene probe;  // the dt_crit a run of the thesis pair prints
  probe.source_file = "(test)";
  MaterialSpec mat;
  mat.name = "m";
  mat.contact.normal = {kn, 41.38};
  probe.materials.push_back(mat);
  GroupSpec g;
  g.name = "g";
  g.material = "m";
  probe.groups.push_back(g);
  probe.tangential = TangentialLawKind::none;
  GrainSpec a;
  a.r = kR;
  a.group = "g";
  probe.grains.inline_grains = {a};
  BuildReport rep;
  build_world(probe, &rep);
  BOOST_TEST(rep.time_step.dt_critical == scheme_limit_position_spring(w, 41.38 / (2 * ms * w)),
             boost::test_tools::tolerance(1e-12));
}

// The visco-elastic tangential spring with the thesis nu_s = 33.10 kg/s (zeta = 0.118 in
// this mode) and undamped.
BOOST_AUTO_TEST_CASE(engine_tangential_spring_grows_above_the_limit_only) {
  const double ks = 9.6e6, w = std::sqrt(4 * ks / kMass);
  for (double nu_s : {33.10, 0.0}) {
    const double zeta = 4 * nu_s / kMass / (2 * w), limit = scheme_limit_accumulated_spring(w, zeta);
    check_engine(w, zeta, limit, [zeta](double h) { return accumulated_spring(h, zeta); }, 1.2e7, 41.38, ks, nu_s,
                 true);
  }
}

BOOST_AUTO_TEST_SUITE_END()
