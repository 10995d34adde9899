#include "run/checkpoint_checksum.hpp"

#include "core/fnv1a.hpp"
#include "core/types.hpp"

#include <fmt/format.h>

#include <vector>

namespace dem2d {

std::string checkpoint_checksum(const h5::File& f, const std::string& c) {
  std::uint64_t h = fnv1a_basis;
  for (const auto& a : f.attr_names(c)) {
    if (a == "checksum") continue;
    h = fnv1a(h, a.data(), a.size());
    std::vector<double> v;
    try {
      v = f.attr_doubles(c, a);
    } catch (const InputError&) {
      const std::string t = f.attr_string(c, a);
      h = fnv1a(h, t.data(), t.size());
      continue;
    }
    h = fnv1a(h, v.data(), v.size() * sizeof(double));
  }
  for (const auto& d : f.children(c)) {
    h = fnv1a(h, d.data(), d.size());
    const auto v = f.read_doubles(c + "/" + d);
    const std::size_t n = v.size();
    h = fnv1a(h, &n, sizeof n);
    h = fnv1a(h, v.data(), v.size() * sizeof(double));
  }
  return fmt::format("{:016x}", h);
}

}  // namespace dem2d
