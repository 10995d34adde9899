// Tests of the HDF5 output layer (src/io/h5_file, src/io/xdmf).
//
// Tolerance: none. HDF5 stores IEEE doubles and fixed-width integers without conversion
// when the file type matches the memory type, so every value read back must be bit for bit
// the value written (compared with memcmp, which also covers NaN, -0.0 and infinities).
#include "test_support.hpp"
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/h5_file.hpp"
#include "io/xdmf.hpp"

namespace fs = std::filesystem;
using dem2d::InputError;
namespace h5 = dem2d::h5;

namespace {

using dem2d::test::contains;
using dem2d::test::error_of;
struct TmpDir : dem2d::test::TmpDir {
  TmpDir() : dem2d::test::TmpDir("dem2d_h5_") {}
};


template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }


// The row the series tests append at index i: distinct, non-round values in every column,
// so a lost, duplicated or shifted row cannot go unnoticed.
std::vector<double> row_of(std::size_t i, double salt = 0.0) {
  const double k = static_cast<double>(i);
  return {k * 1e-5, std::sin(0.37 * k) + salt, 1.0 / (k + 3.0)};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(h5_file)

BOOST_AUTO_TEST_CASE(attributes_of_every_type_round_trip) {
  TmpDir tmp;
  const std::string path = tmp.file("attrs.h5");
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> vec = {0.1, -0.0, 1e300, tiny, std::nan("")};
  const std::string utf8 = "d\xc3\xa9pl\xc3\xa9tion \xce\xbc=0.5";  // "déplétion μ=0.5"
  {
    auto f = h5::File::create(path);
    f.set_attr("/", "dt", 2.5e-6);
    f.set_attr("/", "steps", std::numeric_limits<long long>::min());
    f.set_attr("/", "big", std::numeric_limits<long long>::max());
    f.set_attr("/", "commit", std::string("a367b2b"));
    f.set_attr("/", "note", utf8);
    f.set_attr("/", "empty", std::string());
    f.set_attr("/", "vec", vec);
    f.set_attr("/", "none", std::vector<double>{});
    // Overwrite with another type: the new value and type win.
    f.set_attr("/", "replaced", 1.0);
    f.set_attr("/", "replaced", std::string("now a string"));
    // Attributes on a group and on a dataset.
    f.ensure_group("/params/contact");
    f.set_attr("/params/contact", "kn", 1e7);
    f.write("/data/x", std::vector<double>{1, 2});
    f.set_attr("/data/x", "unit", std::string("m"));
  }
  const auto f = h5::File::open_ro(path);  // values must survive close and reopen
  BOOST_TEST(bitwise_equal(f.attr_double("/", "dt"), 2.5e-6));
  BOOST_TEST(f.attr_int("/", "steps") == std::numeric_limits<long long>::min());
  BOOST_TEST(f.attr_int("/", "big") == std::numeric_limits<long long>::max());
  BOOST_TEST(f.attr_string("/", "commit") == "a367b2b");
  BOOST_TEST(f.attr_string("/", "note") == utf8);
  BOOST_TEST(f.attr_string("/", "empty") == "");
  BOOST_TEST(bitwise_equal(f.attr_doubles("/", "vec"), vec));
  BOOST_TEST(f.attr_doubles("/", "none").empty());
  BOOST_TEST(f.attr_string("/", "replaced") == "now a string");
  BOOST_TEST(f.attr_double("/params/contact", "kn") == 1e7);
  BOOST_TEST(f.attr_string("/data/x", "unit") == "m");
  // An integer reads as a double exactly (|v| < 2^53); a double never reads as an integer.
  BOOST_TEST(f.attr_double("/", "steps") == -9223372036854775808.0);
  BOOST_TEST(contains(error_of([&] { f.attr_int("/", "dt"); }), "'dt'"));
  BOOST_TEST(contains(error_of([&] { f.attr_string("/", "dt"); }), "expected one string"));
  BOOST_TEST(contains(error_of([&] { f.attr_double("/", "vec"); }), "5 value(s)"));
  BOOST_TEST(f.has_attr("/", "dt"));
  BOOST_TEST(!f.has_attr("/", "dx"));
  BOOST_TEST(!f.has_attr("/no/such/group", "dt"));
  const std::vector<std::string> names = {"big",  "commit",   "dt",    "empty", "none",
                                          "note", "replaced", "steps", "vec"};
  BOOST_TEST(f.attr_names("/") == names, boost::test_tools::per_element());
  const std::string missing = error_of([&] { f.attr_double("/", "nope"); });
  BOOST_TEST(contains(missing, path));
  BOOST_TEST(contains(missing, "'nope'"));
}

BOOST_AUTO_TEST_CASE(root_holds_many_and_large_attributes) {
  // Every run parameter goes on "/": more than the 64 KiB the 1.6 object-header format
  // allows, so this fails unless dense attribute storage is in use.
  TmpDir tmp;
  const std::string path = tmp.file("many.h5");
  std::vector<double> big(10000);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = 0.5 * static_cast<double>(i) + 0.25;
  {
    auto f = h5::File::create(path);
    for (int i = 0; i < 300; ++i)
      f.set_attr("/", "param_" + std::to_string(1000 + i), 1.0 / (i + 1));
    f.set_attr("/", "profile", big);  // 80 000 bytes in one attribute
  }
  const auto f = h5::File::open_ro(path);
  BOOST_TEST(f.attr_names("/").size() == 301u);
  BOOST_TEST(bitwise_equal(f.attr_double("/", "param_1299"), 1.0 / 300));
  BOOST_TEST(bitwise_equal(f.attr_doubles("/", "profile"), big));
}

BOOST_AUTO_TEST_CASE(arrays_of_every_type_round_trip) {
  TmpDir tmp;
  const std::string path = tmp.file("arrays.h5");
  const std::vector<double> d = {0.1,
                                 -0.0,
                                 std::numeric_limits<double>::infinity(),
                                 std::nan(""),
                                 std::numeric_limits<double>::denorm_min(),
                                 -7.5};
  const std::vector<std::int32_t> i32 = {std::numeric_limits<std::int32_t>::min(), -1, 0, 1,
                                         std::numeric_limits<std::int32_t>::max(), 42};
  const std::vector<std::int64_t> i64 = {std::numeric_limits<std::int64_t>::min(), -1, 0,
                                         std::numeric_limits<std::int64_t>::max()};
  std::vector<std::uint8_t> u8(256);
  for (int i = 0; i < 256; ++i) u8[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  {
    auto f = h5::File::create(path);
    f.write("/a/d", d);
    f.write("/a/d2", d, 3);  // 2 x 3, row-major
    f.write("/a/i32", i32, 2);
    f.write("/a/i64", i64);
    f.write("/b/c/u8", u8, 16);
    f.write("/a/empty", std::vector<double>{});
    f.write("/a/replaced", std::vector<double>{1, 2, 3, 4});
    f.write("/a/replaced", std::vector<std::int32_t>{9, 8});  // replaced: new type and size
    BOOST_TEST(contains(error_of([&] { f.write("/a/bad", d, 4); }), "6 values"));
    BOOST_TEST(contains(error_of([&] { f.write("/a/bad", d, 0); }), "cols"));
  }
  const auto f = h5::File::open_ro(path);
  BOOST_TEST(bitwise_equal(f.read_doubles("/a/d"), d));
  BOOST_TEST(f.dims("/a/d") == std::vector<std::size_t>({6}), boost::test_tools::per_element());
  BOOST_TEST(bitwise_equal(f.read_doubles("/a/d2"), d));
  BOOST_TEST(f.dims("/a/d2") == std::vector<std::size_t>({2, 3}), boost::test_tools::per_element());
  BOOST_TEST(f.dims("/a/i32") == std::vector<std::size_t>({3, 2}),
             boost::test_tools::per_element());
  BOOST_TEST(f.dims("/b/c/u8") == std::vector<std::size_t>({16, 16}),
             boost::test_tools::per_element());
  const auto r32 = f.read_ints("/a/i32");
  BOOST_TEST(bitwise_equal(std::vector<std::int64_t>(i32.begin(), i32.end()), r32));
  BOOST_TEST(bitwise_equal(f.read_ints("/a/i64"), i64));
  const auto r8 = f.read_ints("/b/c/u8");
  BOOST_TEST(bitwise_equal(std::vector<std::int64_t>(u8.begin(), u8.end()), r8));
  // Any integer dataset reads as doubles (exact below 2^53).
  const auto r8d = f.read_doubles("/b/c/u8");
  BOOST_TEST(r8d.size() == 256u);
  BOOST_TEST(r8d[255] == 255.0);
  BOOST_TEST(f.read_doubles("/a/i32")[0] == -2147483648.0);
  BOOST_TEST(f.read_doubles("/a/empty").empty());
  BOOST_TEST(f.dims("/a/empty") == std::vector<std::size_t>({0}), boost::test_tools::per_element());
  BOOST_TEST(bitwise_equal(f.read_ints("/a/replaced"), std::vector<std::int64_t>{9, 8}));
  // Doubles are never silently truncated to integers.
  BOOST_TEST(contains(error_of([&] { f.read_ints("/a/d"); }), "expected integers"));
  const std::string missing = error_of([&] { f.read_doubles("/a/nope"); });
  BOOST_TEST(contains(missing, path));
  BOOST_TEST(contains(missing, "'/a/nope'"));
  // A read-only file refuses writes, naming the file.
  auto ro = h5::File::open_ro(path);
  BOOST_TEST(contains(error_of([&] { ro.write("/x", d); }), "read-only"));
}

BOOST_AUTO_TEST_CASE(series_append_5000_rows_is_buffered_and_exact) {
  TmpDir tmp;
  const std::string path = tmp.file("series.h5");
  const std::size_t n = 5000;
  {
    auto f = h5::File::create(path);
    f.series_create("/series/energy", {"t", "x", "y"});
    BOOST_TEST(f.series_rows("/series/energy") == 0u);
    for (std::size_t i = 0; i < 1500; ++i) f.series_append("/series/energy", row_of(i).data());
    BOOST_TEST(f.series_rows("/series/energy") == 1500u);
    // A second handle sees only what reached HDF5: one block of 1024 rows, the other 476
    // are still in the writer's buffer (appends are not written row by row).
    {
      const auto other = h5::File::open_ro(path);
      BOOST_TEST(
          other.dims("/series/energy") == std::vector<std::size_t>({h5::File::kSeriesBlockRows, 3}),
          boost::test_tools::per_element());
    }
    for (std::size_t i = 1500; i < n; ++i) f.series_append("/series/energy", row_of(i).data());
    BOOST_TEST(f.series_rows("/series/energy") == n);
    BOOST_TEST(f.series_columns("/series/energy") == std::vector<std::string>({"t", "x", "y"}),
               boost::test_tools::per_element());
    // The writer's own reader sees the buffered rows too.
    BOOST_TEST(h5::read_series(f, "/series/energy").rows.size() == n);
    // No flush: closing must write the remaining buffered rows.
  }
  const auto f = h5::File::open_ro(path);
  BOOST_TEST(f.series_rows("/series/energy") == n);
  BOOST_TEST(f.attr_string("/series/energy", "columns") == "t,x,y");
  const auto s = h5::read_series(f, "/series/energy");
  BOOST_REQUIRE(s.rows.size() == n);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < n; ++i) wrong += bitwise_equal(s.rows[i], row_of(i)) ? 0 : 1;
  BOOST_TEST(wrong == 0u);
  const auto x = s.column("x");
  BOOST_TEST(bitwise_equal(x[4321], row_of(4321)[1]));
  const std::string e = error_of([&] { s.column("z"); });
  BOOST_TEST(contains(e, "'z'"));
  BOOST_TEST(contains(e, "t, x, y"));
}

BOOST_AUTO_TEST_CASE(series_truncate_then_append_continues_after_kept_rows) {
  TmpDir tmp;
  const std::string path = tmp.file("resume.h5");
  {
    auto f = h5::File::create(path);
    f.series_create("/series/s", {"t", "x", "y"});
    for (std::size_t i = 0; i < 3000; ++i) f.series_append("/series/s", row_of(i).data());
    f.flush();
    // Truncate below what is on disk, then append.
    f.series_truncate("/series/s", 1200);
    BOOST_TEST(f.series_rows("/series/s") == 1200u);
    for (std::size_t i = 1200; i < 1250; ++i) f.series_append("/series/s", row_of(i, 10.0).data());
    // Truncate inside the buffered rows (1200 on disk + 50 buffered -> keep 1230).
    f.series_truncate("/series/s", 1230);
    BOOST_TEST(f.series_rows("/series/s") == 1230u);
    const std::string e = error_of([&] { f.series_truncate("/series/s", 1231); });
    BOOST_TEST(contains(e, "1231"));
    BOOST_TEST(contains(e, "1230"));
  }
  // --resume: reopen read-write, keep 1220 rows, append 5 more.
  {
    auto f = h5::File::open_rw(path);
    BOOST_TEST(f.series_rows("/series/s") == 1230u);
    f.series_truncate("/series/s", 1220);
    for (std::size_t i = 1220; i < 1225; ++i) f.series_append("/series/s", row_of(i, 20.0).data());
  }
  const auto f = h5::File::open_ro(path);
  const auto s = h5::read_series(f, "/series/s");
  BOOST_REQUIRE(s.rows.size() == 1225u);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < 1225; ++i) {
    const double salt = i < 1200 ? 0.0 : i < 1220 ? 10.0 : 20.0;
    wrong += bitwise_equal(s.rows[i], row_of(i, salt)) ? 0 : 1;
  }
  BOOST_TEST(wrong == 0u);
}

