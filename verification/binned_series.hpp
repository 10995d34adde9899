// A time series kept per bin of n steps: the last value, the mean, the least and the largest.
// A law that changes sign from one step to the next (Coulomb at rest, thesis Fig. 3.12a) or
// saws every few hundred steps (stick-slip, Fig. 3.9 and 3.14) would alias if sampled once
// every n steps; the bin's extremes keep the band it fills, in a few thousand points instead
// of a million.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace dem2d::verify {

struct BinnedSeries {
  std::size_t steps_per_bin = 1;
  std::vector<double> t, last, mean, lo, hi;  // t: time of the bin's last sample

  BinnedSeries() = default;
  explicit BinnedSeries(std::size_t n) : steps_per_bin(n < 1 ? 1 : n) {}

  void add(double time, double y) {
    if (count_ == 0) { sum_ = 0; lo_ = y; hi_ = y; }
    sum_ += y;
    lo_ = std::min(lo_, y);
    hi_ = std::max(hi_, y);
    if (++count_ == steps_per_bin) close(time, y);
    else { pending_t_ = time; pending_y_ = y; }
  }
  // Closes a partly filled last bin.
  void finish() {
    if (count_ > 0) close(pending_t_, pending_y_);
  }
  std::size_t size() const { return t.size(); }

  // The band as one line: lo and hi of every bin in turn (what a plot of every step shows).
  void band(std::vector<double>& x, std::vector<double>& y) const {
    x.clear(); y.clear();
    for (std::size_t k = 0; k < t.size(); ++k) {
      x.push_back(t[k]); y.push_back(lo[k]);
      x.push_back(t[k]); y.push_back(hi[k]);
    }
  }

 private:
  void close(double time, double y) {
    t.push_back(time);
    last.push_back(y);
    mean.push_back(sum_ / double(count_));
    lo.push_back(lo_);
    hi.push_back(hi_);
    count_ = 0;
  }
  std::size_t count_ = 0;
  double sum_ = 0, lo_ = 0, hi_ = 0, pending_t_ = 0, pending_y_ = 0;
};

}  // namespace dem2d::verify
