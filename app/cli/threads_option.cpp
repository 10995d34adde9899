#include "cli/threads_option.hpp"
#include "core/types.hpp"
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fmt/format.h>
#include <omp.h>

namespace dem2d::cli {

namespace {
int default_threads() {
  // OMP_NUM_THREADS set by the user wins (its first entry, as OpenMP reads a list).
  if (const char* e = std::getenv("OMP_NUM_THREADS")) {
    const int n = std::atoi(e);
    if (n >= 1) return n;
  }
  return 1;
}
}  // namespace

void add_threads_option(CLI::App* sub, int& threads) {
  threads = default_threads();
  sub->add_option("--threads", threads,
                  "OpenMP threads for this run (default 1, or OMP_NUM_THREADS; results are the same bits "
                  "on any count; two threads pay only on free cores and large scenes)")
      ->capture_default_str();
}

void apply_threads(int threads) {
  if (threads < 1) throw InputError(fmt::format("--threads {}: expected a whole number >= 1", threads));
  omp_set_num_threads(threads);
}

}  // namespace dem2d::cli
