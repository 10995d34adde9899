// Independent runs of a study on a pool of threads, each run single-threaded: N runs at once
// on N cores, and every run gives the same bits whatever N is (the runs share nothing).
// Longest first, so the pool's tail is short.
#pragma once
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace dem2d::study {

// run(job) -> R for every job; cost(job) orders them (largest first). Rethrows the first
// error (in job order) once every thread has stopped.
template <class R, class Job, class Cost, class Run>
std::vector<R> run_pool(const std::vector<Job>& jobs, int threads, Cost&& cost, Run&& run) {
  std::vector<R> out(jobs.size());
  std::vector<std::exception_ptr> errors(jobs.size());
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost(jobs[a]) > cost(jobs[b]); });
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    omp_set_num_threads(1);
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= order.size()) return;
      try {
        out[order[k]] = run(jobs[order[k]]);
      } catch (...) {
        errors[order[k]] = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, int(jobs.size())));
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace dem2d::study
