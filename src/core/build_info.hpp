// The program's version and the commit it was built from, written into every output file
// and printed by --version. The definitions are generated at build time
// (cmake/write_build_info.cmake), so a new commit recompiles one file.
#pragma once

namespace dem2d {

const char* build_version();  // "0.1.0"
const char* build_commit();   // 12 hex digits of the source's HEAD at build time, or "unknown"

}  // namespace dem2d
