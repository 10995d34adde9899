// The commit a study's source tree is at, read once, when the process first asks (the
// build_commit() is the one of the last build, which may be older),
// with "+dirty" when the engine or study sources differ from it. Without git: the compile-time
// one. Read once, because the program does not change while it runs: an ensemble whose
// samples run for an hour in one process stamps every sample with the tree it started from,
// even if commits land meanwhile.
#pragma once
#include <string>

namespace dem2d::study {

std::string source_commit();

// What a shell command prints on stdout, trailing newlines and spaces cut; "" when it fails.
std::string run_output(const std::string& cmd);

}  // namespace dem2d::study
