#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

std::size_t files_in(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(TemporaryName, TakesATemporaryPathApartAndRejectsOtherNames) {
  const auto own = temporary_path("/out/snap_000012.h5").filename().string();
  const auto parsed = parse_temporary(own);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->target, "snap_000012.h5");
  EXPECT_EQ(parsed->writer_pid, static_cast<long>(::getpid()));
  EXPECT_EQ(parse_temporary(".run.h5.tmp42")->target, "run.h5");
  const auto overflow = parse_temporary(".run.h5.tmp99999999999999999999999");
  ASSERT_TRUE(overflow);
  EXPECT_EQ(overflow->target, "run.h5");
  EXPECT_EQ(overflow->writer_pid, 0);
  for (const char* other : {"run.h5", ".run.h5.tmp", ".run.h5.tmp4x", "run.h5.tmp42", ".tmp42"})
    EXPECT_FALSE(parse_temporary(other)) << other;
  EXPECT_TRUE(all_digits("0123456789"));
  EXPECT_FALSE(all_digits(""));
  EXPECT_FALSE(all_digits("12a"));
}

TEST(WriteAtomically, LeavesTheFileWholeAndNoTemporary) {
  testing::TempDir dir;
  write_text_atomically(dir.path() / "a.txt", "first\n");
  write_text_atomically(dir.path() / "a.txt", "second\n");
  EXPECT_EQ(testing::read_file_bytes(dir.path() / "a.txt"), "second\n");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(WriteAtomically, AFailedWriteKeepsTheOldFileAndNamesTheTarget) {
  testing::TempDir dir;
  const auto target = dir.path() / "run.h5";
  write_text_atomically(target, "old");
  try {
    write_atomically(target, [](const std::filesystem::path& tmp) {
      std::ofstream(tmp) << "half";
      throw WriteError(tmp.string() + ": failed to write HDF5 file (disk full?)");
    });
    FAIL() << "no error";
  } catch (const WriteError& e) {  // still a WriteError: the postprocess stops on it
    EXPECT_EQ(std::string(e.what()), target.string() + ": failed to write HDF5 file (disk full?)");
  }
  EXPECT_EQ(testing::read_file_bytes(target), "old");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(StagedOutputs, OneFailingWriterLeavesNoneOfThem) {
  testing::TempDir dir;
  StagedOutputs out;
  out.add(dir.path() / "a", [](const std::filesystem::path& tmp) { std::ofstream(tmp) << "a"; });
  out.add(dir.path() / "b", [](const std::filesystem::path& tmp) {
    std::ofstream(tmp) << "b";
    throw WriteError(tmp.string() + ": write failed (disk full?)");
  });
  try {
    out.commit();
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "b").string() + ": write failed (disk full?)");
  }
  EXPECT_EQ(files_in(dir.path()), 0u);
}

TEST(SyncToDisk, SyncsAFileAndItsFolder) {
  testing::TempDir dir;
  const auto f = dir.write("x.txt", "x");
  EXPECT_NO_THROW(sync_to_disk(f));
  EXPECT_NO_THROW(sync_to_disk(dir.path()));
}

TEST(SyncToDisk, ARefusalNamesTheFile) {
  // /dev/null cannot be synchronised (EINVAL): the same path as a disk that refuses the data.
  EXPECT_THROW(
      {
        try {
          sync_to_disk("/dev/null");
        } catch (const WriteError& e) {
          EXPECT_NE(std::string(e.what()).find("/dev/null: failed to write to disk"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      WriteError);
  testing::TempDir dir;
  EXPECT_THROW(sync_to_disk(dir.path() / "absent"), WriteError);
}

}  // namespace
}  // namespace bfsph
