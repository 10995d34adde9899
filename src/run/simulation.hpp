// Runs a scene: stages with their setting changes and end conditions, probes, snapshots,
// checkpoints, progress, and the stops a person needs explained (docs/running.md).
#pragma once
#include "io/h5_file.hpp"
#include "run/output_file.hpp"
#include "run/probes.hpp"
#include "scene/scene.hpp"
#include "scene/scene_patch.hpp"
#include "world/build_world.hpp"
#include "world/world.hpp"
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dem2d {

struct RunOptions {
  std::string out_file;           // empty: the scene's output.file
  bool quiet = false;             // no start banner, progress or summary
  bool write_file = true;         // false: run in memory only (verification, benchmarks)
  double checkpoint_every = -1;   // [s]; < 0: the scene's output.checkpoint_every
  std::string scene_text;         // the TOML text, stored in the file for --resume
  std::vector<std::string> overrides;
  long long stop_at_step = -1;    // acts as if SIGINT came at this step (tests of --resume)
  // An existing output is replaced only when true (dem2d run sets it from --overwrite; the
  // library default keeps the API's behaviour). See docs/running.md.
  bool overwrite = true;
  // Instability guards at the observation points (docs/running.md, "Stops"): a grain that
  // moves more than this fraction of the smallest radius in one step stops the run.
  double max_step_move_fraction = 0.5;
  long long guard_every = 64;     // steps between the guards' checks
  // Settings applied to the scene before the world is built (a reading, `audit --set`;
  // scene/scene_patch.hpp); null: the scene as given.
  ScenePatchPtr patch;
};

struct RunSummary {
  long long steps = 0;
  double wall_s = 0.0;
  double t_end = 0.0;
  std::size_t contacts = 0;
  bool interrupted = false;
  int stages_done = 0;
};

// Per-step callback for in-memory users (verification cases): called at observer time.
using StepHook = std::function<void(const World&)>;

// The parts of a stage that a program gives in code rather than a scene file gives in keys
// (the studies: a servo gain known once dt is, a platen speed from the consolidated height,
// the rows of a test, an end that is a compound test). Index k belongs to Scene::stages[k];
// an empty member does nothing. The stage runs in the same loop as every other, with the
// same guards, checkpoints, progress and stops.
struct StageHooks {
  std::function<void(World&)> on_start;        // after the stage's setting changes
  // At observer time (forces, positions and velocities at t_k) on the stage's first step and
  // every observe_every steps after it; a step nobody observes runs fused (world/step.hpp).
  std::function<void(const World&)> observe;
  long long observe_every = 1;
  // Checked after every step; true ends the stage. A stage whose scene end condition is empty
  // (no duration, no quantity) ends only by this; otherwise by whichever comes first.
  std::function<bool()> done;
};

class Simulation {
 public:
  Simulation(Scene scene, RunOptions opt);
  // Continues a run from the checkpoint in an output file (dem2d run --resume).
  static Simulation resume(const std::string& h5_path, RunOptions opt);
  // The same with the scene given (the file's scene text is not read).
  static Simulation resume_with_scene(Scene scene, const std::string& h5_path, RunOptions opt);
  RunSummary run(const StepHook& hook = nullptr);
  // Programmatic parts of the stages (StageHooks); call before run().
  void set_stage_hooks(std::vector<StageHooks> hooks);
  World& world() { return world_; }
  const Scene& scene() const { return scene_; }
  const BuildReport& build_report() const { return report_; }

 private:
  void open_output(bool fresh);
  void write_snapshot();
  void write_checkpoint();
  void write_checkpoint_group(h5::File& f, const std::string& c);
  std::string verified_checkpoint(h5::File& f);
  void load_checkpoint(h5::File& f);
  std::uint64_t inputs_hash() const;
  void check_guards();
  struct GuardEnergy {
    double e = 0.0;      // the scheme's discrete energy at t_k (kinetic, elastic, potential)
    double scale = 0.0;  // kinetic plus elastic energy
  };
  GuardEnergy guard_energy() const;
  void check_disk_space();
  void finish_output(bool complete);
  template <class Model> void run_stages(RunSummary& sum, const StepHook& hook);
  bool stage_done(const StageSpec& st) const;
  double quantity(const std::string& name) const;
  [[noreturn]] void fail_unstable(int overlap, int not_finite);
  void check_state_finite(const std::string& when) const;
  double kn_max() const;  // the largest normal stiffness of the scene
  double m_min() const;   // the smallest grain mass

  Scene scene_;
  RunOptions opt_;
  BuildReport report_;
  World world_;
  std::vector<Probe> probes_;
  std::optional<h5::File> out_;
  std::uint64_t inputs_hash_ = 0;  // of the scene and grains as built (inputs_hash)
  OutputLock lock_;
  std::string final_file_;        // where the output ends up (opt_.out_file is the file written)
  std::vector<long long> stage_steps_;  // steps of each stage with a fixed duration (step_count.hpp)
  long long guard_step_ = -1;     // last step the guards looked at, and what they saw then
  std::vector<double> guard_x_, guard_y_;
  double guard_energy_ = 0.0;    // the lowest guard_energy() seen since the check is on
  bool guard_energy_set_ = false;
  int guard_rises_ = 0;
  std::uint64_t guard_body_version_ = 0;  // World::body_force_version at the last check
  double energy0_ = 0.0;
  bool energy0_set_ = false;
  int stage_ = 0;
  long long stage_start_step_ = 0;
  bool stage_started_ = false;   // changes of the current stage applied
  long long snapshots_ = 0;
  long long next_snapshot_step_ = 0;
  long long next_checkpoint_step_ = -1;
  std::vector<double> row_;
  // The current stage's ramped settings (SettingChange::ramp): their values at its start, two
  // per ramped change in the stage's order (kept in the checkpoint).
  std::vector<double> ramp_from_;
  void start_ramps(const StageSpec& st);
  void apply_ramps(const StageSpec& st);
  std::vector<StageHooks> hooks_;
  const StageHooks* stage_hooks() const {
    return std::size_t(stage_) < hooks_.size() ? &hooks_[std::size_t(stage_)] : nullptr;
  }
};

// Set by SIGINT / SIGTERM; the run writes a checkpoint and closes its file.
void install_signal_handlers();
bool stop_requested();

}  // namespace dem2d
