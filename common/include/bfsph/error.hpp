// Errors that reach the user. Every message names where the problem is (file:line or key), so a
// command can print it verbatim and exit non-zero.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bfsph {

// Bad input: a case file, a bed profile, a CAD model or an HDF5 file the user handed us.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that cannot go on (blow-up, solver failure, I/O failure while writing results).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output the file system would not take (full disk, quota, I/O error): never a reason to go
// on with the outputs that follow, unlike a failed picture.
class WriteError : public RunError {
 public:
  using RunError::RunError;
};

// Text read from a file, fit to quote in a one-line message: control characters as \xNN, and at
// most `max` characters ("..." after them).
inline std::string printable(std::string_view text, std::size_t max = 64) {
  std::string out;
  for (const char c : text.substr(0, max)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", u);
      out += escaped;
    } else {
      out += c;
    }
  }
  return text.size() > max ? out + "..." : out;
}

}  // namespace bfsph
