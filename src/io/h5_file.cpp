// h5::File's handle: creating, opening, moving and closing the file, and its links and groups
// (see h5_file.hpp for the file layout; the rest of File is in the other h5_*.cpp files).
//
// Only version-neutral calls are used (no H5Literate/H5Oget_info, whose signatures changed
// in 1.12), so the code also builds against HDF5 1.12 and 1.14.
#include "io/h5_file.hpp"
#include "io/h5_support.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <type_traits>
#include <utility>

namespace dem2d::h5 {

using namespace detail;

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 >= 1.10 has 64-bit hid_t");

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

}  // namespace dem2d::h5
