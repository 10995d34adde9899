// FNV-1a (Fowler, Noll, Vo), 64 bits: a byte hash that is the same on every machine, for the
// inputs hash of an output file and the checksum of a checkpoint.
#pragma once
#include <cstddef>
#include <cstdint>

namespace dem2d {

inline constexpr std::uint64_t fnv1a_basis = 1469598103934665603ull;

inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  return h;
}

}  // namespace dem2d
