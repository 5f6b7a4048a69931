#include "bfsph/atomic_file.hpp"

#include <unistd.h>

#include <fstream>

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

void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path&)>& write) {
  const auto tmp = temporary_path(target);
  try {
    write(tmp);
    std::filesystem::rename(tmp, target);
  } catch (const RunError& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    // Name the file the user knows (a full disk reads "OUT/checkpoint.h5: failed to write"), not
    // the temporary that is gone now.
    std::string what = e.what();
    const auto tmp_name = tmp.string(), target_name = target.string();
    for (auto at = what.find(tmp_name); at != std::string::npos;
         at = what.find(tmp_name, at + target_name.size()))
      what.replace(at, tmp_name.size(), target_name);
    throw RunError(what);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& target, const std::string& text) {
  write_atomically(target, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw RunError(target.string() + ": write failed (disk full?)");
  });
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
      write(written.back());
    }
  } catch (...) {
    clean();
    throw;
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k)
    std::filesystem::rename(written[k], outputs_[k].first);
  outputs_.clear();
}

}  // namespace bfsph
