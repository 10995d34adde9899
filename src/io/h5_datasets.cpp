// h5::File's whole datasets: written at once (1D, or 2D row-major), read back as doubles or
// integers, with their extent and type class.
#include "io/h5_file.hpp"
#include "io/h5_support.hpp"

#include <string>
#include <vector>

namespace dem2d::h5 {

using namespace detail;

// Makes room for a new dataset at `p`: drops what is there (and any series buffer of it),
// and creates the parent groups.
void File::prepare_dataset_path_(const std::string& p) {
  if (p == "/") fail_("cannot write a dataset at the root '/'");
  forget_series_under_(p);
  if (exists(p) && H5Ldelete(fid_, p.c_str(), H5P_DEFAULT) < 0) fail_write_("cannot replace '" + p + "'");
  ensure_group(parent_of(p));
}

template <class T>
void File::write_impl_(const std::string& path, const std::vector<T>& v, std::size_t cols,
                       std::int64_t file_type, std::int64_t mem_type) {
  const std::string p = norm(path);
  require_writable_("write dataset '" + p + "'");
  if (cols == 0) fail_("dataset '" + p + "': cols must be at least 1, got 0");
  if (v.size() % cols != 0)
    fail_("dataset '" + p + "': " + std::to_string(v.size()) + " values do not fill rows of " +
          std::to_string(cols) + " columns");
  prepare_dataset_path_(p);
  const hsize_t d[2] = {static_cast<hsize_t>(v.size() / cols), static_cast<hsize_t>(cols)};
  const hsize_t d1[1] = {static_cast<hsize_t>(v.size())};
  Hid s(cols == 1 ? H5Screate_simple(1, d1, nullptr) : H5Screate_simple(2, d, nullptr), H5Sclose);
  Hid ds(H5Dcreate2(fid_, p.c_str(), file_type, s.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
         H5Dclose);
  if (!ds.ok()) fail_write_("cannot create dataset '" + p + "'");
  if (!v.empty() && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail_write_("cannot write dataset '" + p + "'");
}

void File::write(const std::string& path, const std::vector<double>& v, std::size_t cols) {
  write_impl_(path, v, cols, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}
void File::write(const std::string& path, const std::vector<std::int32_t>& v, std::size_t cols) {
  write_impl_(path, v, cols, H5T_STD_I32LE, H5T_NATIVE_INT32);
}
void File::write(const std::string& path, const std::vector<std::int64_t>& v, std::size_t cols) {
  write_impl_(path, v, cols, H5T_STD_I64LE, H5T_NATIVE_INT64);
}
void File::write(const std::string& path, const std::vector<std::uint8_t>& v, std::size_t cols) {
  write_impl_(path, v, cols, H5T_STD_U8LE, H5T_NATIVE_UINT8);
}

void File::flush_series_if_buffered_(const std::string& p) const {
  if (read_only_) return;
  auto it = series_.find(p);
  if (it != series_.end()) write_pending_(p, it->second);
}

std::vector<double> File::read_doubles(const std::string& path) const {
  const std::string p = norm(path);
  flush_series_if_buffered_(p);
  DEM2D_OPEN_DATASET(ds, p);
  if (!is_numeric_class(ds_info.cls))
    fail_("dataset '" + p + "' is " + class_name(ds_info.cls) + ", expected numbers");
  std::vector<double> v(ds_info.npoints());
  if (!v.empty() &&
      H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail_("cannot read dataset '" + p + "'");
  return v;
}

std::vector<std::int64_t> File::read_ints(const std::string& path) const {
  const std::string p = norm(path);
  flush_series_if_buffered_(p);
  DEM2D_OPEN_DATASET(ds, p);
  if (ds_info.cls != H5T_INTEGER)
    fail_("dataset '" + p + "' is " + class_name(ds_info.cls) + ", expected integers");
  std::vector<std::int64_t> v(ds_info.npoints());
  if (!v.empty() &&
      H5Dread(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail_("cannot read dataset '" + p + "'");
  return v;
}

std::vector<std::size_t> File::dims(const std::string& path) const {
  const std::string p = norm(path);
  flush_series_if_buffered_(p);
  DEM2D_OPEN_DATASET(ds, p);
  return std::vector<std::size_t>(ds_info.dims.begin(), ds_info.dims.end());
}

std::string File::type_class(const std::string& path) const {
  const std::string p = norm(path);
  flush_series_if_buffered_(p);
  DEM2D_OPEN_DATASET(ds, p);
  return class_name(ds_info.cls);
}

#undef DEM2D_OPEN_DATASET

}  // namespace dem2d::h5
