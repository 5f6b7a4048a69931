#include "bfsph/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <thread>

#include "bfsph/error.hpp"

namespace bfsph {

namespace {

struct Holder {
  long pid = 0;  // 0 when the holder has not written its pid yet
  std::string activity;
};

// What the holder wrote: "<pid> <activity>\n".
Holder read_holder(int fd) {
  char buf[128] = {};
  const auto n = ::pread(fd, buf, sizeof buf - 1, 0);
  Holder h;
  if (n <= 0) return h;
  std::istringstream in(std::string(buf, static_cast<std::size_t>(n)));
  in >> h.pid >> h.activity;
  if (!in) h = {};
  return h;
}

bool same_file(int fd, const std::filesystem::path& path) {
  struct stat open_file {
  }, named{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 &&
         open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

std::string busy_message(const std::filesystem::path& folder, const std::filesystem::path& path,
                         const Holder& h) {
  return folder.string() + " is being " + (h.activity.empty() ? "written" : h.activity) + " by " +
         (h.pid > 0 ? "pid " + std::to_string(h.pid) : std::string("another process")) + " (" +
         path.string() + "); wait for it to end, or stop it";
}

}  // namespace

std::filesystem::path FolderLock::lock_path(const std::filesystem::path& folder) {
  return folder / ".lock";
}

FolderLock FolderLock::acquire(const std::filesystem::path& folder, const std::string& activity) {
  const auto path = lock_path(folder);
  // A previous owner removes the file as it releases the lock: a file opened before that removal
  // is locked in vain, and the loop opens the new one.
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw RunError(path.string() + ": cannot create the lock file that keeps a second run out: " +
                     std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      if (error != EWOULDBLOCK) {
        ::close(fd);
        throw RunError(path.string() + ": cannot lock it: " + std::strerror(error));
      }
      // The holder writes its pid just after locking: give it a moment to.
      auto h = read_holder(fd);
      for (int k = 0; k < 20 && h.pid == 0; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        h = read_holder(fd);
      }
      ::close(fd);
      throw InputError(busy_message(folder, path, h));
    }
    if (!same_file(fd, path)) {
      ::close(fd);
      if (attempt < 100) continue;
      throw RunError(path.string() + ": the lock file keeps changing; is another run starting?");
    }
    const std::string text = std::to_string(::getpid()) + " " + activity + "\n";
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      const int error = errno;
      ::unlink(path.c_str());
      ::close(fd);
      throw WriteError(path.string() + ": cannot write the lock file: " + std::strerror(error));
    }
    return FolderLock(fd, path);
  }
}

void FolderLock::require_free(const std::filesystem::path& folder) {
  const auto path = lock_path(folder);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // no lock file: nobody holds it
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  const auto h = held ? read_holder(fd) : Holder{};
  ::close(fd);  // releases the shared lock the test took
  if (held) throw InputError(busy_message(folder, path, h));
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)) {
  other.fd_ = -1;
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: the next owner's loop sees the new file
  ::close(fd_);
}

}  // namespace bfsph
