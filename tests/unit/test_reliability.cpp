// Hostile inputs and kills (docs/running.md): mutated scenes, samples, plot inputs and
// checkpoints end in a clear error, never a signal or a silent success; kill -9 at random
// moments while a run writes checkpoints leaves a file whose resume either gives the bits of
// the uninterrupted run or is refused. The dem2d executable comes from DEM2D_EXE (CMake).
#include "run/checkpoint_checksum.hpp"
#include "io/h5_file.hpp"
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using namespace dem2d;

namespace {

struct Outcome {
  bool timed_out = false;
  bool signalled = false;
  int sig = 0;
  int code = -1;
  std::string text;  // stdout and stderr
};

std::string exe() {
  const char* e = std::getenv("DEM2D_EXE");
  return e ? e : "";
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("dem2d_reliability_{}_{}", name, ::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    std::string e = exe();
    argv.push_back(e.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::setenv("OMP_NUM_THREADS", "1", 1);
    ::execv(e.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits at most timeout_s, then kills the process (a hang is reported, not waited for).
Outcome finish(pid_t pid, const std::string& log, double timeout_s = 60) {
  int st = 0;
  Outcome o;
  const auto t0 = std::chrono::steady_clock::now();
  while (::waitpid(pid, &st, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFSIGNALED(st)) { o.signalled = true; o.sig = WTERMSIG(st); }
  if (WIFEXITED(st)) o.code = WEXITSTATUS(st);
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  o.text = ss.str();
  return o;
}

Outcome run(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string log = (dir / "log.txt").string();
  return finish(spawn(args, log), log);
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// A small pile in a box: enough contacts and walls for every dataset to be non-empty.
std::string pile_scene(const std::string& grains, const std::string& out, double duration, double checkpoint_every,
                       const std::string& extra = "") {
  return fmt::format(R"(title = "reliability pile"
gravity = [0.0, -9.81]
[model]
tangential = "stick_slip"
[time_step]
eps = 0.1
[[materials]]
name = "sand"
density = 2600.0
kn = 1.0e7
ks = 8.0e6
nu_n = 40.0
nu_s = 30.0
mu_s = 0.5
mu_k = 0.4
[[groups]]
name = "sand"
material = "sand"
[grains]
{}
[[walls]]
name = "floor"
a = [-0.001, 0.0]
b = [0.031, 0.0]
material = "sand"
[[walls]]
name = "left"
a = [0.0, -0.001]
b = [0.0, 0.05]
material = "sand"
[[walls]]
name = "right"
a = [0.03, 0.05]
b = [0.03, -0.001]
material = "sand"
[[stages]]
name = "fall"
duration = {}
[[probes]]
name = "energy"
kind = "energy"
[output]
file = "{}"
every = 1.0e-4
snapshot_every = 2.0e-3
checkpoint_every = {}
{}
)",
                     grains, duration, out, checkpoint_every, extra);
}

std::string grid_grains(int nx, int ny) {
  std::string s = "list = [";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s += fmt::format("[{:.6f}, {:.6f}, {:.6f}], ", 0.0015 + 0.0025 * i + 0.0002 * (j % 2), 0.0012 + 0.0023 * j,
                       0.001 - 0.0001 * ((i * 7 + j * 3) % 3));
  s += "]";
  return s;
}

// A sample file as read by grains.file: one snapshot with x, y, r, vx, vy, omega, theta.
void write_sample(const fs::path& p, const std::vector<std::pair<std::string, std::vector<double>>>& data) {
  auto f = h5::File::create(p.string());
  f.ensure_group("/snapshots/000000");
  for (const auto& [name, v] : data) f.write("/snapshots/000000/" + name, v);
}

std::vector<std::pair<std::string, std::vector<double>>> good_sample(int n) {
  std::vector<double> x, y, r, z(std::size_t(n), 0.0);
  for (int k = 0; k < n; ++k) {
    x.push_back(0.0015 + 0.0025 * (k % 10));
    y.push_back(0.0012 + 0.0023 * (k / 10));
    r.push_back(0.001);
  }
  return {{"x", x}, {"y", y}, {"r", r}, {"vx", z}, {"vy", z}, {"omega", z}, {"theta", z}};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}


// A mutated checkpoint is signed again with the engine's own checksum (run/checkpoint_checksum.hpp),
// so that the checks behind the checksum are reached; an unmutated re-signed checkpoint must
// resume (the control).
void sign_checkpoint(h5::File& f, const std::string& c) { f.set_attr(c, "checksum", checkpoint_checksum(f, c)); }

}  // namespace

BOOST_AUTO_TEST_SUITE(reliability)

BOOST_AUTO_TEST_CASE(mutated_samples_are_refused_with_the_dataset_named) {
  if (exe().empty()) return;
  const fs::path d = scratch("sample");
  const std::string sample = (d / "sample.h5").string();
  write_text(d / "scene.toml", pile_scene("file = \"" + sample + "\"", (d / "out.h5").string(), 2e-4, 0.0));
  write_sample(sample, good_sample(40));
  Outcome base = run({"run", (d / "scene.toml").string(), "--quiet", "--overwrite"}, d);
  BOOST_REQUIRE_MESSAGE(base.code == 0, base.text);
  int trials = 0;
  for (const char* name : {"x", "y", "r", "vx", "vy", "omega", "theta"}) {
    for (int kind = 0; kind < 4; ++kind) {
      auto data = good_sample(40);
      for (auto& [n, v] : data) {
        if (n != name) continue;
        if (kind == 0) v.pop_back();                          // one short
        if (kind == 1) v.push_back(0.001);                    // one long
        if (kind == 2) v.resize(v.size() / 2);                // half
        if (kind == 3) v[7] = std::nan("");                   // NaN
      }
      write_sample(sample, data);
      const Outcome o = run({"run", (d / "scene.toml").string(), "--quiet", "--overwrite"}, d);
      ++trials;
      BOOST_TEST(!o.signalled, name << " mutation " << kind << ": signal " << o.sig);
      BOOST_TEST(o.code == 2, name << " mutation " << kind << ": exit " << o.code << ": " << o.text);
      const std::string want = kind == 3 ? "NaN" : "/snapshots/000000/" + std::string(name);
      BOOST_TEST(o.text.find(want) != std::string::npos, name << " mutation " << kind << ": " << o.text);
    }
  }
  BOOST_TEST(trials == 28);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(plot_refuses_contact_arrays_of_different_lengths) {
  if (exe().empty()) return;
  const fs::path d = scratch("plot");
  const std::string file = (d / "snap.h5").string();
  for (const char* name : {"j", "fn", "ft", "nx", "ny", "px", "py"}) {
    {
      auto f = h5::File::create(file);
      const std::string s = "/snapshots/000000";
      const auto g = good_sample(40);
      for (const auto& [n, v] : g) f.write(s + "/" + n, v);
      std::vector<std::int32_t> ci(30, 1), cj(30, 2);
      std::vector<double> v(30, 0.5);
      f.write(s + "/contacts/i", ci);
      if (std::string(name) == "j") cj.resize(3); 
      f.write(s + "/contacts/j", cj);
      for (const char* c : {"fn", "ft", "nx", "ny", "px", "py"})
        f.write(s + "/contacts/" + c, std::string(c) == name ? std::vector<double>(2, 0.5) : v);
    }
    const Outcome o = run({"plot", file, "--what", "chains", "--out", (d / "c.png").string()}, d);
    BOOST_TEST(!o.signalled, "contacts/" << name << ": signal " << o.sig);
    BOOST_TEST(o.code == 2, "contacts/" << name << ": exit " << o.code);
    BOOST_TEST(o.text.find(std::string("contacts/") + name) != std::string::npos, o.text);
  }
  fs::remove_all(d);
}

// Mutated scenes: numbers replaced by values that must be refused (non-finite, or making a
// step count overflow) and by others that may run or be refused. Never a signal; never exit
// 0 where an error is due.
BOOST_AUTO_TEST_CASE(mutated_scenes_end_in_an_error_or_a_run_never_a_signal) {
  if (exe().empty()) return;
  const fs::path d = scratch("scenes");
  const std::string base = pile_scene(grid_grains(4, 2), (d / "out.h5").string(), 2e-4, 0.0);
  std::vector<std::size_t> number_at;  // offsets of numbers after '=' or in lists
  for (std::size_t k = 0; k + 1 < base.size(); ++k)
    if ((std::isdigit((unsigned char)base[k]) || base[k] == '-') && k > 0 &&
        (base[k - 1] == ' ' || base[k - 1] == '['))
      number_at.push_back(k);
  BOOST_REQUIRE(number_at.size() > 20);
  std::mt19937 rng(12345);
  const std::vector<std::pair<std::string, bool>> values = {  // value, must be refused
      {"nan", true}, {"inf", true}, {"-inf", true}, {"1e300", false}, {"-1", false},
      {"0", false},  {"1e-300", false}, {"-0.0", false}, {"3", false}};
  int refused = 0, ran = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 150; ++trial) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(25)) break;
    const std::size_t at = number_at[rng() % number_at.size()];
    std::size_t end = at + 1;
    while (end < base.size() && (std::isalnum((unsigned char)base[end]) || base[end] == '.' || base[end] == '-' ||
                                 base[end] == '+'))
      ++end;
    const auto& [v, must_refuse] = values[rng() % values.size()];
    const std::string scene = base.substr(0, at) + v + base.substr(end);
    write_text(d / "scene.toml", scene);
    const Outcome o = run({"run", (d / "scene.toml").string(), "--quiet", "--overwrite"}, d);
    const std::string where = fmt::format("'{}' at offset {} ({}): exit {}: {}", v, at,
                                          base.substr(at > 30 ? at - 30 : 0, 40), o.code, o.text.substr(0, 300));
    BOOST_TEST(!o.timed_out, "no end within 60 s with " << where);
    BOOST_TEST((o.timed_out || !o.signalled), "signal " << o.sig << " with " << where);
    BOOST_TEST((o.code == 0 || o.code == 2 || o.code == 3), where);
    if (must_refuse) BOOST_TEST(o.code == 2, where);
    (o.code == 0 ? ran : refused)++;
  }
  BOOST_TEST(refused > 0);
  BOOST_TEST(ran > 0);
  // the silent-wrong-result probes of the interval limits, each due an error naming the key
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"stages.fall.duration", "1e300"}, {"output.every", "1e300"}, {"output.snapshot_every", "1e300"},
           {"output.checkpoint_every", "1e300"}, {"materials.sand.kn", "1e300"}}) {
    write_text(d / "scene.toml", base);
    const Outcome o = run({"run", (d / "scene.toml").string(), "--quiet", "--overwrite", "--set", key + "=" + value}, d);
    BOOST_TEST(o.code == 2, key << " = " << value << ": exit " << o.code << ": " << o.text);
    BOOST_TEST(o.text.find("2^53") != std::string::npos, key << ": " << o.text);
  }
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(outputs_never_replace_inputs_and_overwrite_is_asked_for) {
  if (exe().empty()) return;
  const fs::path d = scratch("outputs");
  const std::string out = (d / "out.h5").string(), scene = (d / "scene.toml").string();
  write_text(scene, pile_scene(grid_grains(4, 2), out, 2e-4, 0.0));
  const std::string scene_text = pile_scene(grid_grains(4, 2), out, 2e-4, 0.0);
  Outcome o = run({"run", scene, "--quiet", "--out", scene}, d);
  BOOST_TEST(o.code == 2, o.text);
  BOOST_TEST(o.text.find("the scene file") != std::string::npos, o.text);
  {
    std::ifstream in(scene);
    std::stringstream ss;
    ss << in.rdbuf();
    BOOST_TEST(ss.str() == scene_text);  // the scene is as it was
  }
  o = run({"run", scene, "--quiet"}, d);
  BOOST_REQUIRE_MESSAGE(o.code == 0, o.text);
  {
    auto f = h5::File::open_ro(out);
    BOOST_TEST(f.attr_int("/", "complete") == 1);
  }
  const auto size0 = fs::file_size(out);
  o = run({"run", scene, "--quiet"}, d);
  BOOST_TEST(o.code == 2, o.text);
  BOOST_TEST(o.text.find("--overwrite") != std::string::npos, o.text);
  // a rerun that fails leaves the previous result
  o = run({"run", scene, "--quiet", "--overwrite", "--set", "time_step.dt=1e-3", "--set", "time_step.force=true",
           "--set", "stages.fall.duration=0.5"},
          d);
  BOOST_TEST(o.code == 3, o.text);
  BOOST_TEST(fs::file_size(out) == size0);
  {
    auto f = h5::File::open_ro(out);
    BOOST_TEST(f.attr_int("/", "complete") == 1);
  }
  // a completed file is not resumed (and is not changed by the attempt)
  o = run({"run", "--resume", out}, d);
  BOOST_TEST(o.code == 2, o.text);
  BOOST_TEST(o.text.find("complete") != std::string::npos, o.text);
  BOOST_TEST(fs::file_size(out) == size0);
  fs::remove_all(d);
}

// kill -9 at random moments of a run that writes a checkpoint every 40 steps; every resume
// either ends with the bits of the uninterrupted run or is refused with exit 2.
BOOST_AUTO_TEST_CASE(kill_minus_nine_during_checkpoints_never_resumes_wrongly) {
  if (exe().empty()) return;
  const fs::path d = scratch("kill");
  const std::string ref = (d / "ref.h5").string(), trial = (d / "trial.h5").string();
  const double duration = 0.03, every = 1.2e-4;
  write_text(d / "ref.toml", pile_scene(grid_grains(10, 8), ref, duration, every));
  write_text(d / "trial.toml", pile_scene(grid_grains(10, 8), trial, duration, every));
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o = run({"run", (d / "ref.toml").string(), "--quiet"}, d);
  BOOST_REQUIRE_MESSAGE(o.code == 0, o.text);
  const double full_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto last_state = [](const std::string& path) {
    auto f = h5::File::open_ro(path);
    const auto snaps = f.children("/snapshots");
    std::vector<std::vector<double>> v;
    for (const char* k : {"x", "y", "vx", "vy", "omega", "theta"}) v.push_back(f.read_doubles("/snapshots/" + snaps.back() + "/" + k));
    v.push_back(f.read_doubles("/series/energy"));
    v.push_back({double(snaps.size())});
    return v;
  };
  const auto want = last_state(ref);
  std::mt19937 rng(2024);
  int resumed_same = 0, refused = 0, diverged = 0, no_file = 0;
  for (int k = 0; k < 20; ++k) {
    fs::remove(trial); fs::remove(trial + ".partial");
    const std::string log = (d / "trial.log").string();
    const pid_t pid = spawn({"run", (d / "trial.toml").string(), "--quiet", "--overwrite"}, log);
    const int ms = int(full_ms * (0.1 + 0.8 * double(rng() % 1000) / 1000.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    ::kill(pid, SIGKILL);
    finish(pid, log);
    std::string file = fs::exists(trial + ".partial") ? trial + ".partial" : trial;
    if (!fs::exists(file)) { ++no_file; continue; }
    o = run({"run", "--resume", file, "--quiet"}, d);
    BOOST_TEST(!o.signalled, "trial " << k << " resume: signal " << o.sig);
    if (o.code == 2) {  // refused: with a message that names the file and the reason
      BOOST_TEST(o.text.find(file) != std::string::npos, "trial " << k << ": refusal without the file: " << o.text);
      ++refused;
      continue;
    }
    BOOST_TEST(o.code == 0, "trial " << k << ": resume exit " << o.code << ": " << o.text);
    if (o.code != 0) continue;
    BOOST_TEST(fs::exists(trial), "trial " << k << ": the resumed .partial is renamed when it ends");
    const auto got = last_state(trial);
    bool same = got.size() == want.size();
    for (std::size_t q = 0; same && q < got.size(); ++q) same = same_bits(got[q], want[q]);
    if (same) ++resumed_same; else ++diverged;
  }
  BOOST_TEST_MESSAGE(fmt::format("kill -9 trials: {} resumed with the same bits, {} refused, {} before any file, {} "
                                 "diverged",
                                 resumed_same, refused, no_file, diverged));
  BOOST_TEST(diverged == 0);
  BOOST_TEST(resumed_same >= 5);
  fs::remove_all(d);
}


// Direct mutations of a checkpoint group (lengths, NaN and inf, indices, dataset and attribute
// types, a missing dataset), each signed again so that the checks behind the checksum are reached,
// and one left unsigned: every resume is refused with exit 2 and a message naming what is
// wrong, never a signal, never a run. The unmutated, re-signed checkpoint resumes (control).
BOOST_AUTO_TEST_CASE(mutated_checkpoints_are_refused_never_a_signal) {
  if (exe().empty()) return;
  const fs::path d = scratch("ckfuzz");
  const std::string base = (d / "base.h5").string();
  write_text(d / "base.toml", pile_scene(grid_grains(6, 4), base, 0.04, 1e-2));
  Outcome o = run({"run", (d / "base.toml").string(), "--quiet"}, d);
  BOOST_REQUIRE_MESSAGE(o.code == 0, o.text);
  {  // its last checkpoint, as if the run had been killed after writing it
    auto f = h5::File::open_rw(base);
    f.set_attr("/", "complete", 0LL);
  }
  const std::string c = "/checkpoint";
  struct Mutation {
    std::string name, expect;  // expect: a piece of the message
    std::function<void(h5::File&)> apply;
    bool sign = true;
  };
  auto doubles = [&](h5::File& f, const std::string& ds) { return f.read_doubles(c + "/" + ds); };
  auto replace = [&](h5::File& f, const std::string& ds, const std::vector<double>& v) {
    f.remove(c + "/" + ds);
    f.write(c + "/" + ds, v);
  };
  const std::vector<Mutation> mutations = {
      {"control", "", [](h5::File&) {}},
      {"x one value short", "x", [&](h5::File& f) { auto v = doubles(f, "x"); v.pop_back(); replace(f, "x", v); }},
      {"vy one value long", "vy", [&](h5::File& f) { auto v = doubles(f, "vy"); v.push_back(0.0); replace(f, "vy", v); }},
      {"NaN in vx", "vx = nan", [&](h5::File& f) { auto v = doubles(f, "vx"); v[3] = std::nan(""); replace(f, "vx", v); }},
      {"inf in omega", "omega = inf",
       [&](h5::File& f) { auto v = doubles(f, "omega"); v[5] = INFINITY; replace(f, "omega", v); }},
      {"NaN in a spring history", "spring history",
       [&](h5::File& f) {
         auto v = doubles(f, "pair_ds");
         BOOST_REQUIRE(!v.empty());  // the pile has settled into contacts
         v[0] = std::nan("");
         replace(f, "pair_ds", v);
       }},
      {"pair index out of range", "pair_j",
       [&](h5::File& f) {
         auto v = f.read_ints(c + "/pair_j");
         std::vector<std::int32_t> w(v.begin(), v.end());
         BOOST_REQUIRE(!w.empty());
         w[0] = 1000;
         f.remove(c + "/pair_j");
         f.write(c + "/pair_j", w);
       }},
      {"x as integers", "/checkpoint/x' is an integer, expected a float",
       [&](h5::File& f) {  // the right length, the wrong type: read through a conversion it would resume
         const auto v = doubles(f, "x");
         std::vector<std::int64_t> w;
         for (double x : v) w.push_back(std::int64_t(std::lround(x * 100)));
         f.remove(c + "/x");
         f.write(c + "/x", w);
       }},
      {"pair_i as floats", "/checkpoint/pair_i' is a float, expected an integer",
       [&](h5::File& f) { auto v = doubles(f, "pair_i"); replace(f, "pair_i", v); }},
      {"no ay", "ay", [&](h5::File& f) { f.remove(c + "/ay"); }},
      {"step as text", "step", [&](h5::File& f) { f.set_attr(c, "step", std::string("many")); }},
      {"probe_rows too long", "probe_rows", [&](h5::File& f) { f.set_attr(c, "probe_rows", std::vector<double>{1, 2, 3}); }},
      {"negative step", "step", [&](h5::File& f) { f.set_attr(c, "step", -5LL); }},
      {"unsigned change", "checksum", [&](h5::File& f) { auto v = doubles(f, "x"); v[0] += 1e-9; replace(f, "x", v); }, false},
      // two names of the contact parameters swapped, values left: read by name it would resume
      // with kn and ks exchanged; the checksum covers a dataset's attributes
      {"unsigned swap of two column names", "checksum",
       [&](h5::File& f) {
         std::string cols = f.attr_string(c + "/pair_params", "columns");
         const auto a = cols.find("kn"), b = cols.find("ks");
         BOOST_REQUIRE(a != std::string::npos && b != std::string::npos);
         std::swap(cols[a + 1], cols[b + 1]);
         f.set_attr(c + "/pair_params", "columns", cols);
       },
       false},
  };
  for (const auto& m : mutations) {
    const std::string file = (d / "mutated.h5").string();
    fs::copy_file(base, file, fs::copy_options::overwrite_existing);
    {
      auto f = h5::File::open_rw(file);
      if (!f.exists(c)) BOOST_FAIL("the interrupted run has no " << c);
      m.apply(f);
      if (m.sign) sign_checkpoint(f, c);
    }
    o = run({"run", "--resume", file, "--quiet"}, d);
    BOOST_TEST(!o.signalled, m.name << ": signal " << o.sig << "\n" << o.text);
    BOOST_TEST(!o.timed_out, m.name);
    if (m.name == "control") {
      BOOST_TEST(o.code == 0, "control: the re-signed, unmutated checkpoint must resume: " << o.text);
      continue;
    }
    BOOST_TEST(o.code == 2, m.name << ": exit " << o.code << "\n" << o.text);
    BOOST_TEST(o.text.find(m.expect) != std::string::npos, m.name << ": the message does not name '" << m.expect
                                                                  << "': " << o.text);
  }
  fs::remove_all(d);
}

BOOST_AUTO_TEST_SUITE_END()
