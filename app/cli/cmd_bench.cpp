// dem2d bench [--n N] [--steps S] [--threads T] [--model plain|thesis] [--from FILE] [--json]
// Times the step on the peers' benchmark pile (../shared/peers) and prints ns per
// particle-step. A benchmark, not a test: it prints figures and asserts nothing.
#include "bench/bench_pile.hpp"
#include "cli/commands.hpp"
#include "world/build_world.hpp"
#include "world/model_dispatch.hpp"
#include "world/step.hpp"
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <sys/resource.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

namespace dem2d::cli {

namespace {
// FNV-1a over the bytes of the grain state: equal hashes mean equal bits, so a change of the
// step can be checked for bit identity against an older binary (`--json`, "state_hash").
std::uint64_t state_hash(const World& w) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&w.g.x, &w.g.y, &w.g.vx, &w.g.vy, &w.g.omega, &w.g.fx, &w.g.fy, &w.g.torque}) {
    const auto* b = reinterpret_cast<const unsigned char*>(v->data());
    for (std::size_t k = 0; k < v->size() * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  return h;
}

struct BenchArgs {
  int n = 4500;
  long long steps = 2000;
  long long settle = 0;
  int threads = 1;
  std::string model = "plain";
  std::string from;
  std::string mass = "auto";
  bool json = false;
  std::string order = "grid";
};
}  // namespace

