#include "bfsph/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>

#include "bfsph/error.hpp"

namespace bfsph {

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  // Built by appending: g++ 12 warns falsely (-Wrestrict, PR 105329) on "." + std::string.
  std::string name(1, '.');
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  return target.parent_path() / name;
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::optional<TemporaryName> parse_temporary(std::string_view name) {
  const auto tmp = name.rfind(".tmp");
  if (name.size() < 2 || name.front() != '.' || tmp == std::string_view::npos || tmp < 2)
    return std::nullopt;
  const auto digits = name.substr(tmp + 4);
  if (!all_digits(digits)) return std::nullopt;
  long pid = 0;
  const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
  // Digits too many for a pid still make a temporary, of no process that can be alive.
  return TemporaryName{name.substr(1, tmp - 1), err == std::errc() ? pid : 0};
}

std::size_t remove_temporaries(const std::filesystem::path& dir,
                               const std::function<bool(std::string_view target)>& is_ours,
                               bool any_writer) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const auto name = entry.path().filename().string();
    const auto temporary = parse_temporary(name);
    if (!temporary || !is_ours(temporary->target) || !entry.is_regular_file(ec)) continue;
    if (!any_writer) {
      const long pid = temporary->writer_pid;
      // A process that still runs (or one we may not signal: alive too) keeps its file.
      if (pid <= 0 || pid > std::numeric_limits<pid_t>::max() ||
          ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
        continue;
    }
    stale.push_back(entry.path());
  }
  std::size_t removed = 0;
  for (const auto& p : stale)
    if (fs::remove(p, ec)) ++removed;
  return removed;
}

void sync_to_disk(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw WriteError(path.string() +
                     ": cannot open it to flush it to disk: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  // A folder on a file system that cannot sync one (EINVAL) has nothing more to lose.
  if (rc != 0 && !(error == EINVAL && std::filesystem::is_directory(path)))
    throw WriteError(path.string() + ": failed to write to disk (" + std::strerror(error) +
                     "; disk full?)");
}

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw WriteError(path.string() + ": write failed (disk full?)");
}

namespace {

std::filesystem::path folder_of(const std::filesystem::path& target) {
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

// After the rename the file is whole and in place; a folder that cannot be flushed only means its
// new entry may not survive a power loss, but that is an I/O error the user must hear of.
void sync_folder_of(const std::filesystem::path& target) {
  try {
    sync_to_disk(folder_of(target));
  } catch (const WriteError& e) {
    throw WriteError(target.string() + ": written, but its folder could not be flushed to disk (" +
                     e.what() + ")");
  }
}

void rename_into_place(const std::filesystem::path& tmp, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec)
    throw WriteError(target.string() +
                     ": cannot rename the finished file into place: " + ec.message());
}

// The error as the user should read it: naming the file they know (a full disk reads
// "OUT/checkpoint.h5: failed to write"), not the temporary that is gone now; same type.
[[noreturn]] void rethrow_naming(const RunError& e, const std::filesystem::path& tmp,
                                 const std::filesystem::path& target) {
  std::string what = e.what();
  const auto tmp_name = tmp.string(), target_name = target.string();
  for (auto at = what.find(tmp_name); at != std::string::npos;
       at = what.find(tmp_name, at + target_name.size()))
    what.replace(at, tmp_name.size(), target_name);
  if (dynamic_cast<const WriteError*>(&e)) throw WriteError(what);
  throw RunError(what);
}

}  // namespace

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const auto tmp = temporary_path(target);
  try {
    write(tmp);
    sync_to_disk(tmp);
    rename_into_place(tmp, target);
  } catch (const RunError& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    rethrow_naming(e, tmp, target);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  sync_folder_of(target);
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_atomically(target, [&](const std::filesystem::path& tmp) { write_file(tmp, text); });
}

}  // namespace bfsph

namespace bfsph {

void StagedOutputs::add(std::filesystem::path target, Writer write) {
  outputs_.emplace_back(std::move(target), std::move(write));
}

void StagedOutputs::commit() {
  std::vector<std::filesystem::path> written;
  auto clean = [&] {
    std::error_code ec;
    for (const auto& tmp : written) std::filesystem::remove(tmp, ec);
  };
  try {
    for (const auto& [target, write] : outputs_) {
      written.push_back(temporary_path(target));
      try {
        write(written.back());
        sync_to_disk(written.back());
      } catch (const RunError& e) {
        rethrow_naming(e, written.back(), target);
      }
    }
  } catch (...) {
    clean();
    throw;
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k) {
    try {
      rename_into_place(written[k], outputs_[k].first);
    } catch (...) {
      // The ones renamed so far stay (no rename can be taken back atomically); the rest go.
      written.erase(written.begin(), written.begin() + static_cast<std::ptrdiff_t>(k));
      clean();
      throw;
    }
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k)
    if (k == 0 || folder_of(outputs_[k].first) != folder_of(outputs_[k - 1].first))
      sync_folder_of(outputs_[k].first);
  outputs_.clear();
}

}  // namespace bfsph
