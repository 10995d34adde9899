// The commit a study's source tree is at, read when the study runs (the compile-time
// DEM2D_GIT_COMMIT is the one CMake saw when it configured, which may be older), with
// "+dirty" when the engine or study sources differ from it. Without git: the compile-time one.
#pragma once
#include <string>

namespace dem2d::study {

std::string source_commit();

// What a shell command prints on stdout, trailing newlines and spaces cut; "" when it fails.
std::string run_output(const std::string& cmd);

}  // namespace dem2d::study
