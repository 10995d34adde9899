#include "validation/study/commit_stamp.hpp"
#include "core/build_info.hpp"

#include <cstdio>

namespace dem2d::study {

std::string run_output(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    if (pclose(f) != 0) return "";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

namespace {

std::string read_source_commit() {
  const std::string src = DEM2D_SOURCE_DIR;
  const std::string head = run_output("git -C '" + src + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (head.empty()) return build_commit();
  const std::string dirty = run_output("git -C '" + src +
                                       "' status --porcelain -- src validation verification CMakeLists.txt 2>/dev/null");
  return dirty.empty() ? head : head + "+dirty";
}

}  // namespace

std::string source_commit() {
  static const std::string commit = read_source_commit();  // thread-safe (C++11 statics)
  return commit;
}

}  // namespace dem2d::study
