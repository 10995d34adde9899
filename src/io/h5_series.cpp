// h5::File's appendable time series: a chunked [rows x ncols] table with unlimited rows, its
// rows buffered in memory and written in blocks, and flush().
#include "io/h5_file.hpp"
#include "io/h5_support.hpp"
#include "core/split.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace dem2d::h5 {

using namespace detail;

namespace {

// Rows per chunk: 1024, fewer for wide tables so a chunk fits HDF5's 1 MiB chunk cache.
hsize_t chunk_rows(std::size_t ncols) {
  const std::size_t by_cache = (std::size_t{1} << 20) / (8 * std::max<std::size_t>(ncols, 1));
  return static_cast<hsize_t>(std::clamp<std::size_t>(by_cache, 1, File::kSeriesBlockRows));
}

}  // namespace

void File::series_create(const std::string& path, const std::vector<std::string>& columns) {
  const std::string p = norm(path);
  require_writable_("create series '" + p + "'");
  if (columns.empty()) fail_("series '" + p + "': at least one column is needed");
  std::string joined;
  for (const auto& c : columns) {
    if (c.empty() || c.find(',') != std::string::npos)
      fail_("series '" + p + "': column name '" + c + "' must be non-empty and contain no comma");
    joined += (joined.empty() ? "" : ",") + c;
  }
  prepare_dataset_path_(p);
  const std::size_t ncols = columns.size();
  const hsize_t d[2] = {0, ncols};
  const hsize_t maxd[2] = {H5S_UNLIMITED, ncols};
  const hsize_t chunk[2] = {chunk_rows(ncols), ncols};
  Hid s(H5Screate_simple(2, d, maxd), H5Sclose);
  Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(dcpl.get(), 2, chunk);
  Hid ds(H5Dcreate2(fid_, p.c_str(), H5T_IEEE_F64LE, s.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
         H5Dclose);
  if (!ds.ok()) fail_write_("cannot create series '" + p + "'");
  set_attr(p, "columns", joined);
  SeriesBuf b;
  b.ncols = ncols;
  b.pending.reserve(kSeriesBlockRows * ncols);
  series_[p] = std::move(b);
}

// The buffer of series `p`, set up from the file on first use (e.g. after open_rw).
File::SeriesBuf& File::series_buf_(const std::string& p) {
  auto it = series_.find(p);
  if (it != series_.end()) return it->second;
  DEM2D_OPEN_DATASET(ds, p);
  if (ds_info.cls != H5T_FLOAT || ds_info.dims.size() != 2 || ds_info.maxdims[0] != H5S_UNLIMITED)
    fail_("'" + p + "' is not a series (expected a 2D float dataset with unlimited rows)");
  SeriesBuf b;
  b.ncols = ds_info.dims[1];
  b.rows_on_disk = ds_info.dims[0];
  b.pending.reserve(kSeriesBlockRows * b.ncols);
  return series_.emplace(p, std::move(b)).first->second;
}

void File::write_pending_(const std::string& p, SeriesBuf& b) const {
  if (b.pending.empty()) return;
  const hsize_t rows = b.pending.size() / b.ncols;
  Hid ds(H5Dopen2(fid_, p.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) fail_write_("cannot open series '" + p + "' to write " + std::to_string(rows) + " rows");
  const hsize_t newd[2] = {b.rows_on_disk + rows, b.ncols};
  if (H5Dset_extent(ds.get(), newd) < 0) fail_write_("cannot extend series '" + p + "'");
  Hid fs(H5Dget_space(ds.get()), H5Sclose);
  const hsize_t start[2] = {b.rows_on_disk, 0};
  const hsize_t count[2] = {rows, b.ncols};
  H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  Hid ms(H5Screate_simple(2, count, nullptr), H5Sclose);
  if (H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, b.pending.data()) < 0)
    fail_write_("cannot write " + std::to_string(rows) + " rows to series '" + p + "'");
  b.rows_on_disk += rows;
  b.pending.clear();
}

void File::series_append(const std::string& path, const double* row) {
  // Hot path: a run may append every few steps for millions of steps. Most calls only look
  // the buffer up and copy ncols doubles into it; one call in kSeriesBlockRows writes a block.
  auto it = series_.find(path);
  if (it == series_.end() || read_only_) {  // first append (or a path not in normal form)
    const std::string p = norm(path);
    require_writable_("append to series '" + p + "'");
    series_buf_(p);
    it = series_.find(p);
  }
  if (row == nullptr) fail_("series_append to '" + it->first + "': null row");
  SeriesBuf& b = it->second;
  b.pending.insert(b.pending.end(), row, row + b.ncols);
  if (b.pending.size() >= kSeriesBlockRows * b.ncols) write_pending_(it->first, b);
}

std::size_t File::series_rows(const std::string& path) const {
  const std::string p = norm(path);
  const auto it = series_.find(p);
  if (it != series_.end())
    return it->second.rows_on_disk + it->second.pending.size() / it->second.ncols;
  // Not cached: a read-only handle may watch a series that a writer of this process extends.
  DEM2D_OPEN_DATASET(ds, p);
  if (ds_info.cls != H5T_FLOAT || ds_info.dims.size() != 2 || ds_info.maxdims[0] != H5S_UNLIMITED)
    fail_("'" + p + "' is not a series (expected a 2D float dataset with unlimited rows)");
  return ds_info.dims[0];
}

void File::series_truncate(const std::string& path, std::size_t rows) {
  const std::string p = norm(path);
  require_writable_("truncate series '" + p + "'");
  SeriesBuf& b = series_buf_(p);
  const std::size_t have = b.rows_on_disk + b.pending.size() / b.ncols;
  if (rows > have)
    fail_("cannot keep the first " + std::to_string(rows) + " rows of series '" + p +
          "': it has only " + std::to_string(have));
  if (rows >= b.rows_on_disk) {
    b.pending.resize((rows - b.rows_on_disk) * b.ncols);
    return;
  }
  b.pending.clear();
  Hid ds(H5Dopen2(fid_, p.c_str(), H5P_DEFAULT), H5Dclose);
  const hsize_t newd[2] = {rows, b.ncols};
  if (!ds.ok() || H5Dset_extent(ds.get(), newd) < 0)
    fail_write_("cannot truncate series '" + p + "' to " + std::to_string(rows) + " rows");
  b.rows_on_disk = rows;
}

std::vector<std::string> File::series_columns(const std::string& path) const {
  return split(attr_string(path, "columns"), ',');
}

void File::flush() {
  if (fid_ < 0 || read_only_) return;
  for (auto& [p, b] : series_) write_pending_(p, b);
  if (H5Fflush(fid_, H5F_SCOPE_GLOBAL) < 0) fail_write_("cannot flush");
}

#undef DEM2D_OPEN_DATASET

}  // namespace dem2d::h5
