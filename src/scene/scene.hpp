// A scene as read from its TOML file (docs/scenes.md documents every key). SI units.
// This is plain data: scene_toml.cpp fills it, world/ builds the simulation from it.
#pragma once
#include "contact/bond_params.hpp"
#include "contact/contact_params.hpp"
#include "contact/law_kinds.hpp"
#include "core/types.hpp"
#include "scene/setting_target.hpp"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dem2d {

enum class NeighbourKind { automatic, listed, all_pairs, cell_grid };

struct MaterialSpec {
  std::string name;
  double density = 2600.0;  // [kg/m^3]
  ContactParams contact;    // used for contacts between two grains of this material
};

// Explicit parameters for contacts between two different materials. Without one, each
// parameter is mixed from the two materials' values (contact/contact_param_table.hpp,
// mix_contact: the arithmetic mean).
struct InteractionSpec {
  std::string material_a, material_b;
  ContactParams contact;
};

struct GroupSpec {
  std::string name;
  std::string material;
  bool lock_rotation = false;
  bool lock_x = false, lock_y = false;
  std::optional<Vec2> velocity;      // prescribed translation velocity (locks both axes)
  std::optional<double> omega;       // prescribed spin (locks rotation)
  std::optional<Vec2> gravity;       // a body acceleration of this group's own, overrides the scene's
};

struct GrainSpec {
  double x = 0, y = 0, r = 0;
  double vx = 0, vy = 0, theta = 0, omega = 0;
  std::string group;
};

// Where grains come from: an inline list, and/or an HDF5 snapshot (a sample file).
struct GrainSource {
  std::vector<GrainSpec> inline_grains;
  std::string snapshot_file;   // empty: none
  std::string snapshot_group;  // group given to the snapshot's grains
  int snapshot_index = -1;     // -1: the last snapshot
};

enum class WallMotionKind { fixed, translate, rotate, servo };

// One piece of a piecewise-constant translation velocity, valid from t_start on.
struct VelocityPiece {
  double t_start = 0.0;
  Vec2 velocity = Vec2::Zero();
};

struct ServoSpec {
  double target_stress = 0.0;     // [Pa] compressive normal stress the wall should carry
  Vec2 direction = Vec2::Zero();  // unit vector the wall moves along when pushing inwards
  double alpha = 0.5;             // fraction of the force error removed per step (see walls/servo.hpp)
  double max_speed = 0.1;         // [m/s] cap on the wall speed
  double length = 0.0;            // [m] loaded length; 0: from `between`, else the segment length
  std::vector<std::string> between;  // two walls whose separation is the loaded length
};

struct WallSpec {
  std::string name;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();  // segment end points [m]
  ContactParams contact;                    // grain-wall contact parameters
  WallMotionKind motion = WallMotionKind::fixed;
  std::vector<VelocityPiece> velocity;  // translate
  Vec2 pivot = Vec2::Zero();            // rotate: pivot point [m]
  double omega = 0.0;                   // rotate: angular speed [rad/s], counter-clockwise > 0
  ServoSpec servo;                      // servo
};

// A chain of bonded grains made by the builder (the flexible loading chain, thesis 5.5.2):
// n grains of radius r, centres `spacing` apart from `start` along `direction`, each bonded to
// the next. With on_top the chain lies straight and horizontal just above the grains listed
// before it (their highest top + r + lift), from x = x0.
struct ChainSpec {
  std::string group;
  int n = 0;
  double r = 0.0;
  double spacing = 0.0;             // 0: 2 r (touching)
  Vec2 start = Vec2::Zero();
  Vec2 direction = Vec2(1.0, 0.0);  // unit
  bool on_top = false;
  double x0 = 0.0, lift = 0.0;      // on_top only
};

// Bonds between grains (world/bonds.hpp): their law's parameters, pairs of grain indices
// (into the grains in build order: the inline list, the sample file's, then the chains'), and
// chains. Empty: no bond stage.
struct BondsSpec {
  BondParams params;
  std::vector<std::pair<index_t, index_t>> list;
  std::vector<ChainSpec> chains;
  bool present() const { return !list.empty() || !chains.empty(); }
};

