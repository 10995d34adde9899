// Container partitioning (thesis 2.5.1 b): square cells of side = largest diameter + skin,
// so a grain's candidates lie in its own and the 8 surrounding cells; half of the stencil is
// scanned so each pair is found once. The grid is rebuilt with the pair list; its bounds
// follow the grains, so grains may go anywhere.
#pragma once
#include "core/grains.hpp"
#include "core/reuse.hpp"
#include "neighbour/pair_list.hpp"
#include <vector>

namespace dem2d {

class CellGrid {
 public:
  void find_pairs(const Grains& g, double skin, PairList& out);
  // Grain order along the grid (cell by cell), used to re-sort grains for locality.
  std::vector<index_t> cell_order(const Grains& g, double skin);
  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }

 private:
  void bin(const Grains& g, double skin);
  double x0_ = 0, y0_ = 0, h_ = 1;
  long nx_ = 1, ny_ = 1;
  // Grains sorted by cell (counting sort, ascending grain index within a cell): cell c holds
  // slots [start_[c], start_[c + 1]) of id_, with their positions and radii copied alongside,
  // so the candidate tests read contiguous memory instead of chasing a linked list.
  std::vector<index_t> start_, id_, cell_of_;
  std::vector<double> x_, y_, r_;
  std::vector<index_t> fill_;  // bin's scratch; all of these keep their storage (core/reuse.hpp)
};

}  // namespace dem2d
