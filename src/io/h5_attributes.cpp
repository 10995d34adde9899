// h5::File's attributes on a group or dataset: set (replacing one of the same name), test,
// read as a number, an integer, a string or numbers, and list.
#include "io/h5_file.hpp"
#include "io/h5_support.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace dem2d::h5 {

using namespace detail;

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

}  // namespace dem2d::h5
