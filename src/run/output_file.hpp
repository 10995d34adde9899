// How a run's output file is guarded (docs/running.md, "Outputs"):
//   - the output is never one of the run's inputs (the scene file, a grains.file sample);
//   - an existing output is replaced only when asked (--overwrite);
//   - a fresh run writes '<out>.partial' and renames it to '<out>' when it ends (finished or
//     interrupted by SIGINT/SIGTERM), so a run that fails leaves the previous '<out>' as it was;
//   - one lock file '<out>.lock' (flock) per output: a second run writing the same output is
//     refused while the first holds it; the kernel drops the lock when the holder dies, even
//     by kill -9, so a stale lock file never blocks a later run.
#pragma once
#include <string>
#include <vector>

namespace dem2d {

// The file a fresh run writes before the rename: '<out>.partial'.
std::string partial_path(const std::string& out);
// '<out>' for '<out>.partial', else empty.
std::string final_path_of_partial(const std::string& path);
// True when a and b name the same existing file (hard links and ./ spellings included).
bool same_file(const std::string& a, const std::string& b);

// Refuses an output that is an input: names the key (e.g. "the scene file", "grains.file").
void refuse_output_over_inputs(const std::string& out,
                               const std::vector<std::pair<std::string, std::string>>& inputs);

// An exclusive flock on '<out>.lock', held for the object's life; the file is removed when
// the lock is released. Throws InputError when another process holds it.
class OutputLock {
 public:
  OutputLock() = default;
  explicit OutputLock(const std::string& out);
  OutputLock(OutputLock&& o) noexcept;
  OutputLock& operator=(OutputLock&& o) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();
  void release() noexcept;

 private:
  int fd_ = -1;
  std::string path_;
};

// rename(2) with an InputError naming both paths on failure.
void rename_file(const std::string& from, const std::string& to);

}  // namespace dem2d
