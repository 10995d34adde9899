// Readers over h5::File for tests, reports and input files: a whole series by column, and
// datasets of a required length and of finite values only.
#include "io/h5_file.hpp"
#include "io/h5_support.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace dem2d::h5 {

using namespace detail;

std::vector<double> Series::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    std::string avail;
    for (const auto& c : columns) avail += (avail.empty() ? "" : ", ") + c;
    throw InputError("series has no column '" + name + "' (available: " + avail + ")");
  }
  const auto k = static_cast<std::size_t>(it - columns.begin());
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

Series read_series(const File& f, const std::string& path) {
  Series s;
  s.columns = f.series_columns(path);
  const auto d = f.dims(path);
  if (d.size() != 2 || d[1] != s.columns.size())
    throw InputError("'" + f.path() + "': series '" + path + "' has " +
                     std::to_string(d.size() == 2 ? d[1] : 0) +
                     " columns but its attribute "
                     "'columns' names " +
                     std::to_string(s.columns.size()));
  const auto v = f.read_doubles(path);
  s.rows.resize(d[0]);
  for (std::size_t i = 0; i < d[0]; ++i)
    s.rows[i].assign(v.begin() + static_cast<std::ptrdiff_t>(i * d[1]),
                     v.begin() + static_cast<std::ptrdiff_t>((i + 1) * d[1]));
  return s;
}

namespace {
template <class T>
void require_length(const File& f, const std::string& path, const std::vector<T>& v, std::size_t n,
                    const std::string& per_what) {
  if (v.size() != n)
    throw InputError("'" + f.path() + "': dataset '" + norm(path) + "' has " + std::to_string(v.size()) +
                     " values, expected " + std::to_string(n) + " (" + per_what + ")");
}
}  // namespace

std::vector<double> read_doubles_n(const File& f, const std::string& path, std::size_t n,
                                   const std::string& per_what) {
  auto v = f.read_doubles(path);
  require_length(f, path, v, n, per_what);
  return v;
}

std::vector<std::int64_t> read_ints_n(const File& f, const std::string& path, std::size_t n,
                                      const std::string& per_what) {
  auto v = f.read_ints(path);
  require_length(f, path, v, n, per_what);
  return v;
}

void require_finite(const File& f, const std::string& path, const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw InputError("'" + f.path() + "': dataset '" + norm(path) + "' holds " +
                       (std::isnan(v[k]) ? std::string("NaN") : std::string(v[k] > 0 ? "inf" : "-inf")) +
                       " at index " + std::to_string(k) + "; every value must be a finite number");
}

}  // namespace dem2d::h5
