// Arrays that are rebuilt again and again (the pair arrays and the scratch of a neighbour
// rebuild) keep their storage and grow with headroom, so a rebuild writes into pages the
// process already has. Fresh memory is dear here: on the machine this was written on (a VM,
// 2026-12-14) the first touch of a page cost 11.3-11.6 us (64 MB mapped and touched page by
// page: 185-190 ms; writing the same 64 MB again: 3 ms), and a rebuild at N 72000 spent
// 15 ms of its 25-38 ms re-allocating the pair arrays, whose size creeps up from one rebuild
// to the next, and touching them for the first time.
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
