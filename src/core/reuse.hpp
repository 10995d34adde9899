// Arrays that are rebuilt again and again (the pair arrays and the scratch of a neighbour
// rebuild) keep their storage and grow with headroom, so a rebuild writes into pages the
// process already has. Fresh memory is dear: the first touch of a page is a page fault (on a
// virtual machine several microseconds), and the pair arrays, whose size creeps up from one
// rebuild to the next, would otherwise be re-allocated and touched afresh at each rebuild
// (what it gained is in reports/performance/history.md).
#pragma once
#include <cstddef>
#include <vector>

namespace dem2d {

// v = n copies of value, reserving n + n/8 when n does not fit the storage v has.
template <class T>
inline void assign_reusing(std::vector<T>& v, std::size_t n, const T& value) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.assign(n, value);
}

// v resized to n (new elements value-initialised), the storage grown the same way.
template <class T>
inline void resize_reusing(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.resize(n);
}

// v = [first, last) (the running slots of a counting sort: its offsets but the last), the
// storage grown the same way.
template <class T, class It>
inline void assign_range_reusing(std::vector<T>& v, It first, It last) {
  const std::size_t n = std::size_t(last - first);
  if (n > v.capacity()) v.reserve(n + n / 8);
  v.assign(first, last);
}

}  // namespace dem2d
