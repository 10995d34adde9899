// The bond stage of a step (world/step.hpp, after the gather): every bond's law
// (contact/bond_spring.hpp) from the packed grains and rotations at the integer step, its
// force and torques added to its two grains in ascending bond order (one thread: a chain has
// a few hundred bonds, and the order fixes the bits). Also the pieces of the rest of the
// engine that know about bonds: dropping bonded pairs from a pair list, their energy.
#pragma once
#include "neighbour/pair_list.hpp"
#include "world/world.hpp"

namespace dem2d {

// Adds the bond loads to w.g.fx, fy, torque. Returns 1 when a bond's state is not finite.
int add_bond_forces(World& w);

// Removes the bonded pairs from a sorted pair list (both lists are sorted by key).
void drop_bonded_pairs(const Bonds& b, PairList& pairs);

// The bonds' stored energy (springs only), from the last bond stage's state.
double bond_elastic_energy(const World& w);

}  // namespace dem2d
