// Container partitioning (thesis 2.5.1 b): square cells of side = largest diameter + skin,
// so a grain's candidates lie in its own and the 8 surrounding cells; half of the stencil is
// scanned so each pair is found once. The grid is rebuilt with the pair list; its bounds
// follow the grains, so grains may go anywhere. When the grains spread so far that a dense
// grid of such cells would need more than 4 n + 16 of them and growing the cells would
// make them 8 times as wide or more (many grains fallen far from a pile), the search keeps the
// cell size and lists only the occupied cells, sorted (a sparse
// grid): its cost is n log n whatever the extent. Both find every pair within reach, and the
// list is sorted at the end, so the pairs and the bits are the same either way.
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
  // The last find_pairs used the sparse grid.
  bool sparse() const { return sparse_; }

 private:
  void bin(const Grains& g, double skin);
  void find_pairs_sparse(const Grains& g, double skin, PairList& out);
  double x0_ = 0, y0_ = 0, h_ = 1;
  double h_min_ = 1;  // 2 r_max + skin: the cell side before a dense grid grows it
  bool sparse_ = false;
  struct Occupant {
    long long cy, cx;
    index_t k;
  };
  std::vector<Occupant> occ_;  // the sparse grid: grains sorted by (cy, cx, k)
  long nx_ = 1, ny_ = 1;
  // Grains sorted by cell (counting sort, ascending grain index within a cell): cell c holds
  // slots [start_[c], start_[c + 1]) of id_, with their positions and radii copied alongside,
  // so the candidate tests read contiguous memory instead of chasing a linked list.
  std::vector<index_t> start_, id_, cell_of_;
  std::vector<double> x_, y_, r_;
  std::vector<index_t> fill_;  // bin's scratch; all of these keep their storage (core/reuse.hpp)
};

}  // namespace dem2d
