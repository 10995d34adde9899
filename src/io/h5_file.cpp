// RAII wrapper over the HDF5 1.10 C API (see h5_file.hpp for the file layout).
//
// Only version-neutral calls are used (no H5Literate/H5Oget_info, whose signatures changed
// in 1.12), so the code also builds against HDF5 1.12 and 1.14.
#include "io/h5_file.hpp"
#include "core/split.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <type_traits>
#include <utility>

#include "core/types.hpp"

namespace dem2d::h5 {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 >= 1.10 has 64-bit hid_t");

namespace {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid(hid_t id, Closer c) : id_(id), close_(c) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer close_;
};

herr_t innermost_cb(unsigned n, const H5E_error2_t* e, void* data) {
  if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(data) = e->desc;
  return 0;
}

// The most specific message on HDF5's error stack (walked from the failing leaf up), then
// the stack is cleared. Empty if the last HDF5 call did not fail.
std::string h5_reason() {
  std::string s;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_cb, &s);
  H5Eclear2(H5E_DEFAULT);
  return s;
}

std::string with_reason(const std::string& msg) {
  const std::string r = h5_reason();
  return r.empty() ? msg : msg + " (HDF5: " + r + ")";
}

// HDF5 prints its error stack to stderr by default; we report through InputError instead.
void silence_hdf5() {
  // No cleanup of the library at exit: after a refused write (disk full) its own close of a
  // file it could not flush crashes the process; every File is closed by its destructor.
  static const bool no_atexit = (H5dont_atexit(), true);
  (void)no_atexit;
  H5open();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// "/a//b/" -> "/a/b"; "" and "/" -> "/"; "a/b" -> "/a/b".
std::string norm(const std::string& p) {
  std::string out = "/";
  for (char c : p) {
    if (c == '/' && out.back() == '/') continue;
    out += c;
  }
  if (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::string parent_of(const std::string& p) {
  const auto k = p.find_last_of('/');
  return k == 0 ? std::string("/") : p.substr(0, k);
}

hid_t make_fapl() {
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  // 1.8 object headers at least: dense attribute storage, so the root group can hold every
  // run parameter (the 1.6 format caps an object's attributes at 64 KiB in total).
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  // No advisory lock: with one, h5dump and h5py cannot open the file while a run writes it.
  H5Pset_file_locking(fapl, false, true);
  return fapl;
}

bool is_numeric_class(H5T_class_t c) { return c == H5T_INTEGER || c == H5T_FLOAT; }

const char* class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER:
      return "an integer";
    case H5T_FLOAT:
      return "a float";
    case H5T_STRING:
      return "a string";
    case H5T_COMPOUND:
      return "a compound";
    case H5T_ENUM:
      return "an enum";
    case H5T_ARRAY:
      return "an array type";
    default:
      return "a non-numeric type";
  }
}

// Rows per chunk: 1024, fewer for wide tables so a chunk fits HDF5's 1 MiB chunk cache.
hsize_t chunk_rows(std::size_t ncols) {
  const std::size_t by_cache = (std::size_t{1} << 20) / (8 * std::max<std::size_t>(ncols, 1));
  return static_cast<hsize_t>(std::clamp<std::size_t>(by_cache, 1, File::kSeriesBlockRows));
}

}  // namespace

// ------------------------------------------------------------------ lifetime

File::File(std::int64_t fid, std::string path, bool read_only)
    : fid_(fid), path_(std::move(path)), read_only_(read_only) {}

File File::create(const std::string& path) {
  silence_hdf5();
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw InputError("cannot create '" + path + "': directory '" + parent.string() +
                     "' does not exist");
  Hid fapl(make_fapl(), H5Pclose);
  const hid_t fid = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (fid < 0) throw InputError(with_reason("cannot create '" + path + "'"));
  return File(fid, path, false);
}

