// One time step, in named stages (Box2D style), instantiated once per contact model:
//   1 pack         position, radius and velocity at the integer step, v_k = v_{k-1/2} +
//                  a_{k-1} dt/2 (eq. 2.20), packed per grain for the pair loop
//   2 neighbours   rebuild the pair lists if the skin is used up
//   3 contacts     every pair: kinematics -> normal, tangential and rolling laws -> one force
//                  record per pair (parallel, no writes to grains, so any thread count gives
//                  the same bits); simd_width pairs at once in the lanes of vdouble, each lane
//                  with the lone pair's bits (core/simd.hpp)
//   4 gather       each grain sums its pairs in ascending pair order (deterministic), reading
//                  one PairForce record per pair: force, torque of Ft and rolling torque
//   4b bonds       only in a world with bonds: each bond's law added to its two grains in
//                  ascending bond order (world/bond_stage.hpp); a world without bonds never
//                  enters it (one test per step, none per contact)
//   5 kick         v_{k+1/2} = v_{k-1/2} + a_k dt (eq. 2.19)
//   6 drift        x_{k+1} = x_k + v_{k+1/2} dt (eq. 2.18)
//   7 walls        prescribed and servo motions to t_{k+1}
// The observer is called after stage 4, when positions, forces and v_k belong to time t_k. On
// a step nobody observes, stages 5 and 6 run in the pass of stage 4 (finish_step), block by
// block: a grain's forces are still in cache when it moves.
#pragma once
#include "contact/contact_geometry.hpp"
#include "contact/contact_model.hpp"
#include "walls/wall_motion.hpp"
#include "world/bond_stage.hpp"
#include "world/neighbour_update.hpp"
#include "world/world.hpp"
#include <cmath>
#include <cstddef>
#include <utility>

