// The parallel loops (core/parallel.hpp) give each thread a contiguous range in proportion to
// its measured speed. What must hold whatever the speeds: the ranges cover every index once,
// in thread order, none shorter than min_items; the shares move towards the faster thread and
// stay within their bounds. ThreadShares is fed made-up timings here, so these checks do not
// depend on the machine; the loops themselves run on two threads with real timings.
#include "core/parallel.hpp"
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <vector>

using namespace dem2d;

namespace {

// the ranges of a team of nt over n items: contiguous, in order, covering [0, n)
void check_ranges(const ThreadShares& s, std::size_t n, int nt) {
  BOOST_TEST(s.bound(n, 0, nt) == 0u);
  BOOST_TEST(s.bound(n, nt, nt) == n);
  for (int t = 0; t < nt; ++t) {
    const std::size_t a = s.bound(n, t, nt), e = s.bound(n, t + 1, nt);
    BOOST_TEST(a <= e);
    BOOST_TEST(e - a >= ThreadShares::min_items(n, nt));
  }
}

double share_of(const ThreadShares& s, int t, int nt) {
  const std::size_t n = 1000000;
  return double(s.bound(n, t + 1, nt) - s.bound(n, t, nt)) / double(n);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(parallel)

BOOST_AUTO_TEST_CASE(thread_shares_start_equal_and_follow_the_faster_thread) {
  ThreadShares s;
  BOOST_TEST(share_of(s, 0, 2) == 0.5, boost::test_tools::tolerance(1e-6));
  // thread 1 does its items in half the time of thread 0: the balanced share of thread 0 is 1/3
  for (int call = 0; call < 40; ++call) {
    const std::size_t n = 18000;
    const std::size_t a0 = s.bound(n, 1, 2), a1 = n - a0;
    s.measured(0, a0, 2e-9 * double(a0));
    s.measured(1, a1, 1e-9 * double(a1));
    s.update(2);
    check_ranges(s, n, 2);
  }
  // the fixed point of the smoothed update is the balanced share
  BOOST_TEST(share_of(s, 0, 2) == 1.0 / 3.0, boost::test_tools::tolerance(1e-3));
}

BOOST_AUTO_TEST_CASE(thread_shares_stay_within_their_bounds) {
  ThreadShares s;
  // thread 0 a hundred times slower (a descheduled vCPU): its share stops at 1/2 of equal
  for (int call = 0; call < 60; ++call) {
    s.measured(0, 1000, 1.0);
    s.measured(1, 1000, 0.01);
    s.update(2);
  }
  BOOST_TEST(share_of(s, 0, 2) == 0.25, boost::test_tools::tolerance(1e-6));
  for (std::size_t n : {0u, 1u, 7u, 2048u, 18001u}) check_ranges(s, n, 2);
  // three threads, one of them slow
  ThreadShares s3;
  for (int call = 0; call < 60; ++call) {
    s3.measured(0, 1000, 1e-3);
    s3.measured(1, 1000, 1e-1);
    s3.measured(2, 1000, 1e-3);
    s3.update(3);
  }
  BOOST_TEST(share_of(s3, 1, 3) < 1.0 / 3.0);
  BOOST_TEST(share_of(s3, 1, 3) >= double(ThreadShares::min_items(1000000, 3)) / 1e6);
  for (std::size_t n : {5u, 4096u, 72001u}) check_ranges(s3, n, 3);
  // no timing (a thread with no items, or a zero clock): the shares do not move
  const double before = share_of(s3, 0, 3);
  s3.measured(0, 0, 0.0);
  s3.update(3);
  BOOST_TEST(share_of(s3, 0, 3) == before);
  // another team size starts from equal shares
  BOOST_TEST(share_of(s3, 0, 2) == 0.5, boost::test_tools::tolerance(1e-6));
}

// Every index of both loops once, on two threads, over many calls while the shares move.
BOOST_AUTO_TEST_CASE(loops_visit_every_index_once_on_two_threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  const std::size_t n = 20000, m = 333;
  std::vector<int> seen(n), seen_then(m);
  for (int call = 0; call < 30; ++call) {
    std::fill(seen.begin(), seen.end(), 0);
    std::fill(seen_then.begin(), seen_then.end(), 0);
    int* sp = seen.data();
    int* tp = seen_then.data();
    // uneven work: the first half costs more, so the shares move between calls
    const int flag = parallel_any_then(n, [=](std::size_t k) {
      volatile double x = 0.0;
      for (int q = 0; q < (k < n / 2 ? 40 : 1); ++q) x = x + 1.0;
      ++sp[k];
      return int(k == 12345);
    }, m, [=](std::size_t k) { ++tp[k]; return 0; });
    BOOST_TEST(flag == 1);
    std::size_t wrong = 0;
    for (int v : seen) wrong += v != 1;
    for (int v : seen_then) wrong += v != 1;
    BOOST_TEST(wrong == 0u);
    std::fill(seen.begin(), seen.end(), 0);
    const double largest = parallel_reduce(n, 0.0, [=](std::size_t a, std::size_t e) {
      double m = 0.0;
      for (std::size_t k = a; k < e; ++k) { ++sp[k]; m = std::max(m, double(k % 977)); }
      return m;
    }, [](double x, double y) { return std::max(x, y); });
    BOOST_TEST(largest == 976.0);
    wrong = 0;
    for (int v : seen) wrong += v != 1;
    BOOST_TEST(wrong == 0u);
    std::vector<int> phase_seen(3 * n, 0);
    int* pp = phase_seen.data();
    parallel_phases(n, 3, [=](std::size_t a, std::size_t e, int phase) {
      for (std::size_t k = a; k < e; ++k) ++pp[std::size_t(phase) * n + k];
    });
    wrong = 0;
    for (int v : phase_seen) wrong += v != 1;
    BOOST_TEST(wrong == 0u);
  }
  omp_set_num_threads(saved);
}

// A team larger than ThreadShares::max_threads gets equal ranges, untimed, and still covers
// every index once (an earlier draft skipped the work of such a team altogether).
BOOST_AUTO_TEST_CASE(loops_on_more_threads_than_timed_still_visit_every_index_once) {
  const int saved = omp_get_max_threads();
  const int team = ThreadShares::max_threads + 6;
  omp_set_num_threads(team);
  const std::size_t n = 5000, m = 100;
  std::vector<int> seen(n, 0), seen_then(m, 0), phase_seen(2 * n, 0);
  int* sp = seen.data();
  int* tp = seen_then.data();
  int* pp = phase_seen.data();
  const int flag = parallel_any_then(n, [=](std::size_t k) {
#pragma omp atomic
    ++sp[k];
    return int(k == n - 1);
  }, m, [=](std::size_t k) {
#pragma omp atomic
    ++tp[k];
    return 0;
  });
  const double largest = parallel_reduce(n, 0.0, [](std::size_t a, std::size_t e) {
    return e > a ? double(e - 1) : 0.0;
  }, [](double x, double y) { return std::max(x, y); });
  parallel_phases(n, 2, [=](std::size_t a, std::size_t e, int phase) {
    for (std::size_t k = a; k < e; ++k) {
#pragma omp atomic
      ++pp[std::size_t(phase) * n + k];
    }
  });
  omp_set_num_threads(saved);
  BOOST_TEST(flag == 1);
  BOOST_TEST(largest == double(n - 1));
  std::size_t wrong = 0;
  for (int v : seen) wrong += v != 1;
  for (int v : seen_then) wrong += v != 1;
  for (int v : phase_seen) wrong += v != 1;
  BOOST_TEST(wrong == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
