// libFuzzer harness: arbitrary text as a case file (the TOML of case.toml, or the /case text that
// bfsph-solve and bfsph-postprocess read back from case.h5); leading lines "--set
// section.key=value" are taken as command-line overrides, as bfsph-preprocess --set. The contract
// is an InputError naming the problem or a valid case; anything else (a crash, another exception,
// an ASan report) is a bug. A valid case must also survive the round trip through the resolved TOML
// the preprocessor writes: parse(resolved(c)) resolves to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bfsph/case_config.hpp"
#include "bfsph/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  while (text.rfind("--set ", 0) == 0) {
    const auto end = text.find('\n');
    overrides.push_back(text.substr(6, end == std::string::npos ? std::string::npos : end - 6));
    text.erase(0, end == std::string::npos ? text.size() : end + 1);
  }
  // No path checks: the fuzzer must not depend on (or probe) the file system.
  bfsph::CaseConfig config;
  try {
    config = bfsph::parse_case_text(text, "fuzz.toml", "/nonexistent-bfsph-fuzz", false, overrides);
  } catch (const bfsph::InputError&) {
    return 0;
  }
  const auto resolved = bfsph::resolved_toml(config);
  std::string again;
  try {
    again = bfsph::resolved_toml(
        bfsph::parse_case_text(resolved, "resolved.toml", "/nonexistent-bfsph-fuzz", false));
  } catch (const bfsph::InputError& e) {
    std::fprintf(stderr, "resolved case does not parse back: %s\n--- resolved:\n%s\n", e.what(),
                 resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr, "resolved case changes on re-parsing:\n--- first:\n%s\n--- second:\n%s\n",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}
