// Helpers the unit tests share: the message of an expected InputError, a substring test, and a
// fresh directory per test case.
#pragma once
#include "core/types.hpp"

#include <boost/test/unit_test.hpp>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dem2d::test {

// Message of the InputError thrown by f, or "" if none was thrown.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A fresh directory per test case (named by the prefix, the process and the case), removed afterwards.
struct TmpDir {
  std::filesystem::path dir;
  explicit TmpDir(const std::string& prefix) {
    const auto* tc = &boost::unit_test::framework::current_test_case();
    dir = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()) + "_" + tc->p_name.get());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~TmpDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

}  // namespace dem2d::test
