#include "io/solve_log.hpp"

#include "bfsph/error.hpp"
#include "bfsph/timestamp.hpp"

namespace bfsph::solver {

SolveLog::SolveLog(const std::filesystem::path& out_dir) : path_(out_dir / "solve.log") {
  std::filesystem::create_directories(out_dir);
  out_.open(path_, std::ios::out | std::ios::app);
  if (!out_) throw RunError(path_.string() + ": cannot open log file for appending");
}

void SolveLog::line(const std::string& text) {
  out_ << utc_timestamp() << ' ' << text << '\n' << std::flush;
  if (!out_) throw WriteError(path_.string() + ": write failed (disk full?)");
}

}  // namespace bfsph::solver
