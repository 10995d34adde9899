// The conventional biaxial compression study (thesis 3.7, Figs. 3.16-3.20, Tables
// 3.4-3.5, and phi_c of Table 5.3): one sample prepared by isotropic compression, three
// tests at sigma_3 = 50, 100 and 150 kPa, a second strain rate at 100 kPa, a halved time
// step on the smoke sample, Mohr-Coulomb envelopes at peak and at the residual state, and
// the report (figures, data, summary.json, report.md) written from that run only.
//
//   dem2d reproduce biaxial [--size smoke|full] [--jobs N] [--out DIR] [--reuse-sample]
#pragma once
#include "sample/isotropic_compression.hpp"
#include "validation/biaxial/biaxial_test.hpp"
#include "validation/cell/mohr_fit.hpp"
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::biaxial {

// The thesis's numbers the study compares with.
namespace thesis {
inline constexpr double sigma3[3] = {50e3, 100e3, 150e3};           // Table 3.4 [Pa]
inline constexpr double sigma1_peak[3] = {153e3, 307e3, 452e3};     // Table 3.4 [Pa]
inline constexpr double phi_peak = 29.86;  // text of 3.7 [deg] (Table 3.5 rounds it to 30)
inline constexpr double c = 0.0;           // Table 3.5 [Pa]
inline constexpr double phi_c = 20.0;      // Table 5.3, CBCT critical state [deg]
inline constexpr double min_grains = 4000; // 3.7: "greater than 4000 particles"
}  // namespace thesis

using study::Check;
using study::Metric;
using study::Options;

// What one test gave, reduced to the numbers the report and the assertions use.
struct TestSummary {
  std::string name, role;        // role: "main", "rate_check", "eps_check"
  double sigma3_target = 0;      // [Pa]
  double ran_psi = 0;            // psi as run (after a reading or --set)
  double q_peak = 0, eps_a_peak = 0, sigma1_peak = 0, sigma3_peak = 0, phi_mob_peak = 0;
  // residual state: means over the last residual_window of axial strain
  double window_from = 0, window_to = 0;
  double q_res = 0, q_res_sd = 0, sigma1_res = 0, sigma3_res = 0, phi_mob_res = 0;
  double q_res_slope = 0;        // dq/d eps_a over the window [Pa], from a least-squares line
  double eps_v_res_slope = 0;    // d eps_v / d eps_a over the window
  double eps_v_min = 0, eps_a_at_eps_v_min = 0, eps_v_end = 0;
  double dilatancy_max_deg = 0;  // largest dilatancy angle over a 1 % strain window
  double inertial_number = 0;    // mean over the test
  double sigma3_max_dev = 0;     // largest |sigma3 - target| / target over the rows
  double lw_vs_wall_q = 0;       // mean |(lw_s1 - lw_s2) - q| / q_peak over the test
  // contact mobilisation (Row): at the peak row, and the mean over the residual window
  double roll_mob_peak = 0, roll_cap_peak = 0, fric_mob_peak = 0;
  double roll_mob_res = 0, roll_cap_res = 0, fric_mob_res = 0;
  // stresses on the initial dimensions: sigma1 W / W0, sigma3 H / H0 at the peak of that q
  double sigma1_peak_initial = 0, sigma3_peak_initial = 0, phi_mob_peak_initial = 0;
};

struct StudyResult {
  Options options;
  sample::Prepared sample;               // the study's sample
  sample::Prepared smoke_sample;         // full size: the smoke sample of the time-step check
  bool has_separate_eps_sample = false;
  double prep_wall_s = 0, smoke_prep_wall_s = 0;
  bool sample_reused = false;
  std::vector<TestResult> tests;         // main tests (ascending sigma_3), then the checks
  std::vector<TestSummary> summaries;    // aligned with tests
  cell::Envelope peak, residual;
  cell::Envelope peak_initial;           // peak envelope with the stresses on the initial dimensions
  // residual envelope read at fixed axial strains (mean over +-1 % around each)
  std::vector<double> phi_c_at_strain, phi_c_strains;
  double phi_peak_c0 = 0, phi_res_c0 = 0;  // the same with c = 0 imposed
  std::vector<Metric> metrics;
  std::vector<Check> checks;             // the smoke assertions (evaluated for both sizes)
  double residual_window = 0;
};

// Reduces a test to its summary (peak, residual window, volumetric response).
TestSummary summarise(const TestResult& t, const std::string& role, double residual_window);

// The study (validation/study/study.hpp): its runs, reductions and figures.
study::Study study();

// Runs the sample preparations and every test, reduces them, draws the figures and returns
// the report (the study layer writes summary.json, report.md and the index rows from it).
study::Report run(const Options& opt);

// Draws the figures and writes the data tables into r.options.out; returns the study's words
// for report.md.
study::Text write_report(const StudyResult& r, double wall_s);

}  // namespace dem2d::biaxial
