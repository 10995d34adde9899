// The pair loop puts simd_width contacts in the lanes of one vdouble (core/simd.hpp). A lane
// must give exactly the bits of the same contact computed alone, or the results would depend
// on which pairs share a block, and so on the pair count and the thread count (docs/architecture.md, determinism).
// Random contacts near touching (small overlaps, many of them slipping, some apart) through
// every tangential law and both rolling laws, compared with memcmp.
#include "world/step.hpp"
#include <boost/test/unit_test.hpp>
#include <cstdint>
#include <vector>
#include <cstring>
#include <random>

using namespace dem2d;

namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Draw {
  std::mt19937_64 gen{20261213};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  double operator()() { return u(gen); }
};

// One random contact: radii 0.3-0.7 mm, centre distance within +-1e-4 of touching.
struct Contact {
  double x[12];
  double ds, theta;
};

Contact draw_contact(Draw& d) {
  Contact c{};
  const double ri = 0.5e-3 + 0.2e-3 * d(), rj = 0.5e-3 + 0.2e-3 * d();
  const double a = 3.14159 * d(), dist = (ri + rj) * (1.0 - 1e-4 * (d() + 0.8));
  c.x[0] = 1e-3 * d(); c.x[1] = 1e-3 * d();
  c.x[2] = c.x[0] + dist * std::cos(a); c.x[3] = c.x[1] + dist * std::sin(a);
  c.x[4] = ri; c.x[5] = rj;
  for (int q = 6; q < 12; ++q) c.x[q] = 0.1 * d();
  c.ds = 2e-7 * d();
  c.theta = 2e-3 * d();  // about the rolling spring's angle at its cap: some contacts roll
  return c;
}

template <class Model>
void check_model(const char* name) {
  ContactParams prm;
  prm.normal = {1.2e7, 0.3};
  prm.tangential = {0.8 * 1.2e7, 0.02, 0.5, 0.4};
  prm.rolling = {1e-4, 0.5};
  Draw d;
  long mismatches = 0, slipping = 0, apart = 0, compared = 0, turning = 0;
  for (int it = 0; it < 20000; ++it) {
    Contact c[simd_width];
    vdouble v[12];
    double ds0[simd_width], th0[simd_width];
    for (int l = 0; l < simd_width; ++l) {
      c[l] = draw_contact(d);
      for (int q = 0; q < 12; ++q) v[q][l] = c[l].x[q];
      ds0[l] = c[l].ds;
      th0[l] = c[l].theta;
    }
    typename Model::template HistoryT<vdouble> hv{};
    typename Model::template RollHistoryT<vdouble> rhv{};
    if constexpr (Model::has_history) hv.ds = load(ds0);
    if constexpr (Model::has_roll_history) rhv.theta = load(th0);
    int flag_v = 0;
    detail::PairResultT<vdouble> rv{};
    const vmask tv = detail::pair_kernel<Model, false>(prm, v[0], v[1], v[2], v[3], v[4], v[5], v[6],
                                                       v[7], v[8], v[9], v[10], v[11], 1e-6, hv, rhv, 0.5,
                                                       flag_v, rv);
    for (int l = 0; l < simd_width; ++l) {
      const double* x = c[l].x;
      typename Model::template HistoryT<double> h{};
      typename Model::template RollHistoryT<double> rh{};
      if constexpr (Model::has_history) h.ds = ds0[l];
      if constexpr (Model::has_roll_history) rh.theta = th0[l];
      int flag = 0;
      detail::PairResultT<double> r{};
      const bool t = detail::pair_kernel<Model, false>(prm, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7],
                                                       x[8], x[9], x[10], x[11], 1e-6, h, rh, 0.5, flag, r);
      bool ok = t == (tv[l] != 0);
      if constexpr (Model::has_history) ok = ok && same(h.ds, hv.ds[l]);
      if constexpr (Model::has_roll_history) ok = ok && same(rh.theta, rhv.theta[l]);
      if (t) {
        ok = ok && same(r.fn, rv.fn[l]) && same(r.ft, rv.ft[l]) && same(r.nx, rv.nx[l]) &&
             same(r.ny, rv.ny[l]) && same(r.delta, rv.delta[l]) && r.slip == (rv.slip[l] != 0) &&
             same(r.mi, rv.mi[l]) && same(r.mj, rv.mj[l]);
        slipping += r.slip;
        turning += r.mi != 0.0;
        ++compared;
      } else {
        ++apart;
      }
      mismatches += !ok;
    }
  }
  BOOST_TEST_MESSAGE(name << ": " << compared << " touching contacts compared (" << slipping
                          << " slipping, " << turning << " with a rolling torque), " << apart << " apart, " << mismatches << " mismatches");
  BOOST_TEST(mismatches == 0);
  BOOST_TEST(compared > 10000);  // the draw must exercise the laws, not only the cut-off
  BOOST_TEST(apart > 1000);
  if (std::string(Model::Tangential::name) != "none") BOOST_TEST(slipping > 100);
  if (Model::Rolling::active) BOOST_TEST(turning > 1000);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(simd)

BOOST_AUTO_TEST_CASE(lanes_give_the_same_bits_as_one_contact) {
  check_model<ContactModel<true, TangentialViscoElastic, RollingNone>>("visco_elastic");
  check_model<ContactModel<true, TangentialStickSlip, RollingShiftedNormal<LeverHarmonic>>>("stick_slip + shifted_normal");
  check_model<ContactModel<true, TangentialStickSlip, RollingShiftedNormal<LeverOwn>>>("stick_slip + shifted_normal, own lever");
  check_model<ContactModel<true, TangentialStickSlip, RollingShiftedNormalLiteral<LeverHarmonic>>>("stick_slip + shifted_normal_literal");
  check_model<ContactModel<true, TangentialViscoPlastic, RollingViscous>>("visco_plastic + viscous");
  check_model<ContactModel<true, TangentialCoulomb, RollingNone>>("coulomb");
  check_model<ContactModel<false, TangentialViscoElastic, RollingNone>>("visco_elastic, unclipped normal");
  check_model<ContactModel<true, TangentialNone, RollingNone>>("frictionless");
}

// The per-grain arrays start on a cache line, so the lanes' 64-byte loads of the per-grain
// loops do not straddle two lines (app/aligned_heap.cpp): any vector of 4 kB or more,
// whatever its element type (512 doubles = 4096 bytes is the smallest that must be aligned;
// a smaller block keeps malloc's 16 bytes, which nothing here can tell from chance).
BOOST_AUTO_TEST_CASE(large_arrays_start_on_a_cache_line) {
  for (std::size_t n : {512u, 4500u, 18000u, 72001u}) {
    std::vector<double> d(n);
    std::vector<std::int32_t> i(2 * n);
    BOOST_TEST(reinterpret_cast<std::uintptr_t>(d.data()) % 64 == 0u);
    BOOST_TEST(reinterpret_cast<std::uintptr_t>(i.data()) % 64 == 0u);
  }
}

BOOST_AUTO_TEST_SUITE_END()
