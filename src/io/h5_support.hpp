// What the sources of h5::File share over the HDF5 C API: an owned identifier, the reason
// HDF5 gives for a failure, object paths in normal form, the file access properties, and the
// type class and extent of a dataset. Private to src/io/.
#pragma once
#include "io/h5_file.hpp"

#include <hdf5.h>

#include <string>
#include <vector>

namespace dem2d::h5::detail {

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

// The most specific message on HDF5's error stack (walked from the failing leaf up), then
// the stack is cleared. Empty if the last HDF5 call did not fail.
std::string h5_reason();

// msg, with HDF5's reason for the last failure appended when it gave one.
std::string with_reason(const std::string& msg);

// HDF5 prints its error stack to stderr by default; we report through InputError instead.
void silence_hdf5();

// "/a//b/" -> "/a/b"; "" and "/" -> "/"; "a/b" -> "/a/b".
std::string norm(const std::string& p);

// The group that holds p (p in normal form); "/" for a child of the root.
std::string parent_of(const std::string& p);

// File access properties: 1.8 object headers at least, no advisory file lock.
hid_t make_fapl();

bool is_numeric_class(H5T_class_t c);
// The type class as a message names it: "an integer", "a float", "a string"...
const char* class_name(H5T_class_t c);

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

// The type class and extent of an open dataset; false if HDF5 cannot tell.
bool dataset_info(hid_t ds, DatasetInfo& out);

}  // namespace dem2d::h5::detail

// Every File function that opens a dataset by path checks it the same way (used inside
// File's members, with dem2d::h5::detail in scope).
#define DEM2D_OPEN_DATASET(var, p)                           \
  if (!exists(p)) fail_("no dataset '" + p + "'");           \
  Hid var(H5Dopen2(fid_, p.c_str(), H5P_DEFAULT), H5Dclose); \
  if (!var.ok()) fail_("'" + p + "' is not a dataset");      \
  DatasetInfo var##_info;                                    \
  if (!dataset_info(var.get(), var##_info)) fail_("cannot inspect dataset '" + p + "'")
