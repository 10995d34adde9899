// A study's test run: a Scene whose stages carry StageHooks (run/simulation.hpp), run in
// memory through the same loop as `dem2d run` (guards, instability stops, the same bits).
// A stop names the test: "biaxial test 's3_50kPa': unstable at step ...".
#pragma once
#include "run/simulation.hpp"

#include <string>
#include <vector>

namespace dem2d::study {

// Builds the Simulation (the caller may adjust sim.world() before running it). patch: the
// study's reading and --set (Options::patch), applied to the scene first.
Simulation in_memory_simulation(Scene scene, const ScenePatchPtr& patch);

// Runs it with the hooks; errors are re-thrown with `label` in front.
RunSummary run_stages(Simulation& sim, std::vector<StageHooks> hooks, const std::string& label);

}  // namespace dem2d::study
