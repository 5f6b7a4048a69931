// The process's peak resident set size (getrusage, ru_maxrss), for the end-of-run report: what a
// user needs to know before running the same case at a finer dx.
#include "io/peak_memory.hpp"

#include <sys/resource.h>

namespace bfsph::solver {

std::int64_t peak_resident_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::int64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

}  // namespace bfsph::solver
