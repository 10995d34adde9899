#include "validation/study/stage_run.hpp"

#include "core/types.hpp"

namespace dem2d::study {

Simulation in_memory_simulation(Scene scene, const ScenePatchPtr& patch) {
  RunOptions ro;
  ro.quiet = true;
  ro.write_file = false;
  ro.patch = patch;
  return Simulation(std::move(scene), ro);
}

RunSummary run_stages(Simulation& sim, std::vector<StageHooks> hooks, const std::string& label) {
  sim.set_stage_hooks(std::move(hooks));
  try {
    return sim.run();
  } catch (const InstabilityError& e) {
    throw InstabilityError(label + ": " + e.what(), e.step, e.grain);
  } catch (const InputError& e) {
    throw InputError(label + ": " + e.what());
  }
}

}  // namespace dem2d::study
