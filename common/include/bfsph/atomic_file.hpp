// Results are written under a temporary name in the same folder and renamed when complete, so a
// reader (or a killed run) sees a file whole or not at all; the data reach the disk before the
// rename and the rename before return, so a power loss cannot leave a renamed empty file either.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bfsph {

// Temporary sibling of `target` (same folder, so rename is atomic on POSIX file systems):
// ".<name>.tmp<pid>".
std::filesystem::path temporary_path(const std::filesystem::path& target);

// True for a non-empty run of the decimal digits 0-9 (file-name counters and pids).
bool all_digits(std::string_view s);

// A temporary_path's file name taken apart: the target's file name and the writer's pid (0 when
// the digits do not fit a long).
struct TemporaryName {
  std::string_view target;
  long writer_pid = 0;
};

// `name` taken apart if it is a temporary_path's file name, else none.
std::optional<TemporaryName> parse_temporary(std::string_view name);

// Removes the temporaries in `dir` (not below it) of the targets `is_ours` accepts, left by a
// writer that was killed: with any_writer, all of them (a folder only one program writes); else
// only those whose writing process is gone (a folder several may write at once). Returns how
// many were removed.
std::size_t remove_temporaries(const std::filesystem::path& dir,
                               const std::function<bool(std::string_view target)>& is_ours,
                               bool any_writer);

// Writes bytes to path (not atomically: for a temporary); a WriteError naming path on failure.
void write_file(const std::filesystem::path& path, std::string_view bytes);

// fsync of a file or folder; a WriteError naming it when it cannot be opened or the disk refuses
// (full, I/O error). The folders themselves (OUT, OUT/snapshots) are not synced in theirs.
void sync_to_disk(const std::filesystem::path& path);

// Calls write(tmp), syncs tmp, renames it to target and syncs the folder; on any exception
// removes tmp and rethrows.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write);

// Convenience for text files.
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace bfsph

namespace bfsph {

// A set of outputs that appear together or not at all: each is written to its temporary name,
// and only when every one succeeded are they renamed into place.
class StagedOutputs {
 public:
  using Writer = std::function<void(const std::filesystem::path&)>;
  void add(std::filesystem::path target, Writer write);
  void commit();  // throws after removing every temporary file if any writer fails

 private:
  std::vector<std::pair<std::filesystem::path, Writer>> outputs_;
};

}  // namespace bfsph
