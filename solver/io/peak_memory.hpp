// The process's peak resident set size (getrusage, ru_maxrss), for the end-of-run report: what a
// user needs to know before running the same case at a finer dx.
#pragma once

#include <cstdint>

namespace bfsph::solver {

// Bytes; 0 where the system does not report it. Covers this process only (a restarted run
// reports the restart's own peak).
std::int64_t peak_resident_bytes();

}  // namespace bfsph::solver
