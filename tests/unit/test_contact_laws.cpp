// Each contact law as a pure function of (parameters, kinematics, history), tested alone.
#include "contact/contact_model.hpp"
#include "contact/contact_params.hpp"
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

using namespace dem2d;

namespace {
TangentialParams table_3_2_tangential() { return {9.6e6, 33.10, 0.5, 0.45}; }
ContactKinematics kin(double vs, double dt, double delta = 1e-6) {
  ContactKinematics k{};
  k.delta = delta; k.vs = vs; k.dt = dt; k.r_eff = 1e-3; k.r_lever = 2e-3;
  return k;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(contact_laws)

BOOST_AUTO_TEST_CASE(normal_linear_clipped_and_unclipped) {
  const NormalParams p{1.2e7, 41.38};
  // thesis eq. 2.5: kn delta + nu_n d(delta)/dt; exact arithmetic, so tolerance is 1 ulp-ish
  BOOST_TEST(NormalLinear<true>::force(p, 1e-6, 0.01) == 1.2e7 * 1e-6 + 41.38 * 0.01, boost::test_tools::tolerance(1e-15));
  // separating fast: the textbook force is attractive, the clipped one is zero
  const double f = NormalLinear<false>::force(p, 1e-7, -0.1);
  BOOST_TEST(f < 0.0);
  BOOST_TEST(NormalLinear<true>::force(p, 1e-7, -0.1) == 0.0);
}

BOOST_AUTO_TEST_CASE(stick_slip_sequence_hits_both_thresholds_exactly) {
  // A prescribed sliding history at constant vs: the force rises as Ks D_s + nu_s V
  // (eq. 3.5), and on reaching mu_s Fn drops to exactly (2 mu_k - mu_s) Fn (eq. 3.6-3.8).
  auto p = table_3_2_tangential();
  p.nu_s = 0.0;  // isolate the spring so the plateau values are exact
  const double fn = 0.3, dt = 1e-6, vs = 1e-3;
  SpringHistory h;
  std::vector<double> f;
  std::vector<bool> slip;
  for (int k = 0; k < 4000; ++k) {
    const auto r = TangentialStickSlip::force(p, kin(vs, dt), h, fn);
    f.push_back(r.ft);
    slip.push_back(r.slipping);
  }
  int n_slip = 0;
  double fmax = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    fmax = std::max(fmax, std::fabs(f[k]));
    if (slip[k]) {
      ++n_slip;
      // exactly the lower value, with the sign opposing the sliding
      BOOST_TEST(f[k] == -(2 * p.mu_k - p.mu_s) * fn, boost::test_tools::tolerance(1e-14));
      BOOST_TEST(k > 0);
      // the step before a slip was still below mu_s Fn, and the trial of this step reached it
      BOOST_TEST(std::fabs(f[k - 1]) < p.mu_s * fn);
    }
  }
  // never above the static threshold
  BOOST_TEST(fmax < p.mu_s * fn);
  // tooth height (mu_s - (2mu_k - mu_s)) Fn = 2 (mu_s - mu_k) Fn = 0.03 N; spring gains
  // Ks vs dt = 9.6 mN per step, so one tooth takes ceil(0.03/0.0096) = 4 steps after the
  // first rise of ceil(0.15/0.0096) = 16 steps
  const int first = 16, tooth = 4;
  BOOST_TEST(n_slip == 1 + (4000 - first) / tooth);
}

BOOST_AUTO_TEST_CASE(stick_slip_with_equal_coefficients_is_visco_elastic) {
  auto p = table_3_2_tangential();
  p.mu_k = p.mu_s;
  SpringHistory a, b;
  for (int k = 0; k < 500; ++k) {
    const double vs = 1e-3 * std::sin(0.05 * k);  // back and forth
    const auto ra = TangentialStickSlip::force(p, kin(vs, 1e-6), a, 0.3);
    const auto rb = TangentialViscoElastic::force(p, kin(vs, 1e-6), b, 0.3);
    BOOST_TEST(ra.ft == rb.ft);  // bit for bit
    BOOST_TEST(a.ds == b.ds);
  }
}

BOOST_AUTO_TEST_CASE(visco_elastic_caps_and_keeps_spring_at_the_cap) {
  auto p = table_3_2_tangential();
  p.nu_s = 0.0;
  const double fn = 0.2;
  SpringHistory h;
  for (int k = 0; k < 1000; ++k) {
    const auto r = TangentialViscoElastic::force(p, kin(2e-3, 1e-6), h, fn);
    BOOST_TEST(std::fabs(r.ft) <= p.mu_s * fn * (1 + 1e-15));
  }
  // in sliding: force = -mu Fn and spring elongation = mu Fn / ks (eq. 2.12)
  const auto r = TangentialViscoElastic::force(p, kin(2e-3, 1e-6), h, fn);
  BOOST_TEST(r.slipping);
  BOOST_TEST(r.ft == -p.mu_s * fn, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(h.ds == p.mu_s * fn / p.ks, boost::test_tools::tolerance(1e-14));
  // reversing: elastic again at once, force unloads by ks * dx
  const auto back = TangentialViscoElastic::force(p, kin(-2e-3, 1e-6), h, fn);
  BOOST_TEST(!back.slipping);
  BOOST_TEST(back.ft == -p.mu_s * fn + p.ks * 2e-3 * 1e-6, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(coulomb_and_visco_plastic) {
  auto p = table_3_2_tangential();
  NoHistory h;
  // Table 3.1: Coulomb is mu_k Fn against the sliding, zero at rest
  BOOST_TEST(TangentialCoulomb::force(p, kin(1e-3, 1e-6), h, 0.4).ft == -0.45 * 0.4, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(TangentialCoulomb::force(p, kin(0.0, 1e-6), h, 0.4).ft == 0.0);
  // visco-plastic: viscous below the cap, capped above
  BOOST_TEST(TangentialViscoPlastic::force(p, kin(-1e-3, 1e-6), h, 0.4).ft == 33.10 * 1e-3, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(TangentialViscoPlastic::force(p, kin(1.0, 1e-6), h, 0.4).ft == -0.45 * 0.4, boost::test_tools::tolerance(1e-15));
}

namespace {
// The thesis contact (Table 3.2 stiffnesses), pressed by delta, spinning at `spin` relative.
ContactParams thesis_contact(double psi = 0.5, double stiffness = 1.0) {
  ContactParams c;
  c.normal = {1.2e7, 41.38};
  c.tangential = table_3_2_tangential();
  c.rolling.psi = psi;
  c.rolling.stiffness = stiffness;
  return c;
}
ContactKinematics rolling_kin(double ri, double rj, double delta, double spin, double dt) {
  ContactKinematics k{};
  k.delta = delta; k.spin = spin; k.dt = dt; k.ri = ri; k.rj = rj;
  k.r_eff = rj > 0 ? ri * rj / (ri + rj) : ri;
  k.r_lever = rj > 0 ? 2.0 * k.r_eff : ri;
  return k;
}
}  // namespace

// The rolling spring of the shifted-normal law (thesis eq. 4.5-4.6 regularised; Ai et al. 2011
// type C): elastic M = -k_r theta_r below the cap, exactly lambda Fn once the contact rolls,
// elastic again on reversal, and the cap on the other side after a reversal of 2 theta_cap.
BOOST_AUTO_TEST_CASE(shifted_normal_spring_is_elastic_then_capped_at_lambda_fn) {
  using Law = RollingShiftedNormal<LeverHarmonic>;
  const ContactParams c = thesis_contact();
  const double ri = 0.6e-3, rj = 0.9e-3, delta = 2e-6, fn = 1.2e7 * delta, dt = 1e-7;
  const auto k0 = rolling_kin(ri, rj, delta, 0.0, dt);
  const double kr = Law::stiffness(c, k0.r_eff);
  BOOST_TEST(kr == 9.6e6 * k0.r_eff * k0.r_eff, boost::test_tools::tolerance(1e-15));
  const double cap = shifted_normal_lever(0.5, 2.0 * k0.r_eff, delta) * fn;
  // eq. 4.6 written out: lambda = psi sqrt(r^2 - (r - delta/2)^2)
  const double r = 2.0 * k0.r_eff;
  BOOST_TEST(cap == 0.5 * std::sqrt(r * r - (r - 0.5 * delta) * (r - 0.5 * delta)) * fn,
             boost::test_tools::tolerance(1e-9));
  const double theta_cap = cap / kr;
  const double spin = theta_cap / (100.0 * dt);  // the cap is reached after 100 steps
  RollingHistory h;
  for (int n = 1; n <= 99; ++n) {
    const RollingTorque m = Law::torque(c, rolling_kin(ri, rj, delta, spin, dt), fn, h);
    BOOST_TEST(m.mi == -kr * h.theta);       // elastic: M_i = -k_r theta_r
    BOOST_TEST(m.mj == -m.mi);                // a couple
    BOOST_TEST(h.theta == n * spin * dt, boost::test_tools::tolerance(1e-12));
  }
  for (int n = 0; n < 50; ++n) {
    const RollingTorque m = Law::torque(c, rolling_kin(ri, rj, delta, spin, dt), fn, h);
    if (n >= 2) BOOST_TEST(m.mi == -cap);  // rolling: exactly lambda Fn against the relative spin
  }
  // reversal: elastic unloading through zero, then the opposite cap
  int elastic = 0;
  for (int n = 0; n < 300; ++n) {
    const RollingTorque m = Law::torque(c, rolling_kin(ri, rj, delta, -spin, dt), fn, h);
    if (std::fabs(m.mi) < cap) ++elastic;
    if (n >= 250) BOOST_TEST(m.mi == cap);
  }
  BOOST_TEST(elastic >= 199);  // 2 theta_cap of elastic travel, 200 steps less round-off
  BOOST_TEST(elastic <= 201);
  // unloaded contact: no torque, and the spring forgets
  const RollingTorque m0 = Law::torque(c, rolling_kin(ri, rj, delta, spin, dt), 0.0, h);
  BOOST_TEST(m0.mi == 0.0);
  BOOST_TEST(h.theta == 0.0);
}

// Sustained rolling: whatever the rate (six decades) and the time step, the torque at a
// rolling contact is lambda Fn to round-off, for contacts of different lambda Fn. (A cap that
// stops the spin within a step scales like I w / dt instead: rate- and dt-dependent.)
BOOST_AUTO_TEST_CASE(shifted_normal_torque_is_lambda_fn_at_every_rate_and_dt) {
  const ContactParams c = thesis_contact();
  struct Pair { double ri, rj, delta; };
  const Pair pairs[] = {{0.5e-3, 0.5e-3, 1e-6}, {0.5e-3, 1.0e-3, 4e-6}, {1.0e-3, 0.0, 8e-6}};
  for (const Pair& pr : pairs)
    for (double dt : {1e-7, 2.5e-8})
      for (double spin : {1e-3, 1.0, 1e3, -1e-3, -1e3}) {
        using Harm = RollingShiftedNormal<LeverHarmonic>;
        using Own = RollingShiftedNormal<LeverOwn>;
        const double fn = 1.2e7 * pr.delta;
        const auto k = rolling_kin(pr.ri, pr.rj, pr.delta, spin, dt);
        const double cap = shifted_normal_lever(0.5, k.r_lever, pr.delta) * fn;
        const double cap_i = shifted_normal_lever(0.5, pr.ri, pr.delta) * fn;
        const double cap_j = pr.rj > 0 ? shifted_normal_lever(0.5, pr.rj, pr.delta) * fn : 0.0;
        // enough steps to roll past the elastic angle of the larger cap
        const double theta_cap = std::max(cap, std::max(cap_i, cap_j)) / Harm::stiffness(c, k.r_eff);
        const long steps = long(theta_cap / (std::fabs(spin) * dt)) + 3;
        if (steps > 2000000) continue;  // the slowest rate at the finest dt: covered by the others
        RollingHistory hh, ho;
        RollingTorque mh, mo;
        for (long n = 0; n < steps; ++n) {
          mh = Harm::torque(c, k, fn, hh);
          mo = Own::torque(c, k, fn, ho);
        }
        const double s = spin > 0 ? 1.0 : -1.0;
        BOOST_TEST(mh.mi == -s * cap, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(mh.mj == s * cap, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(mo.mi == -s * cap_i, boost::test_tools::tolerance(1e-9));
        if (pr.rj > 0) BOOST_TEST(mo.mj == s * cap_j, boost::test_tools::tolerance(1e-9));
      }
}

// Eq. 4.6 at the limits: no overlap gives no lever; psi scales it linearly.
BOOST_AUTO_TEST_CASE(shifted_normal_lever_of_eq_4_6) {
  const double lam = 0.5 * std::sqrt(2e-3 * 2e-3 - (2e-3 - 0.5e-6) * (2e-3 - 0.5e-6));
  BOOST_TEST(shifted_normal_lever(0.5, 2e-3, 1e-6) == lam, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(shifted_normal_lever(1.0, 2e-3, 1e-6) == 2.0 * lam, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(shifted_normal_lever(0.5, 2e-3, 0.0) == 0.0);
  BOOST_TEST(shifted_normal_lever(0.5, 2e-3, -1e-6) == 0.0);
}

BOOST_AUTO_TEST_CASE(viscous_rolling_is_proportional_to_the_rolling_velocity) {
  ContactParams c;
  c.rolling = {1e-3, 0.5, 1.0};
  NoHistory h;
  const auto k = rolling_kin(2e-3, 2e-3, 1e-6, 2.0, 1e-6);
  // eq. 2.16-2.17: T = -D_r w', w' = r_eff (omega_i - omega_j)
  const RollingTorque m = RollingViscous::torque(c, k, 1.0, h);
  BOOST_TEST(m.mi == -1e-3 * 1e-3 * 2.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(m.mj == -m.mi);
  BOOST_TEST(RollingViscous::torque(c, k, 0.0, h).mi == 0.0);  // no load, no torque
}

// Eq. 4.5 read literally (contact/rolling_shifted_normal_literal.hpp): M_i = -lambda Fn sign(w'),
// M_j = +lambda Fn sign(w'), exactly, at any spin and time step, with no memory; zero at
// w' = 0 and on an unloaded contact. Tolerance 1e-12 relative: the same arithmetic as eq. 4.6.
BOOST_AUTO_TEST_CASE(shifted_normal_literal_torque_is_minus_lambda_fn_sign_of_spin) {
  const ContactParams c = thesis_contact();
  using Harm = RollingShiftedNormalLiteral<LeverHarmonic>;
  using Own = RollingShiftedNormalLiteral<LeverOwn>;
  struct Pair { double ri, rj, delta; };
  const Pair pairs[] = {{0.5e-3, 0.5e-3, 1e-6}, {0.5e-3, 1.0e-3, 4e-6}, {1.0e-3, 0.0, 8e-6}};
  for (const Pair& pr : pairs)
    for (double dt : {1e-7, 1e-5})
      for (double spin : {1e-12, 1e-3, 1e3, -1e-12, -1e3, 0.0}) {
        const double fn = 1.2e7 * pr.delta;
        const auto k = rolling_kin(pr.ri, pr.rj, pr.delta, spin, dt);
        const double s = spin > 0 ? 1.0 : spin < 0 ? -1.0 : 0.0;
        const double cap = shifted_normal_lever(0.5, k.r_lever, pr.delta) * fn;
        const double cap_i = shifted_normal_lever(0.5, pr.ri, pr.delta) * fn;
        const double cap_j = pr.rj > 0 ? shifted_normal_lever(0.5, pr.rj, pr.delta) * fn : 0.0;
        BOOST_TEST(cap > 0.0);
        NoHistory none;
        // the first step already carries the full torque: no spring to load
        const RollingTorque mh = Harm::torque(c, k, fn, none);
        const RollingTorque mo = Own::torque(c, k, fn, none);
        BOOST_TEST(mh.mi == -s * cap, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mh.mj == s * cap, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mo.mi == -s * cap_i, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mo.mj == s * cap_j, boost::test_tools::tolerance(1e-12));
        if (s == 0.0) {
          BOOST_TEST(mh.mi == 0.0);
          BOOST_TEST(mh.mj == 0.0);
        }
        // unloaded: no torque whatever the spin
        const RollingTorque m0 = Harm::torque(c, k, 0.0, none);
        BOOST_TEST(m0.mi == 0.0);
        BOOST_TEST(m0.mj == 0.0);
      }
  // a reversal of the spin reverses the torque at once (no elastic range, unlike the spring)
  const auto kp = rolling_kin(0.5e-3, 0.5e-3, 1e-6, 1e-3, 1e-7);
  const auto km = rolling_kin(0.5e-3, 0.5e-3, 1e-6, -1e-3, 1e-7);
  NoHistory none;
  const double a = Harm::torque(c, kp, 12.0, none).mi, b = Harm::torque(c, km, 12.0, none).mi;
  BOOST_TEST(a < 0.0);
  BOOST_TEST(b == -a);
}

BOOST_AUTO_TEST_SUITE_END()