File File::open_(const std::string& path, bool read_only) {
  silence_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError("cannot open '" + path + "': no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    h5_reason();  // clear
    throw InputError("cannot open '" + path + "': not an HDF5 file");
  }
  Hid fapl(make_fapl(), H5Pclose);
  const hid_t fid = H5Fopen(path.c_str(), read_only ? H5F_ACC_RDONLY : H5F_ACC_RDWR, fapl.get());
  if (fid < 0)
    throw InputError(
        with_reason("cannot open '" + path + "' " + (read_only ? "read-only" : "read-write")));
  return File(fid, path, read_only);
}

File File::create_in_memory(const std::string& name) {
  silence_hdf5();
  Hid fapl(make_fapl(), H5Pclose);
  H5Pset_fapl_core(fapl.get(), 1 << 20, 0);  // no backing store: nothing reaches the disk
  const hid_t fid = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (fid < 0) throw InputError(with_reason("cannot create the in-memory file '" + name + "'"));
  return File(fid, name, false);
}

File File::open_rw(const std::string& path) { return open_(path, false); }
File File::open_ro(const std::string& path) { return open_(path, true); }

File::File(File&& o) noexcept
    : fid_(o.fid_),
      path_(std::move(o.path_)),
      read_only_(o.read_only_),
      series_(std::move(o.series_)) {
  o.fid_ = -1;
  o.series_.clear();
}

File& File::operator=(File&& o) noexcept {
  if (this != &o) {
    close_();
    fid_ = o.fid_;
    path_ = std::move(o.path_);
    read_only_ = o.read_only_;
    series_ = std::move(o.series_);
    o.fid_ = -1;
    o.series_.clear();
  }
  return *this;
}

File::~File() { close_(); }

void File::close_() noexcept {
  if (fid_ < 0) return;
  // A destructor cannot throw, but lost rows must not go unnoticed: say so on stderr.
  try {
    if (!read_only_ && !write_failed_)
      for (auto& [p, b] : series_) write_pending_(p, b);
  } catch (const std::exception& e) {
    std::cerr << "dem2d: closing '" << path_ << "': " << e.what() << "\n";
  }
  if (H5Fclose(fid_) < 0)
    std::cerr << "dem2d: " << with_reason("closing '" + path_ + "' failed") << "\n";
  fid_ = -1;
  series_.clear();
}

const std::string& File::path() const { return path_; }

void File::fail_(const std::string& what) const {
  throw InputError(with_reason("'" + path_ + "': " + what));
}

void File::fail_write_(const std::string& what) const {
  write_failed_ = true;
  throw WriteError(with_reason("'" + path_ + "': " + what));
}

void File::require_writable_(const std::string& what) const {
  if (fid_ < 0) throw InputError("h5::File: " + what + " on a closed (moved-from) file");
  if (read_only_) throw InputError("'" + path_ + "' is open read-only: cannot " + what);
}

// ------------------------------------------------------------------ links and groups

bool File::exists(const std::string& path) const {
  const std::string p = norm(path);
  if (p == "/") return true;
  // H5Lexists needs every parent to exist, so test "/a", "/a/b", "/a/b/c" in turn.
  for (std::size_t k = p.find('/', 1);; k = p.find('/', k + 1)) {
    const std::string prefix = k == std::string::npos ? p : p.substr(0, k);
    if (H5Lexists(fid_, prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);  // a parent that is a dataset is an error, not "false"
      return false;
    }
    if (k == std::string::npos) return true;
  }
}

std::int64_t File::open_obj_(const std::string& obj) const {
  const std::string p = norm(obj);
  if (!exists(p)) fail_("no object '" + p + "'");
  const hid_t id = H5Oopen(fid_, p.c_str(), H5P_DEFAULT);
  if (id < 0) fail_("cannot open object '" + p + "'");
  return id;
}

