// A verification case: runs one analytic situation and compares quantities with their
// reference (a formula or a GSL solution), each with a stated tolerance (docs/architecture.md).
// Cases are named law_case; `dem2d verify` and the Boost.Test suite run the same functions.
#pragma once
#include "scene/scene_patch.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem2d::verify {

struct Result {
  std::string quantity;   // what is compared, e.g. "e_zeta0.3_disk_wall"
  double dt = 0.0;        // time step used [s]
  double value = 0.0;     // ours
  double reference = 0.0; // analytic / GSL
  double error = 0.0;     // relative error |value - reference| / |reference| (absolute if reference == 0)
  double tolerance = 0.0; // pass if error <= tolerance
  double wall_s = 0.0;    // run time of the simulation behind this row
  bool pass = false;
  bool absolute = false;  // error and tolerance in the value's unit (reference 0, or asked for)
  std::string note;       // how the reference is computed, or the unit

  static Result compare(std::string q, double dt, double value, double reference, double tol,
                        double wall_s, std::string note = "", bool absolute = false);
};

struct Options {
  double dt_factor = 1.0;  // the case's default step times this (the sweep ladder)
  // `dem2d audit --set` / --reading: applied to every scene the case runs (scene/scene_patch.hpp)
  ScenePatchPtr patch;
};

struct Case {
  std::string name;         // law_case, e.g. "normal_collision_restitution"
  std::string description;  // one sentence for the report
  std::string reference;    // where the formula comes from
  std::function<std::vector<Result>(const Options&)> run;
  std::vector<double> sweep_factors = {4, 2, 1, 0.5, 0.25};  // dt ladder for --sweep
};

// Every case, in report order (verification/all_cases.cpp).
const std::vector<Case>& all_cases();
const Case* find_case(const std::string& name);

}  // namespace dem2d::verify
