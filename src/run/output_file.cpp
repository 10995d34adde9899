#include "run/output_file.hpp"
#include "core/types.hpp"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dem2d {

namespace {
const std::string kPartial = ".partial";
}

std::string partial_path(const std::string& out) { return out + kPartial; }

std::string final_path_of_partial(const std::string& path) {
  if (path.size() > kPartial.size() && path.compare(path.size() - kPartial.size(), kPartial.size(), kPartial) == 0)
    return path.substr(0, path.size() - kPartial.size());
  return {};
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_output_over_inputs(const std::string& out,
                               const std::vector<std::pair<std::string, std::string>>& inputs) {
  for (const auto& [what, path] : inputs) {
    if (path.empty()) continue;
    if (same_file(out, path) || same_file(partial_path(out), path))
      throw InputError(fmt::format("output '{}' is {} ('{}') that this run reads; give another --out", out, what,
                                   path));
  }
}

OutputLock::OutputLock(const std::string& out) : path_(out + ".lock") {
  // A holder unlinks the lock file on release, so the lock taken must be on the inode that the
  // path names now (checked with fstat against stat), else another run could lock a new file.
  for (int attempt = 0; attempt < 5; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError(fmt::format("cannot create the lock file '{}' of output '{}': {}", path_, out,
                                   std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw InputError(fmt::format("output '{}' is being written by another dem2d run (it holds '{}'); wait for "
                                     "it to end or give another --out",
                                     out, path_));
      throw InputError(fmt::format("cannot lock '{}': {}", path_, std::strerror(err)));
    }
    struct stat held {}, named {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) == 0 && ::write(fd_, pid.data(), pid.size()) < 0) { /* the pid is a courtesy */ }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw InputError(fmt::format("cannot lock '{}': it keeps being replaced by another process", path_));
}

OutputLock::OutputLock(OutputLock&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }

OutputLock& OutputLock::operator=(OutputLock&& o) noexcept {
  if (this != &o) {
    release();
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() noexcept {
  if (fd_ < 0) return;
  // unlinked while held: a run that opened the old inode sees the path name another one
  ::unlink(path_.c_str());
  ::close(fd_);
  fd_ = -1;
}

void rename_file(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw InputError(fmt::format("cannot rename '{}' to '{}': {}", from, to, std::strerror(errno)));
}

}  // namespace dem2d
