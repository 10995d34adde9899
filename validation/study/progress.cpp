#include "validation/study/progress.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <mutex>

namespace dem2d::study {

namespace {
std::mutex print_mutex;  // the pool's threads print whole lines
}

void say(const Options& o, const std::string& line) {
  if (!o.progress) return;
  std::lock_guard<std::mutex> lock(print_mutex);
  fmt::print(stderr, "{}\n", line);
  std::fflush(stderr);
}

}  // namespace dem2d::study
