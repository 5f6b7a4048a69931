// libFuzzer harness: arbitrary bytes as a bed profile table (.csv/.txt/.dat/.xy). The contract is
// an InputError naming the line, or a profile of at least two finite points that
// require_function_of_x accepts or refuses with an InputError; anything else is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "bed_profile.hpp"
#include "bfsph/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  bfsph::BedProfile profile;
  try {
    profile = bfsph::parse_profile_table(in, "fuzz.csv");
  } catch (const bfsph::InputError&) {
    return 0;
  }
  if (profile.x.size() < 2 || profile.z.size() != profile.x.size() ||
      profile.origin.size() != profile.x.size())
    std::abort();
  for (std::size_t k = 0; k < profile.x.size(); ++k)
    if (!std::isfinite(profile.x[k]) || !std::isfinite(profile.z[k])) std::abort();
  try {
    bfsph::require_function_of_x(profile);
  } catch (const bfsph::InputError&) {
  }
  return 0;
}