// A change applied when a stage starts. The key is the scene-file path, for example
// "materials.sand.mu_s", "walls.plate.omega", "walls.left.servo.target_stress", "gravity",
// read once into its target when the change is made (scene/setting_target.hpp); the scene
// reader checks it against the scene, world/build_world.cpp applies it.
struct SettingChange {
  SettingChange() = default;
  SettingChange(const std::string& key, std::vector<double> values, bool ramp = false);
  const std::string& key() const { return target.key; }
  SettingTarget target;
  std::vector<double> values;  // one number, or two for a vector
  // Gravity only: the value moves linearly from what it is at the stage's start to `values`
  // over the stage's duration (the chain's g_c raised gradually, thesis 5.5.2).
  bool ramp = false;
};

enum class Compare { above, below };

struct EndCondition {
  double duration = 0.0;          // [s] stage length; 0 with a quantity: no time limit
  double max_duration = 0.0;      // [s] with a quantity: give up after this (0: no limit)
  std::string quantity;           // e.g. "kinetic_energy", "walls.plate.angle", "time"
  Compare compare = Compare::below;
  double value = 0.0;
};

struct StageSpec {
  std::string name;
  std::vector<SettingChange> changes;
  EndCondition end;
};

enum class ProbeKind { grain, contact, wall, energy, contacts };

struct ProbeSpec {
  std::string name;        // dataset name under /series/
  ProbeKind kind = ProbeKind::energy;
  std::vector<index_t> grains;  // grain: one index; contact: two indices (grain pair)
  std::string wall;        // wall probe, or a grain-wall contact probe (grains[0] on wall)
  double every = 0.0;      // [s] recording interval; 0: the scene's output.every
};

struct TimeStepSpec {
  double dt = 0.0;         // explicit step [s]; 0: from eps
  double eps = 0.02;       // dt = eps sqrt(m_min / kn) (thesis eq. 2.27)
  bool force = false;      // allow dt above the single-contact critical step
};

struct OutputSpec {
  std::string file = "out.h5";
  double every = 0.0;           // [s] default probe interval (0: every step)
  double snapshot_every = 0.0;  // [s] snapshot interval (0: first and last only)
  double checkpoint_every = 0.0;  // [s] (0: none)
};

struct Scene {
  std::string source_file;  // the TOML file, for messages
  std::string title;
  Vec2 gravity = Vec2::Zero();
  TangentialLawKind tangential = TangentialLawKind::visco_elastic;
  RollingLawKind rolling = RollingLawKind::none;
  RollingLeverKind rolling_lever = RollingLeverKind::harmonic;
  bool clip_normal = true;
  NeighbourKind neighbour = NeighbourKind::automatic;
  double skin = 0.0;        // [m] Verlet skin; 0: 0.1 x the smallest radius
  std::vector<std::pair<index_t, index_t>> listed_contacts;  // neighbour = listed
  std::vector<MaterialSpec> materials;
  std::vector<InteractionSpec> interactions;
  std::vector<GroupSpec> groups;
  GrainSource grains;
  std::vector<WallSpec> walls;
  BondsSpec bonds;
  TimeStepSpec time_step;
  std::vector<StageSpec> stages;
  std::vector<ProbeSpec> probes;
  OutputSpec output;
  double max_overlap_fraction = 0.5;  // stop when an overlap exceeds this fraction of a radius
  // Keys whose value is the scene's own deliberate variation (a study's psi = 0 reading, its
  // halved time step), in the dotted form of scene_patch.hpp ("materials.sand.psi",
  // "model.rolling_lever", "time_step.eps"): a patch installed for every scene (a reading,
  // `audit --set`) leaves them at the scene's value, so a variation stays a variation.
  std::vector<std::string> own_keys;
  // Every key=value pair as read (after --set), for the output file's attributes.
  std::map<std::string, std::string> flat_parameters;
};

}  // namespace dem2d
