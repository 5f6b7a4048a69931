// A run folder is owned by one writing process at a time: bfsph-solve for the whole run,
// bfsph-preprocess while it replaces the case. The owner holds an exclusive flock() on OUT/.lock,
// a file that holds its pid and command; the kernel releases the lock when the process ends,
// however it ends, so a killed run never leaves a stale lock (the file it may leave behind is
// taken over by the next owner). bfsph-postprocess only reads and takes no lock.
#pragma once

#include <filesystem>
#include <string>

namespace bfsph {

class FolderLock {
 public:
  // Locks `folder` (which must exist) for `activity` ("solved", "preprocessed"). Throws
  // InputError "OUT is being solved by pid N (OUT/.lock)" when another process holds it, and
  // RunError when the lock file cannot be created (a read-only folder).
  static FolderLock acquire(const std::filesystem::path& folder, const std::string& activity);

  // Throws the same InputError as acquire() if another process holds `folder`'s lock, without
  // taking it: for a command that checks early and locks only when it writes.
  static void require_free(const std::filesystem::path& folder);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  ~FolderLock();  // removes the lock file and releases the lock

  static std::filesystem::path lock_path(const std::filesystem::path& folder);

 private:
  FolderLock(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace bfsph
