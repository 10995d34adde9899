#include "run/checkpoint_checksum.hpp"

#include "core/fnv1a.hpp"
#include "core/types.hpp"

#include <fmt/format.h>

#include <vector>

namespace dem2d {

namespace {

// Every attribute of obj but "checksum", by name and value (numbers as doubles, else text).
std::uint64_t hash_attributes(std::uint64_t h, const h5::File& f, const std::string& obj) {
  for (const auto& a : f.attr_names(obj)) {
    if (a == "checksum") continue;
    h = fnv1a(h, a.data(), a.size());
    std::vector<double> v;
    try {
      v = f.attr_doubles(obj, a);
    } catch (const InputError&) {
      const std::string t = f.attr_string(obj, a);
      h = fnv1a(h, t.data(), t.size());
      continue;
    }
    h = fnv1a(h, v.data(), v.size() * sizeof(double));
  }
  return h;
}

}  // namespace

std::string checkpoint_checksum(const h5::File& f, const std::string& c) {
  std::uint64_t h = hash_attributes(fnv1a_basis, f, c);
  for (const auto& d : f.children(c)) {
    h = fnv1a(h, d.data(), d.size());
    // a dataset's attributes too: its "columns" say which value is which (checkpoint_columns)
    h = hash_attributes(h, f, c + "/" + d);
    const auto v = f.read_doubles(c + "/" + d);
    const std::size_t n = v.size();
    h = fnv1a(h, &n, sizeof n);
    h = fnv1a(h, v.data(), v.size() * sizeof(double));
  }
  return fmt::format("{:016x}", h);
}

}  // namespace dem2d