void File::ensure_group(const std::string& path) {
  require_writable_("create group '" + path + "'");
  const std::string p = norm(path);
  if (p == "/") return;
  for (std::size_t k = p.find('/', 1);; k = p.find('/', k + 1)) {
    const std::string prefix = k == std::string::npos ? p : p.substr(0, k);
    if (H5Lexists(fid_, prefix.c_str(), H5P_DEFAULT) > 0) {
      Hid o(H5Oopen(fid_, prefix.c_str(), H5P_DEFAULT), H5Oclose);
      if (!o.ok() || H5Iget_type(o.get()) != H5I_GROUP)
        fail_("cannot create group '" + p + "': '" + prefix + "' exists and is not a group");
    } else {
      Hid g(H5Gcreate2(fid_, prefix.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
      if (!g.ok()) fail_write_("cannot create group '" + prefix + "'");
    }
    if (k == std::string::npos) return;
  }
}

std::vector<std::string> File::children(const std::string& group) const {
  const std::string p = norm(group);
  if (!exists(p)) fail_("no group '" + p + "'");
  Hid g(H5Gopen2(fid_, p.c_str(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail_("'" + p + "' is not a group");
  H5G_info_t info;
  if (H5Gget_info(g.get(), &info) < 0) fail_("cannot list group '" + p + "'");
  std::vector<std::string> names;
  names.reserve(info.nlinks);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n =
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) fail_("cannot list group '" + p + "'");
    std::string name(static_cast<std::size_t>(n) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(n));
    names.push_back(std::move(name));
  }
  std::sort(names.begin(), names.end());
  return names;
}

void File::forget_series_under_(const std::string& p) {
  const std::string prefix = p == "/" ? p : p + "/";
  for (auto it = series_.begin(); it != series_.end();) {
    if (it->first == p || it->first.compare(0, prefix.size(), prefix) == 0)
      it = series_.erase(it);
    else
      ++it;
  }
}

void File::remove(const std::string& path) {
  require_writable_("remove '" + path + "'");
  const std::string p = norm(path);
  if (p == "/") fail_("cannot remove the root group");
  if (!exists(p)) return;
  forget_series_under_(p);  // buffered rows of a removed series have nowhere to go
  if (H5Ldelete(fid_, p.c_str(), H5P_DEFAULT) < 0) fail_write_("cannot remove '" + p + "'");
}

void File::move(const std::string& from, const std::string& to) {
  require_writable_("move '" + from + "'");
  const std::string a = norm(from), b = norm(to);
  if (!exists(a)) fail_("no object '" + a + "' to move");
  if (H5Lmove(fid_, a.c_str(), fid_, b.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    fail_write_("cannot move '" + a + "' to '" + b + "'");
}

// ------------------------------------------------------------------ attributes

namespace {

// Writes one attribute, replacing any of the same name.
void put_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, hid_t space,
              const void* buf, const std::function<void(const std::string&)>& fail) {
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0)
    fail("cannot replace attribute '" + name + "'");
  Hid a(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) fail("cannot create attribute '" + name + "'");
  if (buf != nullptr && H5Awrite(a.get(), mem_type, buf) < 0)
    fail("cannot write attribute '" + name + "'");
}

}  // namespace

void File::set_attr(const std::string& obj, const std::string& name, double v) {
  require_writable_("set attribute '" + name + "'");
  Hid o(open_obj_(obj), H5Oclose);
  Hid s(H5Screate(H5S_SCALAR), H5Sclose);
  put_attr(o.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.get(), &v,
           [&](const std::string& m) { fail_write_(m + " on '" + norm(obj) + "'"); });
}

void File::set_attr(const std::string& obj, const std::string& name, long long v) {
  require_writable_("set attribute '" + name + "'");
  Hid o(open_obj_(obj), H5Oclose);
  Hid s(H5Screate(H5S_SCALAR), H5Sclose);
  put_attr(o.get(), name, H5T_STD_I64LE, H5T_NATIVE_LLONG, s.get(), &v,
           [&](const std::string& m) { fail_write_(m + " on '" + norm(obj) + "'"); });
}

void File::set_attr(const std::string& obj, const std::string& name, const std::string& v) {
  require_writable_("set attribute '" + name + "'");
  Hid o(open_obj_(obj), H5Oclose);
  Hid s(H5Screate(H5S_SCALAR), H5Sclose);
  // Variable-length UTF-8: h5py reads it as str, and the empty string is allowed.
  Hid t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  const char* c = v.c_str();
  put_attr(o.get(), name, t.get(), t.get(), s.get(), &c,
           [&](const std::string& m) { fail_write_(m + " on '" + norm(obj) + "'"); });
}

void File::set_attr(const std::string& obj, const std::string& name, const std::vector<double>& v) {
  require_writable_("set attribute '" + name + "'");
  Hid o(open_obj_(obj), H5Oclose);
  const hsize_t n = v.size();
  Hid s(v.empty() ? H5Screate(H5S_NULL) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  put_attr(o.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.get(),
           v.empty() ? nullptr : v.data(),
           [&](const std::string& m) { fail_write_(m + " on '" + norm(obj) + "'"); });
}

bool File::has_attr(const std::string& obj, const std::string& name) const {
  if (!exists(obj)) return false;
  Hid o(open_obj_(obj), H5Oclose);
  const htri_t r = H5Aexists(o.get(), name.c_str());
  H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

// Reads attribute `name` of `obj` through `fn(attr, file_type, space, class, npoints)`.
template <class Fn>
static auto with_attr(const File& f, hid_t obj, const std::string& objp, const std::string& name,
                      Fn fn) {
  if (H5Aexists(obj, name.c_str()) <= 0)
    throw InputError(
        with_reason("'" + f.path() + "': no attribute '" + name + "' on '" + objp + "'"));
  Hid a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  Hid t(H5Aget_type(a.get()), H5Tclose);
  Hid s(H5Aget_space(a.get()), H5Sclose);
  if (!a.ok() || !t.ok() || !s.ok())
    throw InputError(
        with_reason("'" + f.path() + "': cannot open attribute '" + name + "' on '" + objp + "'"));
  const hssize_t npoints =
      H5Sget_simple_extent_type(s.get()) == H5S_NULL ? 0 : H5Sget_simple_extent_npoints(s.get());
  return fn(a.get(), t.get(), s.get(), H5Tget_class(t.get()), npoints);
}

double File::attr_double(const std::string& obj, const std::string& name) const {
  const std::string p = norm(obj);
  Hid o(open_obj_(p), H5Oclose);
  return with_attr(*this, o.get(), p, name, [&](hid_t a, hid_t, hid_t, H5T_class_t c, hssize_t n) {
    if (!is_numeric_class(c) || n != 1)
      fail_("attribute '" + name + "' on '" + p + "' is " + class_name(c) + " with " +
            std::to_string(n) + " value(s), expected one number");
    double v = 0;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
      fail_("cannot read attribute '" + name + "' on '" + p + "'");
    return v;
  });
}

long long File::attr_int(const std::string& obj, const std::string& name) const {
  const std::string p = norm(obj);
  Hid o(open_obj_(p), H5Oclose);
  return with_attr(*this, o.get(), p, name, [&](hid_t a, hid_t, hid_t, H5T_class_t c, hssize_t n) {
    // A float would be truncated without a word: refuse it.
    if (c != H5T_INTEGER || n != 1)
      fail_("attribute '" + name + "' on '" + p + "' is " + class_name(c) + " with " +
            std::to_string(n) + " value(s), expected one integer");
    long long v = 0;
    if (H5Aread(a, H5T_NATIVE_LLONG, &v) < 0)
      fail_("cannot read attribute '" + name + "' on '" + p + "'");
    return v;
  });
}

std::vector<double> File::attr_doubles(const std::string& obj, const std::string& name) const {
  const std::string p = norm(obj);
  Hid o(open_obj_(p), H5Oclose);
  return with_attr(*this, o.get(), p, name, [&](hid_t a, hid_t, hid_t, H5T_class_t c, hssize_t n) {
    if (!is_numeric_class(c))
      fail_("attribute '" + name + "' on '" + p + "' is " + class_name(c) + ", expected numbers");
    std::vector<double> v(static_cast<std::size_t>(n));
    if (n > 0 && H5Aread(a, H5T_NATIVE_DOUBLE, v.data()) < 0)
      fail_("cannot read attribute '" + name + "' on '" + p + "'");
    return v;
  });
}

std::string File::attr_string(const std::string& obj, const std::string& name) const {
  const std::string p = norm(obj);
  Hid o(open_obj_(p), H5Oclose);
  return with_attr(*this, o.get(), p, name,
                   [&](hid_t a, hid_t ft, hid_t space, H5T_class_t c, hssize_t n) {
                     if (c != H5T_STRING || n != 1)
                       fail_("attribute '" + name + "' on '" + p + "' is " + class_name(c) +
                             " with " + std::to_string(n) + " value(s), expected one string");
                     Hid mt(H5Tcopy(H5T_C_S1), H5Tclose);
                     H5Tset_cset(mt.get(), H5Tget_cset(ft));
                     if (H5Tis_variable_str(ft) > 0) {
                       H5Tset_size(mt.get(), H5T_VARIABLE);
                       char* buf = nullptr;
                       if (H5Aread(a, mt.get(), &buf) < 0)
                         fail_("cannot read attribute '" + name + "' on '" + p + "'");
                       std::string v = buf != nullptr ? buf : "";
                       H5Dvlen_reclaim(mt.get(), space, H5P_DEFAULT, &buf);
                       return v;
                     }
                     // Fixed-length strings (e.g. written by h5py with np.bytes_ or by other
                     // tools).
                     const std::size_t size = H5Tget_size(ft);
                     H5Tset_size(mt.get(), size + 1);
                     H5Tset_strpad(mt.get(), H5T_STR_NULLTERM);
                     std::string v(size + 1, '\0');
                     if (H5Aread(a, mt.get(), v.data()) < 0)
                       fail_("cannot read attribute '" + name + "' on '" + p + "'");
                     v.resize(v.find('\0') == std::string::npos ? size : v.find('\0'));
                     if (H5Tget_strpad(ft) == H5T_STR_SPACEPAD)
                       while (!v.empty() && v.back() == ' ') v.pop_back();
                     return v;
                   });
}

namespace {
herr_t attr_name_cb(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> File::attr_names(const std::string& obj) const {
  Hid o(open_obj_(obj), H5Oclose);
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Aiterate2(o.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, attr_name_cb, &names) < 0)
    fail_("cannot list the attributes of '" + norm(obj) + "'");
  std::sort(names.begin(), names.end());
  return names;
}

// ------------------------------------------------------------------ whole datasets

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

namespace {

struct DatasetInfo {
  H5T_class_t cls;
  std::vector<hsize_t> dims;
  std::vector<hsize_t> maxdims;
  hsize_t npoints() const {
    hsize_t n = 1;
    for (auto d : dims) n *= d;
    return n;
  }
};

bool dataset_info(hid_t ds, DatasetInfo& out) {
  Hid t(H5Dget_type(ds), H5Tclose);
  Hid s(H5Dget_space(ds), H5Sclose);
  if (!t.ok() || !s.ok()) return false;
  out.cls = H5Tget_class(t.get());
  const int rank = H5Sget_simple_extent_ndims(s.get());
  if (rank < 0) return false;
  out.dims.assign(static_cast<std::size_t>(rank), 0);
  out.maxdims.assign(static_cast<std::size_t>(rank), 0);
  if (rank > 0) H5Sget_simple_extent_dims(s.get(), out.dims.data(), out.maxdims.data());
  return true;
}

}  // namespace

void File::flush_series_if_buffered_(const std::string& p) const {
  if (read_only_) return;
  auto it = series_.find(p);
  if (it != series_.end()) write_pending_(p, it->second);
}

// Every function that opens a dataset by path checks it the same way.
#define DEM2D_OPEN_DATASET(var, p)                           \
  if (!exists(p)) fail_("no dataset '" + p + "'");           \
  Hid var(H5Dopen2(fid_, p.c_str(), H5P_DEFAULT), H5Dclose); \
  if (!var.ok()) fail_("'" + p + "' is not a dataset");      \
  DatasetInfo var##_info;                                    \
  if (!dataset_info(var.get(), var##_info)) fail_("cannot inspect dataset '" + p + "'")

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

// ------------------------------------------------------------------ time series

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

// ------------------------------------------------------------------ readers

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
