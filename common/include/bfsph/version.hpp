// The version of bfsph and the git commit it was built from (generated at build time by
// cmake/write_version.cmake), for --version and for run.h5, which records what produced a run.
#pragma once

#include <string>

namespace bfsph {

const char* version();  // the project's version, e.g. "0.1.0"
const char* commit();   // 40 hex digits, "-dirty" appended for uncommitted changes, or "unknown"

// "NAME 0.1.0 (commit 0123abc...)", as --version prints it.
inline std::string version_line(const std::string& name) {
  return name + " " + version() + " (commit " + commit() + ")";
}

}  // namespace bfsph
