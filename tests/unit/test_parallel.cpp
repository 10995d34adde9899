// The parallel stages (core/parallel.hpp) give each thread a contiguous range in proportion to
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

namespace {

// team_reduce and team_phases (3 phases) over the planned ranges: counts of each index, the
// OR of a flag and the largest value of k % 977 (k < n), as one string of checks
struct TeamVisit {
  std::size_t wrong = 0;
  int flag = 0;
  double largest = 0.0;
};

TeamVisit visit(TeamRanges& team, std::size_t n, bool uneven) {
  std::vector<int> seen(n, 0), phase_seen(3 * n, 0);
  int* sp = seen.data();
  int* pp = phase_seen.data();
  TeamVisit v;
  // uneven work: the first half costs more, so the shares move between steps
  v.flag = team_reduce(team, 0, [=](std::size_t a, std::size_t e) {
    int f = 0;
    for (std::size_t k = a; k < e; ++k) {
      volatile double x = 0.0;
      for (int q = 0; q < (uneven && k < n / 2 ? 40 : 1); ++q) x = x + 1.0;
      ++sp[k];
      f |= int(k == 12345 % n);
    }
    return f;
  }, [](int x, int y) { return x | y; });
  v.largest = team_reduce(team, 0.0, [](std::size_t a, std::size_t e) {
    double m = 0.0;
    for (std::size_t k = a; k < e; ++k) m = std::max(m, double(k % 977));
    return m;
  }, [](double x, double y) { return std::max(x, y); });
  team_phases(team, 3, [=](std::size_t a, std::size_t e, int phase) {
    for (std::size_t k = a; k < e; ++k) ++pp[std::size_t(phase) * n + k];
  });
  for (int c : seen) v.wrong += c != 1;
  for (int c : phase_seen) v.wrong += c != 1;
  return v;
}

}  // namespace

// Every index once in every stage, on two threads, over many steps while the shares move;
// the ranges are the same for every stage of a step and cover [0, n) in thread order.
BOOST_AUTO_TEST_CASE(team_stages_visit_every_index_once_on_two_threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  const std::size_t n = 20000;
  TeamRanges team;
  double first_share = -1.0;
  for (int step = 0; step < 30; ++step) {
    team.plan(n);
    BOOST_TEST(team.threads() == 2);
    BOOST_TEST(team.begin(0) == 0u);
    BOOST_TEST(team.end(0) == team.begin(1));
    BOOST_TEST(team.end(1) == n);
    BOOST_TEST(team.shortest() >= ThreadShares::min_items(n, 2));
    if (step == 0) first_share = double(team.end(0)) / double(n);
    const TeamVisit v = visit(team, n, true);
    BOOST_TEST(v.wrong == 0u);
    BOOST_TEST(v.flag == 1);
    BOOST_TEST(v.largest == 976.0);
    team.learn();
  }
  BOOST_TEST(first_share == 0.5);
  omp_set_num_threads(saved);
}

// A short loop stays on the calling thread: one range, [0, n), and no OpenMP region.
BOOST_AUTO_TEST_CASE(team_of_a_small_scene_is_one_range) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  TeamRanges team;
  team.plan(7);
  BOOST_TEST(team.threads() == 1);
  BOOST_TEST(team.begin(0) == 0u);
  BOOST_TEST(team.end(0) == 7u);
  const TeamVisit v = visit(team, 7, false);
  BOOST_TEST(v.wrong == 0u);
  BOOST_TEST(v.largest == 6.0);
  omp_set_num_threads(saved);
}

// A team smaller than planned (here a nested region, which gets one thread) takes the ranges
// in turn, and a request for more threads than ThreadShares times is capped at max_threads:
// every index still once (an earlier draft skipped the work of such a team altogether).
BOOST_AUTO_TEST_CASE(team_smaller_or_larger_than_planned_still_visits_every_index_once) {
  const int saved = omp_get_max_threads();
  const int saved_levels = omp_get_max_active_levels();
  omp_set_num_threads(2);
  omp_set_max_active_levels(1);
  const std::size_t n = 20000;
  TeamRanges team;
  team.plan(n);
  TeamVisit inner;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    inner = visit(team, n, false);  // the nested regions inside run on one thread
  }
  BOOST_TEST(inner.wrong == 0u);
  BOOST_TEST(inner.flag == 1);
  BOOST_TEST(inner.largest == 976.0);
  omp_set_max_active_levels(saved_levels);

  omp_set_num_threads(ThreadShares::max_threads + 6);
  TeamRanges big;
  big.plan(n);
  BOOST_TEST(big.threads() == ThreadShares::max_threads);
  const TeamVisit v = visit(big, n, false);
  big.learn();
  omp_set_num_threads(saved);
  BOOST_TEST(v.wrong == 0u);
  BOOST_TEST(v.flag == 1);
  BOOST_TEST(v.largest == 976.0);
}

BOOST_AUTO_TEST_SUITE_END()
