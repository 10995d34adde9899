// A string cut at every separator: "a,,b" gives {"a", "", "b"} (empty fields are kept, so
// a column list or a tab-separated row keeps its positions).
#pragma once
#include <string>
#include <vector>

namespace dem2d {

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace dem2d
