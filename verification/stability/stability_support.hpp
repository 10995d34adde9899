// What the sections of the stability study share: the thesis disk and parameters, one run
// through Simulation with its costs, the head-on collision, the pressed pair, and the limit of
// the engine's scheme on one damped oscillator.
//
// References: clipped restitution, Schwager and Poeschel, Granular Matter 9
// (2007) 465, eq. 21; undamped maximum overlap v0 sqrt(m*/kn); equilibrium overlap mg/kn;
// the engine's scheme on one oscillator stable for dt < (2/w)(sqrt(1 + 4 zeta^2) - 2 zeta)
// (world/time_step.cpp); the central difference for dt < (2/w)(sqrt(1 + zeta^2) - zeta).
// The engine's own stability guard is the overlap / finiteness check of world/step.hpp,
// which makes Simulation::run throw InstabilityError (run/simulation.cpp, fail_unstable).
#pragma once
#include "verification/case_support.hpp"
#include "verification/stability_study.hpp"
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace dem2d::verify::stability_detail {

using clock_type = std::chrono::steady_clock;

// Thesis Table 3.2 values and the disk used by every single-grain row.
constexpr double rho = 2600.0, radius = 1e-3, kn0 = 1.2e7, ks0 = 9.6e6, nu_n0 = 41.38, nu_s0 = 33.10;
constexpr double gravity = 9.81, eps0 = 0.02;  // eps: thesis eq. 2.27, "close to 1/50"

double disk_mass(double r);
double seconds_since(clock_type::time_point t0);
// CPU time of the calling thread: the machine may be shared, so costs are compared in CPU
// time (the wall time is reported too).
double thread_cpu_seconds();
// |v - ref| / |ref|, or |v| when the reference is 0
double rel(double v, double ref);

// One run through Simulation (the engine as a user runs it), with the instability detection.
struct Run {
  double wall_s = 0, cpu_s = 0, dt = 0, dt_crit = 0;
  std::string limiting;     // the oscillator that sets dt_crit
  long long steps = 0;
  bool caught = false;
  std::string message;
  long long err_step = -1;
  index_t err_grain = -1;
};
Run run_scene(const Scene& s, const std::function<void(const World&)>& hook);
// Copies the run's costs, steps, dt and (when caught) its InstabilityError into the row.
void fill_run(StabilityRow& row, const Run& r);

// The normal and tangential parameters given; rolling damping D_r = 0 and the default psi = 0.5.
ContactParams params(double kn, double nu_n, double ks, double nu_s, double mu_s = 0.5, double mu_k = 0.45);

// Head-on collision of two equal disks (radius 1 mm) at relative speed v0; e measured from
// the velocities at the end (observer time, eq. 2.20).
struct Collision {
  Run run;
  double e = 0, e_ref = 0, tc_ref = 0, max_overlap = 0;
};
Collision collide_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, double gap = 1e-6,
                       double v0 = 0.1);

// The row of one collision run: restitution against the clipped formula.
StabilityRow collision_row(const std::string& setting, const Collision& o);

// Two equal disks pressed together by opposite body forces (group gravities +a and -a along
// x), released at rest just touching: a persistent disk-disk contact, the oscillator that
// sets the engine's critical step when the tangential law is "none" (m* = m/2). The given
// velocity is v_{-1/2} = -a dt/2 per disk, a disk at rest at t = 0 (see normal_rest_on_plane).
// lock_y holds both centres on the x axis, so that with friction only the spins carry the
// tangential mode (two free disks pressed head-on would roll off each other, a physical
// instability that would hide the numerical one).
struct PressedOptions {
  double accel = gravity;
  double spin0 = 0.0;   // initial spin of the left disk [rad/s]
  bool lock_y = false;
};
struct Pressed {
  Run run;
  double final_overlap = 0, max_overlap = 0, max_spin = 0;
  double e_osc = 0;                          // 2 (m a)^2 / kn: elastic energy at the turning point of the exact motion
  double energy0 = 0, energy_dev_max = 0;    // max |E - E0| over the run
  double energy_first = 0, energy_last = 0;  // mean E over the first / last 20 % of the steps
  long long gain_step = -1;                  // first step where E - E0 > e_osc (energy gained, not possible physically)
  double max_ft_ratio = 0;                   // max |Ft| / (mu_s Fn)
  long long slip_steps = 0;
};
Pressed pressed_pair(const ContactParams& c, TangentialLawKind law, double dt, bool force, long long n_steps,
                     const PressedOptions& po = {});

// Whether the engine's step on one damped oscillator is stable at w dt = wdt (Jury's test, derived
// at the definition), and the limit w dt it gives for the damping ratio zeta.
bool scheme_stable(double wdt, double zeta);
double scheme_limit_wdt(double zeta);

// memcmp of two arrays: the same bits, not merely close values.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace dem2d::verify::stability_detail
