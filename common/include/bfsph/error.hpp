// Errors that reach the user. Every message names where the problem is (file:line or key), so a
// command can print it verbatim and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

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

}  // namespace bfsph
