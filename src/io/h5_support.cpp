// The HDF5 C API plumbing shared by h5::File's sources (h5_support.hpp).
#include "io/h5_support.hpp"

#include <algorithm>

namespace dem2d::h5::detail {

namespace {

herr_t innermost_cb(unsigned n, const H5E_error2_t* e, void* data) {
  if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(data) = e->desc;
  return 0;
}

}  // namespace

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

void silence_hdf5() {
  // No cleanup of the library at exit: after a refused write (disk full) its own close of a
  // file it could not flush crashes the process; every File is closed by its destructor.
  static const bool no_atexit = (H5dont_atexit(), true);
  (void)no_atexit;
  H5open();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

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

}  // namespace dem2d::h5::detail
