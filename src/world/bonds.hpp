// The bonds of a world (the flexible chain, thesis 5.5.2): flat arrays aligned with the bond
// list, sorted by the pair key (i < j), so the same input gives the same bits. A bonded pair
// is left out of the ordinary contact law: the neighbour rebuild drops its key from the pair
// list (world/neighbour_update.cpp); with every other grain and wall its grains touch as usual.
// A world without bonds has empty arrays and its step skips the bond stage (world/step.hpp).
#pragma once
#include "contact/bond_params.hpp"
#include "core/types.hpp"
#include <cstdint>
#include <vector>

namespace dem2d {

struct Grains;

struct Bonds {
  BondParams params;
  std::vector<index_t> i, j;       // i < j, sorted by pair key
  std::vector<double> rest;        // d0: the centre distance when the bond was made [m]
  std::vector<double> theta0;      // theta_i - theta_j when the bond was made [rad]
  std::vector<double> ds;          // shear spring history (eq. 3.7) [m]
  // the last bond stage's state and loads (cold: measurements, energy), at its integer step
  std::vector<double> shortening, bend;  // d0 - d, (theta_i - theta_j) - theta0
  std::vector<double> fn, ft, mi;

  std::size_t size() const { return i.size(); }
  bool empty() const { return i.empty(); }
  // Bonds the pairs (a, b) at the grains' present distance and rotations (any order, no
  // repeats, a != b: the caller checks). Keeps them sorted by key.
  void make(const std::vector<std::pair<index_t, index_t>>& pairs, const Grains& g);
  // Pair keys (core pair_key) of the bonds, ascending.
  std::vector<std::uint64_t> keys() const;
};

}  // namespace dem2d
