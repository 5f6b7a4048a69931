// Wall-clock timestamps for files and logs. UTC, so that runs on different machines (or across a
// daylight-saving change) compare without knowing where they ran.
#pragma once

#include <string>

namespace bfsph {

// ISO 8601, e.g. "2024-05-01T10:34:56Z".
std::string utc_timestamp();

}  // namespace bfsph
