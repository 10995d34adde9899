// Candidate pairs found by a neighbour search, sorted by (i, j) with i < j, so that every
// search strategy gives the same list in the same order and the forces come out bit for bit
// the same (all pairs and the grid must agree exactly: docs/architecture.md, Determinism).
#pragma once
#include "core/reuse.hpp"
#include "core/types.hpp"
#include <algorithm>
#include <cstdint>
#include <vector>

namespace dem2d {

inline std::uint64_t pair_key(index_t i, index_t j) {
  return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j);
}

struct PairList {
  std::vector<index_t> i, j;
  std::size_t size() const { return i.size(); }
  void clear() { i.clear(); j.clear(); }
  void push(index_t a, index_t b) { i.push_back(a); j.push_back(b); }
  // Sorts by key; the candidate order of a search never reaches the forces. A counting sort
  // by i, then an insertion sort of each grain's few j: the same order as sorting the 64-bit
  // keys (the pairs are distinct), at a fraction of the cost.
  void sort() {
    const std::size_t np = size();
    if (np == 0) return;
    index_t top = 0;
    for (std::size_t p = 0; p < np; ++p) top = std::max(top, i[p]);
    const std::size_t rows = std::size_t(top) + 1;
    std::vector<std::uint32_t>& start = start_;
    std::vector<std::uint32_t>& fill = fill_;
    std::vector<index_t>& sj = sj_;
    assign_reusing(start, rows + 1, std::uint32_t{0});
    for (std::size_t p = 0; p < np; ++p) ++start[std::size_t(i[p]) + 1];
    for (std::size_t a = 0; a < rows; ++a) start[a + 1] += start[a];
    assign_range_reusing(fill, start.begin(), start.end() - 1);
    resize_reusing(sj, np);
    for (std::size_t p = 0; p < np; ++p) sj[fill[i[p]]++] = j[p];
    for (std::size_t a = 0; a < rows; ++a)
      for (std::uint32_t s = start[a]; s < start[a + 1]; ++s) {
        const index_t v = sj[s];
        std::uint32_t t = s;
        for (; t > start[a] && sj[t - 1] > v; --t) sj[t] = sj[t - 1];
        sj[t] = v;
        i[s] = index_t(a);
      }
    j.swap(sj);  // the old j's storage is the next sort's scratch
  }

 private:
  // the sort's scratch, kept between rebuilds (core/reuse.hpp)
  std::vector<std::uint32_t> start_, fill_;
  std::vector<index_t> sj_;
};

// For the deterministic gather: the pairs of each grain in ascending pair order, stored as
// (pair index << 1 | side), side 0 when the grain is i, 1 when it is j (compressed rows).
struct GrainPairIndex {
  std::vector<std::uint32_t> offset;  // n_grains + 1
  std::vector<std::uint32_t> entry;
  // The pairs whose first grain is k: [row[k], row[k + 1]) (the list is sorted by i), and
  // the largest j - i of the list: how far ahead of a pair's first grain its second can be.
  std::vector<std::uint32_t> row;     // n_grains + 1
  index_t reach = 0;
  std::vector<std::uint32_t> fill;    // build's scratch, kept between rebuilds (core/reuse.hpp)

  void build(const PairList& pl, std::size_t n_grains) {
    row.assign(n_grains + 1, 0);
    reach = 0;
    for (std::size_t p = 0; p < pl.size(); ++p) {
      ++row[pl.i[p] + 1];
      reach = std::max(reach, index_t(pl.j[p] - pl.i[p]));
    }
    for (std::size_t g = 0; g < n_grains; ++g) row[g + 1] += row[g];
    offset.assign(n_grains + 1, 0);
    for (std::size_t p = 0; p < pl.size(); ++p) { ++offset[pl.i[p] + 1]; ++offset[pl.j[p] + 1]; }
    for (std::size_t g = 0; g < n_grains; ++g) offset[g + 1] += offset[g];
    resize_reusing(entry, offset[n_grains]);
    assign_range_reusing(fill, offset.begin(), offset.end() - 1);
    for (std::size_t p = 0; p < pl.size(); ++p) {  // ascending p keeps each row sorted
      entry[fill[pl.i[p]]++] = std::uint32_t(p << 1);
      entry[fill[pl.j[p]]++] = std::uint32_t(p << 1 | 1u);
    }
  }
};

}  // namespace dem2d