namespace dem2d {

struct StepFlags {
  int overlap_too_large = 0;
  int not_finite = 0;
};

namespace detail {

// The result of one contact (T = double) or of simd_width contacts (T = vdouble), before it
// is stored.
template <class T>
struct PairResultT {
  T fn, ft, nx, ny, delta;
  T mi, mj;  // rolling torques on i and on j (zero without rolling resistance)
  mask_of<T> slip;
};

// Kinematics -> laws for one pair, or a lane of pairs (Wall = false), or a grain and a wall
// point (Wall = true, the wall as a body of radius 0). Returns where the bodies touch; where
// they do not, the spring histories are reset (they start from zero at the next contact,
// thesis 3.4) and `out` is to be ignored. No branches on the data: a lane computes what a lone
// contact computes, so both give the same bits (core/simd.hpp).
template <class Model, bool Wall, class T>
inline mask_of<T> pair_kernel(const ContactParams& prm, T xi, T yi, T xj, T yj, T ri, T rj, T vxi,
                              T vyi, T wi, T vxj, T vyj, T wj, double dt,
                              typename Model::template HistoryT<T>& h,
                              typename Model::template RollHistoryT<T>& rh, double overlap_limit,
                              int& bad, PairResultT<T>& out) {
  const ContactGeometryT<T> geo = contact_geometry(xi, yi, xj, yj, ri, rj);
  const mask_of<T> touch = geo.touch;
  const T nx = geo.nx, ny = geo.ny, delta = geo.delta;
  // overlap against the smaller radius (the grain's own on a wall)
  const T r_small = Wall ? ri : select(rj < ri, rj, ri);
  if (any_of(mask_of<T>(touch & (delta > overlap_limit * r_small)))) bad = 1;
  const T rvx = vxi - vxj, rvy = vyi - vyj;
  KinematicsT<T> k;
  k.delta = delta;
  k.vn = rvx * nx + rvy * ny;
  k.vs = -rvx * ny + rvy * nx + ri * wi + rj * wj;  // eq. 2.13 with s = n turned +90 deg
  k.spin = wi - wj;
  k.ri = ri; k.rj = rj;
  k.r_eff = Wall ? ri : ri * rj / (ri + rj);
  k.r_lever = Wall ? ri : 2.0 * k.r_eff;
  k.dt = dt;
  const T fn = Model::Normal::force(prm.normal, delta, k.vn);
  const TangentialForceT<T> tf = Model::Tangential::force(prm.tangential, k, h, fn);
  if constexpr (Model::has_history) h.ds = select(touch, h.ds, splat<T>(0.0));
  const RollingTorqueT<T> rt = Model::Rolling::torque(prm, k, fn, rh);  // thesis eq. 4.5-4.6
  if constexpr (Model::has_roll_history) rh.theta = select(touch, rh.theta, splat<T>(0.0));
  out = {fn, tf.ft, nx, ny, delta, rt.mi, rt.mj, tf.slipping};
  return touch;
}

}  // namespace detail

template <class Model>
struct Stepper {
  // The body of stage 1 for grains k .. k + W - 1 (W = 1 for T = double, simd_width for
  // vdouble): position, radius and the velocity estimate v_k = v_{k-1/2} + a_{k-1} dt/2
  // (eq. 2.20) into their records in World::hot (a transpose for vdouble); returns their
  // largest squared displacement since the last rebuild (the check of stage 2).
  static auto packer(World& w) {
    const Grains& g = w.g;
    HotGrain* dest = w.hot.data();
    const double h = 0.5 * w.dt;
    const double *x = g.x.data(), *y = g.y.data(), *r = g.r.data();
    const double *vx = g.vx.data(), *vy = g.vy.data(), *om = g.omega.data();
    const double *ax = w.ax.data(), *ay = w.ay.data(), *al = w.alpha.data();
    const double *xr = w.x_ref.data(), *yr = w.y_ref.data();
    return [=](auto tag, std::size_t k) __attribute__((always_inline)) {
      using T = decltype(tag);
      constexpr std::size_t W = sizeof(T) / sizeof(double);
      const T X = load(x + k, T{}), Y = load(y + k, T{});
      const T VX = load(vx + k, T{}) + load(ax + k, T{}) * h;
      const T VY = load(vy + k, T{}) + load(ay + k, T{}) * h;
      const T WW = load(om + k, T{}) + load(al + k, T{}) * h;
      double* rec[W];
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) rec[l] = &dest[k + l].x;
      scatter4(X, Y, load(r + k, T{}), VX, rec);
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) rec[l] = &dest[k + l].vy;
      scatter4(VY, WW, T{}, T{}, rec);
      const T dx = X - load(xr + k, T{}), dy = Y - load(yr + k, T{});
      return max_lane(dx * dx + dy * dy);
    };
  }

  // Stage 1 for grains [a, e): simd_width grains at a time from a multiple of simd_width,
  // the ones before and after alone (a lane does what a lone grain does: the same bits).
  template <class Packer>
  static double pack_range(const Packer& pk, std::size_t a, std::size_t e) {
    constexpr std::size_t W = simd_width;
    double m = 0.0;
    auto keep = [&m](double d2) { m = d2 > m ? d2 : m; };
    std::size_t k = a;
    for (; k < e && k % W != 0; ++k) keep(pk(0.0, k));
    for (; k + W <= e; k += W) keep(pk(vdouble{}, k));
    for (; k < e; ++k) keep(pk(0.0, k));
    return m;
  }

  // Stage 1 (with the displacement check of stage 2); returns the largest squared
  // displacement since the last rebuild.
  static double pack(World& w) {
    const auto pk = packer(w);
    return team_reduce(w.team, 0.0, [=](std::size_t a, std::size_t e) __attribute__((always_inline)) {
      return pack_range(pk, a, e);
    }, [](double x, double y) { return y > x ? y : x; });
  }

  // Stage 3 for grain pairs and grain-wall pairs, in one parallel region.
  static void contacts(World& w, int& bad) {
    // one material: every pair has the same parameters, so simd_width pairs share one set
    // and go through the laws together; several: one pair at a time, the same kernel
    if (w.n_materials == 1) bad |= grain_pairs<true>(w);
    else bad |= grain_pairs<false>(w);
  }

  // The body of stage 3 for grain pairs p0 .. p0 + W - 1: W = 1 for T = double (one pair,
  // any material) or simd_width for T = vdouble (the lanes share one material's parameters):
  // one body for both, so a lane does exactly what a lone pair does. Returns the overlap flag.
  static auto pair_body(World& w) {
    const double dt = w.dt, lim = w.max_overlap_fraction;
    const index_t* pi = w.pairs.i.data(); const index_t* pj = w.pairs.j.data();
    const HotGrain* hot = w.hot.data();
    PairArrays& c = w.cg;
    // raw pointers: stores through them cannot alias the pointers themselves (no byte
    // stores here, see PairArrays::slip), so nothing is reloaded per pair
    constexpr bool roll = Model::Rolling::active;
    constexpr bool own = !Model::Rolling::same_lever;
    double* fna = roll ? c.fn.data() : nullptr;
    double* tha = Model::has_roll_history ? c.theta.data() : nullptr;
    double* mja = own ? c.mj.data() : nullptr;
    double* dsa = Model::has_history ? c.ds.data() : nullptr;
    PairForce* force = c.force.data();
    std::int32_t* slip = c.slip.data();
    return [=](auto tag, std::size_t p0, const ContactParams& prm) __attribute__((always_inline)) {
      using T = decltype(tag);
      constexpr std::size_t W = sizeof(T) / sizeof(double);
      const double* ra[W]; const double* rb[W];
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) { ra[l] = &hot[pi[p0 + l]].x; rb[l] = &hot[pj[p0 + l]].x; }
      T A[4], A2[4], B[4], B2[4];  // (x, y, r, vx) and (vy, w, -, -) of i and of j
      gather4(ra, 0, A); gather4(ra, 4, A2); gather4(rb, 0, B); gather4(rb, 4, B2);
      int f = 0;
      detail::PairResultT<T> r;
      typename Model::template HistoryT<T> h{};
      typename Model::template RollHistoryT<T> rh{};
      if constexpr (Model::has_history) h.ds = load(dsa + p0, T{});
      if constexpr (Model::has_roll_history) rh.theta = load(tha + p0, T{});
      const mask_of<T> touch = detail::pair_kernel<Model, false>(
          prm, A[0], A[1], B[0], B[1], A[2], B[2], A[3], A2[0], A2[1], B[3], B2[0], B2[1], dt, h, rh, lim, f, r);
      if constexpr (Model::has_history) store(dsa + p0, h.ds);
      if constexpr (Model::has_roll_history) store(tha + p0, rh.theta);
      const T zero = splat<T>(0.0);
      const T fn_t = select(touch, r.fn, zero);
      // the record's last field: Fn, or with rolling resistance the rolling torque on i
      // (PairForce); Fn then goes to its own array
      T q = fn_t;
      if constexpr (roll) {
        store(fna + p0, fn_t);
        q = select(touch, r.mi, zero);
      }
      if constexpr (own) store(mja + p0, select(touch, r.mj, zero));
      // force on i: -Fn n + Ft s, on j the opposite; eq. 2.14: both grains turn the same way
      const T fx = -r.fn * r.nx - r.ft * r.ny, fy = -r.fn * r.ny + r.ft * r.nx;
      // the records of the W pairs; pairs apart carry zeros
      double* rec[W];
#pragma GCC unroll 8
      for (std::size_t l = 0; l < W; ++l) rec[l] = &force[p0 + l].fx;
      scatter4(select(touch, fx, zero), select(touch, fy, zero), select(touch, r.ft, zero), q, rec);
      store_flags(slip + p0, mask_of<T>(touch & r.slip));
      return f;
    };
  }

  // Stage 3 for the grain pairs [p0, p1): with one material simd_width pairs at a time from
  // a multiple of simd_width, the ones before and after alone. Returns the overlap flag.
  template <bool OneMaterial>
  static auto pair_range(World& w) {
    const auto body = pair_body(w);
    const ContactParams* table = w.pair_params.data();
    const std::int32_t* param = w.cg.param.data();
    const ContactParams prm = table[0];
    return [=](std::size_t p0, std::size_t p1) __attribute__((always_inline)) {
      constexpr std::size_t W = simd_width;
      int f = 0;
      std::size_t p = p0;
      if constexpr (OneMaterial) {
        for (; p < p1 && p % W != 0; ++p) f |= body(0.0, p, prm);
        for (; p + W <= p1; p += W) f |= body(vdouble{}, p, prm);
      }
      for (; p < p1; ++p) f |= body(0.0, p, table[OneMaterial ? 0 : param[p]]);
      return f;
    };
  }

  // Stage 3 on each thread's grains (World::team): the pairs whose first grain is one of
  // them (the pair list is sorted by it), then their wall contacts.
  template <bool OneMaterial>
  static int grain_pairs(World& w) {
    const auto pairs = pair_range<OneMaterial>(w);
    const auto walls = wall_pair(w);
    const std::uint32_t* row = w.by_grain.row.data();
    const std::uint32_t* woff = w.wall_offset.data();
    return team_reduce(w.team, 0, [=](std::size_t a, std::size_t e) __attribute__((always_inline)) {
      int f = pairs(row[a], row[e]);
      for (std::uint32_t q = woff[a]; q < woff[e]; ++q) f |= walls(q);
      return f;
    }, [](int x, int y) { return x | y; });
  }

  // The body of stage 3 for grain-wall pair p; returns the overlap flag.
  static auto wall_pair(World& w) {
    const double dt = w.dt, lim = w.max_overlap_fraction;
    const HotGrain* hot = w.hot.data();
    ContactArrays* cwp = &w.cw;
    const index_t* wgrain = w.wgrain.data(); const index_t* wwall = w.wwall.data();
    const Wall* walls = w.walls.data();
    double* wpx = w.wpx.data(); double* wpy = w.wpy.data();
    return [=](std::size_t p) {
      ContactArrays& cw = *cwp;
      int wflag = 0;
      const index_t i = wgrain[p];
      const HotGrain& a = hot[i];
      const Wall& wl = walls[wwall[p]];
      const Vec2 q = closest_on_segment(wl.a, wl.b, Vec2(a.x, a.y));
      const Vec2 vq = wl.velocity_at(q);
      wpx[p] = q.x(); wpy[p] = q.y();
      detail::PairResultT<double> r;
      typename Model::template HistoryT<double> h{};
      typename Model::template RollHistoryT<double> rh{};
      if constexpr (Model::has_history) h.ds = cw.ds[p];
      if constexpr (Model::has_roll_history) rh.theta = cw.theta[p];
      // the wall as a body of radius 0 at the closest point q; it does not turn
      const bool touch = detail::pair_kernel<Model, true>(wl.params, a.x, a.y, q.x(), q.y(), a.r, 0.0, a.vx,
                                                          a.vy, a.w, vq.x(), vq.y(), 0.0, dt, h, rh, lim, wflag, r);
      if constexpr (Model::has_history) cw.ds[p] = h.ds;
      if constexpr (Model::has_roll_history) cw.theta[p] = rh.theta;
      if (!touch) {
        cw.fn[p] = cw.ft[p] = cw.fx[p] = cw.fy[p] = cw.ti[p] = cw.delta[p] = 0.0;
        if constexpr (Model::Rolling::active) cw.troll[p] = 0.0;
        cw.slip[p] = 0;
        return wflag;
      }
      cw.fn[p] = r.fn; cw.ft[p] = r.ft; cw.delta[p] = r.delta; cw.nx[p] = r.nx; cw.ny[p] = r.ny;
      cw.slip[p] = r.slip;
      cw.fx[p] = -r.fn * r.nx - r.ft * r.ny;
      cw.fy[p] = -r.fn * r.ny + r.ft * r.nx;
      cw.ti[p] = a.r * r.ft;
      if constexpr (Model::Rolling::active) { cw.troll[p] = r.mi; cw.ti[p] += r.mi; }
      return wflag;
    };
  }

  // Stage 4: forces and torques per grain (its pairs in ascending pair order, then its body
  // force, then its walls in ascending wall order), and wall loads.
  static_assert(sizeof(PairForce) == 4 * sizeof(double) && offsetof(PairForce, fx) == 0,
                "the gather reads a PairForce as four doubles");
  static void gather(World& w) {
    each_grain(w, grain_sums(w));
    wall_loads(w);
  }

  // body(k) for every grain k, on each thread's grains (World::team).
  template <class Body>
  static void each_grain(World& w, const Body& body) {
    team_for(w.team, [=](std::size_t a, std::size_t e) __attribute__((always_inline)) {
      auto b = body;
      for (std::size_t k = a; k < e; ++k) b(k);
    });
  }

  // The body of stage 4 for grain k.
  static auto grain_sums(World& w) {
    Grains& g = w.g;
    const std::uint32_t* off = w.by_grain.offset.data();
    const std::uint32_t* ent = w.by_grain.entry.data();
    const PairForce* pf = w.cg.force.data();
    const double* mj = w.cg.mj.data();
    const double* rad = g.r.data();
    const std::uint32_t* woff = w.wall_offset.data();
    const double* wfx = w.cw.fx.data(); const double* wfy = w.cw.fy.data(); const double* wti = w.cw.ti.data();
    const bool body = !w.body_ax.empty();
    const double* bax = w.body_ax.data(); const double* bay = w.body_ay.data(); const double* mass = g.mass.data();
    double* gfx = g.fx.data(); double* gfy = g.fy.data(); double* gt = g.torque.data();
    constexpr bool roll = Model::Rolling::active;
    constexpr bool own = !Model::Rolling::same_lever;
    // the few grains that touch a wall add its forces out of line, so the loop over all
    // grains stays short
    auto add_walls = [=](std::size_t k, double& fx, double& fy, double& t) __attribute__((noinline)) {
      for (std::uint32_t q = woff[k]; q < woff[k + 1]; ++q) { fx += wfx[q]; fy += wfy[q]; t += wti[q]; }
    };
    return [=](std::size_t k) __attribute__((always_inline)) {
      // the grain's pairs summed field by field in one register: each field is the sum in
      // ascending pair order, as four scalar sums would give: (fx, fy, Ft, q) times
      // (1, 1, r_k, 1) if k is i, (-1, -1, r_k, -1 with rolling, else 1) if k is j (PairForce)
      const vdouble4 side[2] = {vdouble4{1.0, 1.0, rad[k], 1.0}, vdouble4{-1.0, -1.0, rad[k], roll ? -1.0 : 1.0}};
      vdouble4 sum{};
      for (std::uint32_t e = off[k]; e < off[k + 1]; ++e) {
        const std::uint32_t p = ent[e] >> 1, sd = ent[e] & 1u;
        vdouble4 rec = load4(&pf[p].fx);
        if constexpr (own) {
          if (sd) rec[3] = -mj[p];  // j's own torque (times -1 below)
        }
        sum += rec * side[sd];
      }
      double fx = sum[0], fy = sum[1], t = roll ? sum[2] + sum[3] : sum[2];
      if (body) { fx += mass[k] * bax[k]; fy += mass[k] * bay[k]; }
      if (__builtin_expect(woff[k] != woff[k + 1], 0)) add_walls(k, fx, fy, t);
      gfx[k] = fx; gfy[k] = fy; gt[k] = t;
    };
  }

  // Stage 4, walls: the loads the grains put on each wall, and the work it does.
  static void wall_loads(World& w) {
    for (auto& wl : w.walls) { wl.force.setZero(); wl.moment_a = 0.0; wl.n_contacts = 0; }
    const ContactArrays& cw = w.cw;
    for (std::size_t p = 0; p < w.wgrain.size(); ++p) {
      Wall& wl = w.walls[w.wwall[p]];
      if (cw.fn[p] > 0 || cw.ft[p] != 0) {
        wl.force.x() -= cw.fx[p]; wl.force.y() -= cw.fy[p];
        const double rx = w.wpx[p] - wl.a.x(), ry = w.wpy[p] - wl.a.y();
        wl.moment_a += rx * (-cw.fy[p]) - ry * (-cw.fx[p]);
        ++wl.n_contacts;
        const Vec2 vq = wl.velocity_at(Vec2(w.wpx[p], w.wpy[p]));
        const double dw = (cw.fx[p] * vq.x() + cw.fy[p] * vq.y()) * w.dt;
        wl.work += dw;
        w.work_walls += dw;
      }
    }
  }

  // The body of stages 5-6 for grain k: kick and drift; the accelerations are kept for the
  // next estimate (eq. 2.20). Returns 1 if the grain's state is not finite.
  static auto kick_drift(World& w) {
    Grains& g = w.g;
    const double dt = w.dt;
    const double *fx = g.fx.data(), *fy = g.fy.data(), *tq = g.torque.data();
    const double *imx = g.inv_mx.data(), *imy = g.inv_my.data(), *ii = g.inv_i.data();
    double *vx = g.vx.data(), *vy = g.vy.data(), *om = g.omega.data();
    double *x = g.x.data(), *y = g.y.data(), *th = g.theta.data(), *rot = g.rot_accum.data();
    double *wax = w.ax.data(), *way = w.ay.data(), *wal = w.alpha.data();
    return [=](std::size_t k) __attribute__((always_inline)) {
      const double ax = fx[k] * imx[k], ay = fy[k] * imy[k], al = tq[k] * ii[k];
      vx[k] += ax * dt; vy[k] += ay * dt; om[k] += al * dt;
      x[k] += vx[k] * dt; y[k] += vy[k] * dt;
      const double dth = om[k] * dt;
      th[k] += dth; rot[k] += dth;
      wax[k] = ax; way[k] = ay; wal[k] = al;
      return int(!std::isfinite(x[k] + y[k] + om[k]));
    };
  }

  // Stages 5-6, with stage 4 first, grain block by grain block, if Gather (a step nobody
  // observes): a block's forces are still in cache when it moves. Each grain gets the
  // operations of the stages in turn: the same bits.
  template <bool Gather>
  static void finish_step(World& w, int& bad) {
    auto sums = [&w] {
      if constexpr (Gather) return grain_sums(w);
      else return [](std::size_t) {};
    }();
    const auto kick = kick_drift(w);
    bad |= team_reduce(w.team, 0, [=](std::size_t a, std::size_t e) __attribute__((always_inline)) {
      constexpr std::size_t block = 256;
      auto s = sums;
      auto kd = kick;
      int f = 0;
      for (std::size_t b0 = a; b0 < e;) {
        const std::size_t b1 = Gather ? std::min(b0 + block, e) : e;
        if constexpr (Gather)
          for (std::size_t k = b0; k < b1; ++k) s(k);
        // plain arithmetic on arrays indexed by k: `omp simd` lets the compiler vectorise it,
        // which it cannot prove safe itself for so many arrays (each lane does the IEEE
        // operations of a lone grain: no FMA, CMakeLists.txt)
#pragma omp simd reduction(| : f)
        for (std::size_t k = b0; k < b1; ++k) f |= kd(k);
        b0 = b1;
      }
      return f;
    }, [](int x, int y) { return x | y; });
    if constexpr (Gather) wall_loads(w);
  }

  // Stages 1-3: pack, neighbours, contacts.
  static void contact_stage(World& w, StepFlags& f) {
    // the packed grains do not depend on the pair lists: a rebuild needs no second pack
    if (needs_rebuild(w, pack(w))) rebuild_pairs(w);
    contacts(w, f.overlap_too_large);
    w.pairs_evaluated = true;
  }

  // Forces at the current positions (stages 1-4), without advancing time.
  static StepFlags forces(World& w) {
    StepFlags f;
    w.team.plan(w.n_grains());
    contact_stage(w, f);
    gather(w);
    if (!w.bonds.empty()) f.not_finite |= add_bond_forces(w);
    w.team.learn();
    return f;
  }

  // One step. `observe(w)` is called at t_k if `observed` (a caller that samples only some
  // steps says which); on the other steps stages 5 and 6 run in the pass of stage 4
  // (finish_step). Either way the same bits.
  template <class Observer>
  static StepFlags step(World& w, Observer&& observe, bool observed = true) {
    StepFlags f;
    w.team.plan(w.n_grains());
    contact_stage(w, f);
    // with bonds the gather runs whole first: the bond stage adds to the grains' sums
    const bool bonded = !w.bonds.empty();
    if (observed || bonded) {
      gather(w);
      if (bonded) f.not_finite |= add_bond_forces(w);
      if (observed) observe(w);
      finish_step<false>(w, f.not_finite);
    } else {
      finish_step<true>(w, f.not_finite);
    }
    w.team.learn();
    move_walls(w.walls, w.t, w.dt);
    w.t += w.dt;
    ++w.step;
    return f;
  }
  // A step nobody observes.
  static StepFlags step(World& w) {
    return step(w, [](const World&) {}, false);
  }
};

}  // namespace dem2d
