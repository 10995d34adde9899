// One HDF5 file per run: a small RAII wrapper over the HDF5 C API (1.10).
//
// Layout used by the solver (not enforced here):
//   /series/<name>             appendable [rows x ncols] double tables, attribute "columns"
//   /snapshots/<NNNNNN>/...    per-grain and per-contact 1D datasets
//   /checkpoint/...            state needed by --resume (replaced with remove() + write())
//   attributes on "/"          every parameter, dt, git commit and version
//
// Every failure is turned into dem2d::InputError naming the file, the object inside it and,
// where HDF5 gives one, its innermost reason; HDF5's own error printing is switched off.
//
// Readers elsewhere (h5dump, h5py, ParaView) may open the file while a run goes on: the
// writer takes no file lock, and flush() leaves the file complete and consistent on disk.
// Between flushes a reader can see a half-written state; HDF5's SWMR mode would lift this
// but makes the file unreadable by non-SWMR readers while it is open, so it is not used.
//
// Not thread-safe (the Debian serial HDF5 library is not): use a File from one thread.
#pragma once
#include "core/types.hpp"
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dem2d::h5 {

class File {
 public:
  // Create or truncate. Throws InputError naming the path on failure (e.g. the directory is
  // missing, or the same file is still open in this process).
  static File create(const std::string& path);
  // Existing file, read-write (used for --resume).
  static File open_rw(const std::string& path);
  // Read-only; a missing file gives InputError "cannot open 'path': no such file".
  static File open_ro(const std::string& path);
  // A file in memory only (nothing on disk), e.g. to lay out data for a comparison.
  static File create_in_memory(const std::string& name);

  File(File&&) noexcept;
  File& operator=(File&&) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();  // writes buffered series rows, then closes; a failure here is printed to stderr

  const std::string& path() const;
  bool read_only() const { return read_only_; }

  // --- links and groups. Object paths are absolute ("/a/b"); a missing leading '/' is added.
  bool exists(const std::string& path) const;  // false if any parent is missing
  void ensure_group(const std::string& path);  // creates parents as needed
  std::vector<std::string> children(const std::string& group) const;  // sorted names
  void remove(const std::string& path);  // unlink if it exists; later writes reuse the space
  void move(const std::string& from, const std::string& to);  // rename a link (H5Lmove)

  // --- attributes on a group or dataset ("/" is the root); overwritten if present.
  void set_attr(const std::string& obj, const std::string& name, double v);
  void set_attr(const std::string& obj, const std::string& name, long long v);
  void set_attr(const std::string& obj, const std::string& name, const std::string& v);
  void set_attr(const std::string& obj, const std::string& name, const std::vector<double>& v);
  // A string literal must not silently pick the bool/pointer conversion.
  void set_attr(const std::string& obj, const std::string& name, const char* v) {
    set_attr(obj, name, std::string(v));
  }
  // int would otherwise be ambiguous between double and long long.
  void set_attr(const std::string& obj, const std::string& name, int v) {
    set_attr(obj, name, static_cast<long long>(v));
  }
  bool has_attr(const std::string& obj, const std::string& name) const;
  double attr_double(const std::string& obj, const std::string& name) const;  // any number
  long long attr_int(const std::string& obj, const std::string& name) const;  // integers only
  std::string attr_string(const std::string& obj, const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& obj, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& obj) const;  // sorted

  // --- whole datasets (parents created as needed; replaced if present). cols > 1 makes a
  // 2D row-major dataset [size/cols x cols]; size must be a multiple of cols. Contiguous,
  // uncompressed: snapshots are written once and speed matters more than size.
  void write(const std::string& path, const std::vector<double>& v, std::size_t cols = 1);
  void write(const std::string& path, const std::vector<std::int32_t>& v, std::size_t cols = 1);
  void write(const std::string& path, const std::vector<std::int64_t>& v, std::size_t cols = 1);
  void write(const std::string& path, const std::vector<std::uint8_t>& v, std::size_t cols = 1);
  std::vector<double> read_doubles(const std::string& path) const;     // any numeric type
  std::vector<std::int64_t> read_ints(const std::string& path) const;  // integer types only
  std::vector<std::size_t> dims(const std::string& path) const;
  // The dataset's type class, as a message names it: "an integer", "a float", "a string"...
  std::string type_class(const std::string& path) const;

  // --- appendable time series: 2D double dataset [rows x ncols], unlimited rows, chunked,
  // string attribute "columns" = "t,x,y". Rows are buffered in memory and written in blocks
  // of kSeriesBlockRows, and on flush()/close. Reads of a series through this File (dims,
  // read_doubles, read_series) first write its buffered rows, so they see every row.
  static constexpr std::size_t kSeriesBlockRows = 1024;
  void series_create(const std::string& path, const std::vector<std::string>& columns);
  void series_append(const std::string& path, const double* row);   // ncols values
  std::size_t series_rows(const std::string& path) const;           // includes buffered rows
  void series_truncate(const std::string& path, std::size_t rows);  // keep the first rows
  std::vector<std::string> series_columns(const std::string& path) const;

  // Writes every buffered series row and calls H5Fflush: the file is then readable by
  // h5dump/h5py while the run goes on.
  void flush();

 private:
  struct SeriesBuf {
    std::size_t ncols = 0;
    std::size_t rows_on_disk = 0;
    std::vector<double> pending;  // row-major, pending.size() / ncols rows
  };
  File(std::int64_t fid, std::string path, bool read_only);
  static File open_(const std::string& path, bool read_only);
  void close_() noexcept;
  [[noreturn]] void fail_(const std::string& what) const;
  [[noreturn]] void fail_write_(const std::string& what) const;  // throws WriteError
  std::int64_t open_obj_(const std::string& obj) const;
  void prepare_dataset_path_(const std::string& p);
  void require_writable_(const std::string& what) const;
  SeriesBuf& series_buf_(const std::string& p);
  void write_pending_(const std::string& p, SeriesBuf& b) const;
  void flush_series_if_buffered_(const std::string& p) const;
  void forget_series_under_(const std::string& p);
  template <class T>
  void write_impl_(const std::string& path, const std::vector<T>& v, std::size_t cols,
                   std::int64_t file_type, std::int64_t mem_type);

  std::int64_t fid_ = -1;  // hid_t (int64_t since 1.10), kept out of the header with hdf5.h
  std::string path_;
  bool read_only_ = true;
  mutable bool write_failed_ = false;  // after a refused write, close() writes nothing more
  // Buffers are caches of data that belong in the file, so const readers may write them out.
  mutable std::map<std::string, SeriesBuf> series_;
};

// Convenience reader for tests and reports.
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Throws InputError naming the column and the available ones.
  std::vector<double> column(const std::string& name) const;
};
Series read_series(const File& f, const std::string& path);

// Readers of input files (samples, checkpoints, pictures) check every length before an index
// is used: a dataset whose length differs from the data it goes with is refused with
// InputError "'file': dataset '/p' has 12 values, expected 10 (one per grain)".
std::vector<double> read_doubles_n(const File& f, const std::string& path, std::size_t n,
                                   const std::string& per_what);
std::vector<std::int64_t> read_ints_n(const File& f, const std::string& path, std::size_t n,
                                      const std::string& per_what);
// Refuses a NaN or an infinity, naming the file, the dataset, the first index and the value.
void require_finite(const File& f, const std::string& path, const std::vector<double>& v);

// A write that HDF5 refused (disk full, quota, I/O error): the run cannot go on, but what was
// flushed before stays readable. Distinct from InputError so that `dem2d run` ends as a
// stopped run (exit 3), not as a bad input.
struct WriteError : InputError {
  using InputError::InputError;
};

}  // namespace dem2d::h5
