#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/solve_log.hpp"
#include "temp_dir.hpp"

namespace bfsph::solver {
namespace {

TEST(SolveLog, AppendsFlushedLinesAcrossReopens) {
  testing::TempDir dir;
  {
    SolveLog log(dir.path() / "out");
    log.line("first");
    // Flushed at once: visible before the log is closed.
    EXPECT_NE(testing::read_file_bytes(dir.path() / "out" / "solve.log").find("first\n"),
              std::string::npos);
  }
  {
    SolveLog log(dir.path() / "out");
    log.line("second");
  }
  const auto text = testing::read_file_bytes(dir.path() / "out" / "solve.log");
  EXPECT_LT(text.find("first\n"), text.find("second\n")) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_EQ(text.find('Z'), 19u) << text;  // each line starts with a UTC timestamp
}

}  // namespace
}  // namespace bfsph::solver
