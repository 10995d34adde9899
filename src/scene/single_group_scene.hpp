// A scene built in code rather than read from TOML: one material, one group "grains", no
// gravity, the grains given as arrays. The preparation (sample/isotropic_compression) and the
// studies (validation/biaxial) start from it and add their walls and stages.
#pragma once
#include "contact/contact_params.hpp"
#include "core/grains.hpp"
#include "scene/scene.hpp"

#include <string>

namespace dem2d {

struct SingleGroupSpec {
  std::string source;    // what made it, for messages ("(biaxial s3_100kPa)")
  std::string title;
  std::string material;  // material name
  double density = 0;    // [kg/m^3]
  ContactParams contact;
  TangentialLawKind tangential = TangentialLawKind::visco_elastic;
  RollingLawKind rolling = RollingLawKind::none;
  RollingLeverKind rolling_lever = RollingLeverKind::harmonic;
};

// The scene of spec with the grains of g (positions, radii, velocities, angles), all in the
// group "grains"; clipped normal force, g = 0 (both studies run without gravity).
Scene single_group_scene(const SingleGroupSpec& spec, const Grains& g);

}  // namespace dem2d