BOOST_AUTO_TEST_CASE(flushed_file_is_readable_while_the_writer_is_open) {
  TmpDir tmp;
  const std::string path = tmp.file("live.h5");
  auto w = h5::File::create(path);
  w.set_attr("/", "dt", 1e-6);
  w.series_create("/series/e", {"t", "x", "y"});
  for (std::size_t i = 0; i < 100; ++i) w.series_append("/series/e", row_of(i).data());
  w.write("/snapshots/000000/x", std::vector<double>{0.5, 1.5});
  w.flush();

  // A second read-only handle in this process.
  {
    const auto r = h5::File::open_ro(path);
    const auto s = h5::read_series(r, "/series/e");
    BOOST_REQUIRE(s.rows.size() == 100u);
    BOOST_TEST(bitwise_equal(s.rows[99], row_of(99)));
  }
  // The bytes on disk alone make a complete file: a copy taken now (as another process
  // would see it) opens and holds every flushed row. HDF5 would share the open file's
  // in-memory state with a handle of this process, so only the copy proves this.
  const std::string copy = tmp.file("live_copy.h5");
  fs::copy_file(path, copy);
  {
    const auto c = h5::File::open_ro(copy);
    BOOST_TEST(c.attr_double("/", "dt") == 1e-6);
    const auto s = h5::read_series(c, "/series/e");
    BOOST_REQUIRE(s.rows.size() == 100u);
    BOOST_TEST(bitwise_equal(s.rows[0], row_of(0)));
    BOOST_TEST(bitwise_equal(s.rows[99], row_of(99)));
    BOOST_TEST(bitwise_equal(c.read_doubles("/snapshots/000000/x"), std::vector<double>{0.5, 1.5}));
  }
  // h5dump and h5py take a shared flock() on open; the writer must not hold an exclusive
  // one, or they are refused with "unable to lock file" for the whole run.
  const int fd = ::open(path.c_str(), O_RDONLY);
  BOOST_REQUIRE(fd >= 0);
  const int lock = ::flock(fd, LOCK_SH | LOCK_NB);
  BOOST_TEST(lock == 0);
  if (lock == 0) ::flock(fd, LOCK_UN);
  ::close(fd);

  // The writer goes on after all that.
  for (std::size_t i = 100; i < 110; ++i) w.series_append("/series/e", row_of(i).data());
  BOOST_TEST(w.series_rows("/series/e") == 110u);
}