void add_bench(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* sub = app.add_subcommand("bench", "time the step on the peers' benchmark pile (ns per particle-step)");
  sub->add_option("--n", a->n, "grains (when no --from file is given)");
  sub->add_option("--steps", a->steps, "timed steps");
  sub->add_option("--settle", a->settle, "untimed steps before timing (default: 0 with --from, 20000 otherwise)");
  sub->add_option("--threads", a->threads, "OpenMP threads");
  sub->add_option("--model", a->model, "plain (spring-dashpot + capped tangential spring) | thesis (stick-slip + shifted-normal rolling)")
      ->check(CLI::IsMember({"plain", "thesis"}));
  sub->add_option("--from", a->from, "LAMMPS data file of the peer's prepared pile (id type diameter density x y z)");
  sub->add_option("--mass", a->mass, "sphere (the peer's masses, benchmark only) | disk; auto: sphere with --from")
      ->check(CLI::IsMember({"auto", "sphere", "disk"}));
  sub->add_option("--order", a->order, "grid (default: the grains renumbered strip by strip along the grid, the same pile) | "
                                      "file (as numbered in the file or made)")->check(CLI::IsMember({"grid", "file"}));
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->callback([a, sub]() {
    // The arguments and the pile are checked as `dem2d run` checks a scene: a figure printed
    // from a bad input would look like a measurement.
    if (a->threads < 1) throw InputError(fmt::format("bench: --threads {}: expected a whole number >= 1", a->threads));
    if (a->steps < 1) throw InputError(fmt::format("bench: --steps {}: expected a whole number >= 1", a->steps));
    if (a->settle < 0) throw InputError(fmt::format("bench: --settle {}: expected a whole number >= 0", a->settle));
    if (!a->from.empty() && sub->count("--n"))
      throw InputError("bench: --n makes a pile, --from reads one: give one of them");
    if (a->from.empty() && (a->n < 2 || a->n > 10000000))
      throw InputError(fmt::format("bench: --n {}: expected a whole number of grains from 2 to 10000000", a->n));
    omp_set_num_threads(a->threads);
    bench::PileConfig cfg = a->from.empty() ? bench::make_rows(a->n, 1) : bench::read_lammps_data(a->from);
    if (!a->from.empty()) {
      if (cfg.x.size() < 2)
        throw InputError(fmt::format("bench: '{}': {} atoms read; expected a LAMMPS data file with an 'Atoms' section "
                                     "of at least 2 lines 'id type diameter density x y z'",
                                     a->from, cfg.x.size()));
      for (std::size_t k = 0; k < cfg.x.size(); ++k)
        if (!std::isfinite(cfg.x[k]) || !std::isfinite(cfg.y[k]) || !(cfg.d[k] > 0 && std::isfinite(cfg.d[k])))
          throw InputError(fmt::format("bench: '{}': atom {} has x = {}, y = {}, diameter = {}; expected finite "
                                       "numbers and a diameter > 0",
                                       a->from, k + 1, cfg.x[k], cfg.y[k], cfg.d[k]));
      if (!(cfg.rho > 0 && std::isfinite(cfg.rho)) || !(cfg.width > 0 && std::isfinite(cfg.width)))
        throw InputError(fmt::format("bench: '{}': density {} and box width {}: expected finite numbers > 0", a->from,
                                     cfg.rho, cfg.width));
    }
    if (a->order == "grid") bench::order_along_grid(cfg);
    const auto model = a->model == "plain" ? bench::BenchModel::plain : bench::BenchModel::thesis;
    const bool sphere = a->mass == "sphere" || (a->mass == "auto" && !a->from.empty());
    Scene s = bench::pile_scene(cfg, model, sphere);
    World w = build_world(s);
    if (sphere) bench::use_sphere_masses(w, cfg.rho);
    const long long settle = a->settle > 0 ? a->settle : (a->from.empty() ? 20000 : 0);
    double wall = 0;
    long long rebuilds0 = 0;
    with_model(w, [&](auto m) {
      using S = Stepper<decltype(m)>;
      for (long long k = 0; k < settle; ++k) S::step(w);
      rebuilds0 = w.rebuilds;
      // Under `valgrind --tool=callgrind --instr-atstart=no` only the timed steps are
      // counted (instruction counts do not depend on the load of the machine); outside
      // valgrind these are a few no-op instructions.
      CALLGRIND_START_INSTRUMENTATION;
      const auto t0 = std::chrono::steady_clock::now();
      for (long long k = 0; k < a->steps; ++k) S::step(w);
      wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      CALLGRIND_STOP_INSTRUMENTATION;
    });
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double n = double(w.n_grains());
    if (!(wall > 0)) throw InputError(fmt::format("bench: {} steps took no measurable time; give more --steps", a->steps));
    const double ns = wall * 1e9 / (n * double(a->steps));
    const double cpp = 2.0 * double(w.count_contacts()) / n;
    const double rss_mb = double(ru.ru_maxrss) / 1024.0;
    if (a->json) {
      const nlohmann::ordered_json j = {
          {"ns_per_particle_step", ns}, {"contacts_per_particle", cpp}, {"rebuilds", w.rebuilds - rebuilds0},
          {"threads", a->threads}, {"peak_rss_mb", rss_mb}, {"n", w.n_grains()}, {"steps", a->steps},
          {"model", a->model}, {"wall_contacts", w.count_wall_contacts()},
          {"pairs_per_particle", double(w.pairs.size()) / n}, {"mass", sphere ? "sphere" : "disk"},
          {"state_hash", fmt::format("{:016x}", state_hash(w))}, {"simd_width", simd_width},
          {"reach", w.by_grain.reach}, {"order", a->order}};
      fmt::print("{}\n", j.dump());
    }
    else
      fmt::print("{} grains, {} steps, model {}, {} thread(s): {:.2f} ns per particle-step; {:.3f} contacts and "
                 "{:.3f} candidate pairs per particle; {} rebuilds; peak RSS {:.1f} MB ({:.0f} bytes per grain); "
                 "grains numbered by {} (reach {})\n",
                 w.n_grains(), a->steps, a->model, a->threads, ns, cpp, double(w.pairs.size()) / n,
                 w.rebuilds - rebuilds0, rss_mb, rss_mb * 1048576.0 / n, a->order, w.by_grain.reach);
  });
}

}  // namespace dem2d::cli