BOOST_AUTO_TEST_CASE(children_exists_and_remove) {
  TmpDir tmp;
  auto f = h5::File::create(tmp.file("tree.h5"));
  BOOST_TEST(f.exists("/"));
  f.ensure_group("/a/b/c");
  f.ensure_group("/a/b/c");  // idempotent
  f.write("/a/b/d", std::vector<double>{1.0});
  f.write("/a/b/A", std::vector<double>{2.0});
  BOOST_TEST(f.exists("/a/b/c"));
  BOOST_TEST(f.exists("a/b/d"));      // leading '/' optional
  BOOST_TEST(!f.exists("/a/x/y"));    // parent missing
  BOOST_TEST(!f.exists("/a/b/d/e"));  // parent is a dataset
  BOOST_TEST(f.children("/a/b") == std::vector<std::string>({"A", "c", "d"}),
             boost::test_tools::per_element());
  BOOST_TEST(f.children("/") == std::vector<std::string>({"a"}), boost::test_tools::per_element());
  BOOST_TEST(f.children("/a/b/c").empty());
  BOOST_TEST(contains(error_of([&] { f.children("/zz"); }), "'/zz'"));
  BOOST_TEST(contains(error_of([&] { f.ensure_group("/a/b/d/e"); }), "not a group"));

  // Replacing a checkpoint: remove the group, write it anew.
  f.write("/checkpoint/x", std::vector<double>{1, 2, 3});
  f.set_attr("/checkpoint", "step", 100LL);
  f.remove("/checkpoint");
  BOOST_TEST(!f.exists("/checkpoint"));
  BOOST_TEST(!f.exists("/checkpoint/x"));
  f.write("/checkpoint/x", std::vector<double>{4, 5});
  BOOST_TEST(bitwise_equal(f.read_doubles("/checkpoint/x"), std::vector<double>{4, 5}));
  BOOST_TEST(!f.has_attr("/checkpoint", "step"));
  f.remove("/checkpoint/never_there");  // no-op
  f.remove("/a/b");
  BOOST_TEST(!f.exists("/a/b/c"));
  BOOST_TEST(f.children("/a").empty());

  // A removed series drops its buffered rows; a new one at that path starts empty.
  f.series_create("/series/s", {"t"});
  const double one = 1.0;
  f.series_append("/series/s", &one);
  f.remove("/series/s");
  f.series_create("/series/s", {"t", "u"});
  BOOST_TEST(f.series_rows("/series/s") == 0u);
  f.flush();
  BOOST_TEST(f.dims("/series/s") == std::vector<std::size_t>({0, 2}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(missing_or_bad_files_give_input_errors_naming_the_path) {
  TmpDir tmp;
  const std::string missing = tmp.file("nope.h5");
  BOOST_TEST(error_of([&] { h5::File::open_ro(missing); }) ==
             "cannot open '" + missing + "': no such file");
  BOOST_TEST(contains(error_of([&] { h5::File::open_rw(missing); }), missing));
  const std::string no_dir = tmp.file("no_dir/run.h5");
  BOOST_TEST(contains(error_of([&] { h5::File::create(no_dir); }), no_dir));
  const std::string text = tmp.file("text.h5");
  std::ofstream(text) << "not hdf5\n";
  const std::string e = error_of([&] { h5::File::open_ro(text); });
  BOOST_TEST(contains(e, text));
  BOOST_TEST(contains(e, "not an HDF5 file"));
  // The same file cannot be truncated while it is open in this process.
  const std::string live = tmp.file("live.h5");
  auto f = h5::File::create(live);
  BOOST_TEST(contains(error_of([&] { h5::File::create(live); }), live));
}

BOOST_AUTO_TEST_CASE(moved_file_closes_once_and_keeps_buffers) {
  TmpDir tmp;
  const std::string path = tmp.file("moved.h5");
  {
    auto a = h5::File::create(path);
    a.series_create("/series/s", {"t", "x", "y"});
    for (std::size_t i = 0; i < 7; ++i) a.series_append("/series/s", row_of(i).data());
    h5::File b = std::move(a);  // the 7 buffered rows move with it
    for (std::size_t i = 7; i < 9; ++i) b.series_append("/series/s", row_of(i).data());
    auto c = h5::File::create(tmp.file("other.h5"));
    c = std::move(b);  // closes other.h5, takes over moved.h5
    BOOST_TEST(c.path() == path);
  }
  const auto f = h5::File::open_ro(path);
  const auto s = h5::read_series(f, "/series/s");
  BOOST_REQUIRE(s.rows.size() == 9u);
  BOOST_TEST(bitwise_equal(s.rows[8], row_of(8)));
  BOOST_TEST(fs::exists(tmp.file("other.h5")));
}

BOOST_AUTO_TEST_CASE(write_xdmf_names_every_dataset_in_well_formed_xml) {
  TmpDir tmp;
  const std::string h5_path = tmp.file("run.h5");
  const std::string xdmf_path = tmp.file("run.xdmf");
  const std::vector<std::string> fields = {"x",  "y",     "r",     "vx",
                                           "vy", "omega", "theta", "rot_accum"};
  {
    auto f = h5::File::create(h5_path);
    for (const char* g : {"/snapshots/000000", "/snapshots/000003"})
      for (const auto& name : fields)
        f.write(std::string(g) + "/" + name, std::vector<double>{0.1, 0.2, 0.3});
    f.write("/snapshots/000003/fn_sum", std::vector<double>{1, 2, 3});
    f.write("/snapshots/000005/x", std::vector<double>{1, 2});
  }
  h5::write_xdmf(h5_path, xdmf_path,
                 {{"/snapshots/000000", 0.0, 3}, {"/snapshots/000003", 0.125, 3}});
  std::ifstream in(xdmf_path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();

  // Well-formed: every element closes in order (a small stack parser; no DTD, no CDATA).
  std::vector<std::string> stack;
  std::size_t elements = 0;
  bool ok = xml.rfind("<?xml", 0) == 0;
  for (std::size_t p = xml.find('<'); ok && p != std::string::npos; p = xml.find('<', p + 1)) {
    const std::size_t q = xml.find('>', p);
    if (q == std::string::npos) {
      ok = false;
      break;
    }
    const std::string tag = xml.substr(p + 1, q - p - 1);
    if (tag[0] == '?') continue;
    const std::string name =
        tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" /\n", 1) - (tag[0] == '/' ? 1 : 0));
    if (tag[0] == '/') {
      ok = !stack.empty() && stack.back() == name;
      if (ok) stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(name);
      ++elements;
    } else {
      ++elements;
    }
  }
  BOOST_TEST(ok);
  BOOST_TEST(stack.empty());
  BOOST_TEST(elements > 20u);
  BOOST_TEST(contains(xml, "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">"));
  BOOST_TEST(contains(xml, "CollectionType=\"Temporal\""));
  BOOST_TEST(contains(xml, "<Time Value=\"0.125\"/>"));
  BOOST_TEST(contains(xml, "TopologyType=\"Polyvertex\" NumberOfElements=\"3\""));
  for (const char* g : {"/snapshots/000000", "/snapshots/000003"})
    for (const auto& name : fields)  // basename only, so the pair can be moved together
      BOOST_TEST(contains(xml, ">run.h5:" + std::string(g) + "/" + name + "</DataItem>"),
                 g << "/" << name);
  BOOST_TEST(contains(xml, ">run.h5:/snapshots/000003/fn_sum<"));
  BOOST_TEST(!contains(xml, "000000/fn_sum"));
  BOOST_TEST(!contains(xml, tmp.dir.string()));
  for (const char* attr : {"radius", "velocity", "omega", "rot_accum", "fn_sum"})
    BOOST_TEST(contains(xml, "<Attribute Name=\"" + std::string(attr) + "\""), attr);

  // A snapshot missing a field, or of the wrong size, is refused with its name.
  const std::string e1 = error_of([&] {
    h5::write_xdmf(h5_path, xdmf_path, {{"/snapshots/000005", 1.0, 2}});
  });
  BOOST_TEST(contains(e1, "'y'"));
  BOOST_TEST(contains(e1, "/snapshots/000005"));
  const std::string e2 = error_of([&] {
    h5::write_xdmf(h5_path, xdmf_path, {{"/snapshots/000000", 0.0, 4}});
  });
  BOOST_TEST(contains(e2, "/snapshots/000000/x"));
  BOOST_TEST(contains(e2, "expected 4"));
}

BOOST_AUTO_TEST_SUITE_END()
