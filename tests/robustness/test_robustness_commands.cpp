// Robustness of the real `bfsph-solve` and `bfsph-postprocess` commands (issue #7): damaged and
// wrong-version input files, a full disk, a run that stopped early or is still running, and bad
// command lines. The contract everywhere: one clear message naming the file or option, a non-zero
// exit, and whatever OUT held before left exactly as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/run_folder.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"

namespace bfsph::solver {
namespace {

namespace fs = std::filesystem;
using Run = testing::CommandRun;
using testing::quoted;
using testing::run_command;

const std::string solve_bin = BFSPH_SOLVE, post_bin = BFSPH_POSTPROCESS;

// bfsph-solve on OUT, quiet and on one thread, with further arguments (e.g. " --restart").
Run solve_one_thread(const fs::path& out, const std::string& args = "") {
  return run_command(solve_bin + " " + quoted(out) + " --quiet --threads 1" + args);
}

// Every regular file under `dir` with its bytes: "left exactly as it was" is equality of this.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = testing::read_file_bytes(e.path());
  return files;
}

void expect_same_contents(const std::map<std::string, std::string>& before,
                          const std::map<std::string, std::string>& after) {
  for (const auto& [name, bytes] : after) {
    const auto it = before.find(name);
    if (it == before.end())
      ADD_FAILURE() << "new file written: " << name;
    else if (it->second != bytes)
      ADD_FAILURE() << "file changed: " << name;
  }
  for (const auto& [name, bytes] : before)
    if (!after.count(name)) ADD_FAILURE() << "file removed: " << name;
}

void expect_one_line_naming(const Run& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  for (const auto& part : parts)
    EXPECT_NE(r.output.find(part), std::string::npos) << "expected \"" << part << "\" in:\n"
                                                      << r.output;
}

// A run that has taken steps also prints its progress line (plain with --quiet); its failure
// must still be one error line.
void expect_one_error_line_naming(const Run& r, const std::vector<std::string>& parts) {
  std::istringstream lines(r.output);
  std::vector<std::string> errors;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("error: ", 0) == 0) errors.push_back(line);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  for (const auto& part : parts)
    EXPECT_NE(errors[0].find(part), std::string::npos) << "expected \"" << part << "\" in:\n"
                                                       << errors[0];
}

std::string root_text(const fs::path& file, const std::string& key) {
  return H5File::open_read(file).attribute_text("/", key);
}

// A short dam break stopped after three steps by --max-steps: case.h5, run.h5 (status "stopped
// after --max-steps"), snapshots 0 (t = 0) and 1 (t = 0.01 s), checkpoint.h5 at step 3. A
// checkpoint after every step (checkpoint_interval is wall-clock seconds), so the full-disk tests
// meet the large checkpoint write on their first step.
void make_stopped_run(const fs::path& out) {
  const auto case_file = fs::path(BFSPH_GEOMETRIES) / "dam_break_flat" / "case.toml";
  const auto pre = run_command(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) +
                               " --set particles.dx=0.0073 --set time.end=0.03"
                               " --set time.output_interval=0.01"
                               " --set time.checkpoint_interval=0 -o " +
                               quoted(out));
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto r = solve_one_thread(out, " --max-steps 3");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(list_snapshots(out).size(), 2u);
  ASSERT_TRUE(fs::is_regular_file(checkpoint_path(out)));
}

// The same run continued to its end (0.03 s: four snapshots).
void make_completed_run(const fs::path& out) {
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto r = solve_one_thread(out, " --restart");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(list_snapshots(out).size(), 4u);
}

// ---- 1. damaged and wrong-version files --------------------------------------------------------

enum class Damage {
  truncated,
  garbage,
  garbage_after_signature,
  foreign,
  future_version,
  variable_length_text,  // /case rewritten by h5py, whose strings are variable-length by default
  format_array,          // the format attribute an array of 4000 strings
};

const char* damage_name(Damage d) {
  switch (d) {
    case Damage::truncated:
      return "truncated";
    case Damage::garbage:
      return "garbage";
    case Damage::garbage_after_signature:
      return "garbage after an HDF5 signature";
    case Damage::foreign:
      return "another bfsph file";
    case Damage::future_version:
      return "version 99";
    case Damage::variable_length_text:
      return "/case a variable-length string";
    case Damage::format_array:
      return "format an array of strings";
  }
  return "?";
}

// `foreign` puts case.h5 in the file's place (case.h5 itself gets run.h5): a valid HDF5 file of
// the wrong kind. `future_version` rewrites the root attribute with h5py, as a newer bfsph would
// have written it; the text damages are what editing a file with h5py gives.
void damage(const fs::path& out, const fs::path& file, Damage d) {
  switch (d) {
    case Damage::truncated:
      fs::resize_file(file, fs::file_size(file) / 2);
      break;
    case Damage::garbage:
    case Damage::garbage_after_signature: {
      std::mt19937 random(7);
      std::string bytes(8192, '\0');
      for (auto& c : bytes) c = static_cast<char>(random());
      if (d == Damage::garbage_after_signature) bytes.replace(0, 8, "\x89HDF\r\n\x1a\n", 8);
      std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
      break;
    }
    case Damage::foreign:
      fs::copy_file(file.filename() == "case.h5" ? run_file_path(out) : out / "case.h5", file,
                    fs::copy_options::overwrite_existing);
      break;
    case Damage::future_version:
    case Damage::variable_length_text:
    case Damage::format_array: {
      const char* edit = d == Damage::future_version ? "h.attrs[\"version\"] = np.int64(99)"
                         : d == Damage::variable_length_text
                             ? "t = h[\"case\"][()].decode(); del h[\"case\"]; h[\"case\"] = t"
                             : "h.attrs.create(\"format\", np.array([h.attrs[\"format\"]] * 4000))";
      const auto r = run_command(
          "/usr/bin/python3 -c 'import sys, h5py, numpy as np; "
          "h = h5py.File(sys.argv[1], \"r+\"); " +
          std::string(edit) + "' " + quoted(file));
      ASSERT_EQ(r.status, 0) << r.output;
      break;
    }
  }
}

struct DamagedInput {
  const char* file;  // relative to OUT
  Damage damage;
  const char* command;  // "solve", "restart" or "postprocess"
  const char* message;  // besides the file's path
};

// Existing tests cover a truncated case.h5 for bfsph-solve and bfsph-postprocess
// (tests/solver/solve, tests/postprocess) and every damage of a checkpoint at the library level
// (tests/solver/io); these are the command-level rest.
const DamagedInput damaged_inputs[] = {
    {"case.h5", Damage::garbage, "solve", "not an HDF5 file"},
    {"case.h5", Damage::garbage_after_signature, "solve", ""},
    {"case.h5", Damage::foreign, "solve", "expected \"bfsph-case\""},
    {"case.h5", Damage::future_version, "solve", "version 99"},
    {"case.h5", Damage::truncated, "restart", ""},
    {"checkpoint.h5", Damage::truncated, "restart", ""},
    {"checkpoint.h5", Damage::garbage, "restart", "not an HDF5 file"},
    {"checkpoint.h5", Damage::garbage_after_signature, "restart", ""},
    {"checkpoint.h5", Damage::foreign, "restart", "expected \"bfsph-checkpoint\""},
    {"checkpoint.h5", Damage::future_version, "restart", "version 99"},
    {"run.h5", Damage::truncated, "restart", ""},
    {"run.h5", Damage::garbage, "restart", "not an HDF5 file"},
    {"run.h5", Damage::foreign, "restart", "expected \"bfsph-run\""},
    {"run.h5", Damage::future_version, "restart", "version 99"},
    {"case.h5", Damage::garbage, "postprocess", "not an HDF5 file"},
    {"case.h5", Damage::future_version, "postprocess", "version 99"},
    {"run.h5", Damage::truncated, "postprocess", ""},
    {"run.h5", Damage::garbage, "postprocess", "not an HDF5 file"},
    {"run.h5", Damage::foreign, "postprocess", "expected \"bfsph-run\""},
    {"run.h5", Damage::future_version, "postprocess", "version 99"},
    {"snapshots/snap_000001.h5", Damage::truncated, "postprocess", ""},
    {"snapshots/snap_000001.h5", Damage::garbage, "postprocess", "not an HDF5 file"},
    {"snapshots/snap_000001.h5", Damage::foreign, "postprocess", "expected \"bfsph-snapshot\""},
    {"snapshots/snap_000001.h5", Damage::future_version, "postprocess", "version 99"},
    // Text of another kind than bfsph writes overflowed the heap (abort) or the stack (SIGSEGV).
    {"case.h5", Damage::variable_length_text, "solve", "dataset /case is a variable-length string"},
    {"case.h5", Damage::format_array, "solve", "attribute /:format is an array of 4000 strings"},
    {"case.h5", Damage::variable_length_text, "postprocess", "dataset /case is a variable-length"},
    {"checkpoint.h5", Damage::format_array, "restart", "attribute /:format is an array of 4000"},
    {"run.h5", Damage::variable_length_text, "restart", "dataset /case is a variable-length"},
    {"run.h5", Damage::format_array, "postprocess", "attribute /:format is an array of 4000"},
    {"snapshots/snap_000001.h5", Damage::format_array, "postprocess", "attribute /:format is an"},
};

// One table, one test: the stopped run is made once and copied per entry (ctest runs each test
// in its own process, and preprocess + solve are the expensive part).
TEST(DamagedInput, FailsWithOneLineNamingTheFileAndChangesNothing) {
  testing::TempDir dir;
  const auto base = dir.path() / "base";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(base));
  int k = 0;
  for (const auto& bad : damaged_inputs) {
    SCOPED_TRACE(std::string(bad.command) + " with " + bad.file + " " + damage_name(bad.damage));
    const auto out = dir.path() / ("out" + std::to_string(k++));
    fs::copy(base, out, fs::copy_options::recursive);
    ASSERT_NO_FATAL_FAILURE(damage(out, out / bad.file, bad.damage));
    const auto before = contents(out);
    const std::string command = bad.command;
    const auto r = command == "postprocess"
                       ? run_command(post_bin + " " + quoted(out) + " --no-plots")
                       : run_command(solve_bin + " " + quoted(out) + " --quiet --threads 1" +
                                     (command == "restart" ? " --restart" : ""));
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / bad.file).string(), bad.message});
    expect_same_contents(before, contents(out));
    fs::remove_all(out);
  }
}

// ---- 2. a full disk ----------------------------------------------------------------------------

// The command under a file-size limit of `kib` KiB; SIGXFSZ ignored, so that write() fails with
// EFBIG as on a full disk instead of killing the process.
Run solve_with_file_limit(const fs::path& out, std::uintmax_t kib, const std::string& args) {
  return run_command("bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; exec " +
                     solve_bin + " " + quoted(out) + " --quiet --threads 1 " + args + "\"");
}

std::uintmax_t kib_above(std::uintmax_t bytes) {
  return bytes / 1024 + 1;
}

void expect_no_temporary_files(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary file left: " << e.path();
}

TEST(FullDisk, FirstCheckpointThatDoesNotFitStopsTheRunAndKeepsTheSnapshot) {
  // Room for run.h5 and the snapshot of t = 0, not for the checkpoint after the first step.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto first_snapshot = read_snapshot(snapshot_path(out, 0));
  // Slack for run.h5, rewritten with a longer status than the stopped run's.
  const auto limit =
      kib_above(std::max(fs::file_size(run_file_path(out)), fs::file_size(snapshot_path(out, 0)))) +
      4;
  ASSERT_LT(limit * 1024, fs::file_size(checkpoint_path(out)));
  fs::remove_all(snapshot_dir(out));
  fs::remove(checkpoint_path(out));
  fs::remove(run_file_path(out));

  const auto r = solve_with_file_limit(out, limit, "");
  EXPECT_EQ(r.status, 3) << r.output;  // a run error, not a crash (it was SIGSEGV, 139)
  expect_one_error_line_naming(r, {checkpoint_path(out).string() + ": ", "disk full"});
  EXPECT_FALSE(fs::exists(checkpoint_path(out)));
  ASSERT_EQ(list_snapshots(out).size(), 1u);
  // The same values as the first run's (not the same bytes: HDF5 stores object times).
  const auto again = read_snapshot(snapshot_path(out, 0));
  EXPECT_EQ(again.time, first_snapshot.time);
  EXPECT_EQ(again.id, first_snapshot.id);
  EXPECT_EQ(again.x, first_snapshot.x);
  EXPECT_EQ(again.p, first_snapshot.p);
  const auto status = root_text(run_file_path(out), "status");
  EXPECT_EQ(status.rfind("failed: ", 0), 0u) << status;
  EXPECT_NE(status.find("disk full"), std::string::npos) << status;
  expect_no_temporary_files(out);
}

TEST(FullDisk, RunFileThatDoesNotFitStopsBeforeAnyOutput) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  fs::remove_all(snapshot_dir(out));
  fs::remove(checkpoint_path(out));
  fs::remove(run_file_path(out));
  const auto r = solve_with_file_limit(out, 8, "");
  EXPECT_EQ(r.status, 3) << r.output;
  expect_one_error_line_naming(r, {run_file_path(out).string() + ": ", "disk full"});
  EXPECT_FALSE(fs::exists(run_file_path(out)));
  EXPECT_TRUE(list_snapshots(out).empty());
  expect_no_temporary_files(out);
}

TEST(FullDisk, RestartOnAFullDiskKeepsEveryEarlierFileAndCanBeRepeated) {
  // The disk fills during a restart: the snapshots and the checkpoint already there must stay
  // bit for bit, and once there is room again the same restart completes.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto before = contents(out);
  const auto r = solve_with_file_limit(out, 24, "--restart");
  EXPECT_EQ(r.status, 3) << r.output;
  expect_one_error_line_naming(r, {"disk full"});
  for (const auto& name :
       {std::string("checkpoint.h5"), std::string("case.h5"),
        std::string("snapshots/snap_000000.h5"), std::string("snapshots/snap_000001.h5")})
    EXPECT_TRUE(testing::read_file_bytes(out / name) == before.at(name)) << name << " changed";
  for (const auto& p : list_snapshots(out)) EXPECT_NO_THROW(read_snapshot(p)) << p;
  expect_no_temporary_files(out);

  const auto again = solve_one_thread(out, " --restart");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(root_text(run_file_path(out), "status"), "completed");
  EXPECT_EQ(list_snapshots(out).size(), 4u);
}

// ---- 3. postprocessing a run that stopped early or is still running ---------------------------

std::string summary_text(const fs::path& out) {
  return testing::read_file_bytes(out / "summary.json");
}

TEST(PartialRun, PostprocessingARunStoppedByMaxStepsUsesItsSnapshots) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto r = run_command(post_bin + " " + quoted(out) + " --no-plots");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 snapshots: 2 .vtu written"), std::string::npos) << r.output;
  const auto summary = summary_text(out);
  EXPECT_NE(summary.find("\"status\": \"stopped after --max-steps\""), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"snapshots\": 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\": 3"), std::string::npos) << summary;
  EXPECT_TRUE(fs::is_regular_file(out / "vtk" / "particles_000001.vtu"));
}

TEST(PartialRun, PostprocessingARunWithoutFinalStatusUsesItsSnapshots) {
  // What a killed or still-running solver leaves: run.h5 as written at the start (no status, no
  // log) and a snapshot temporary half written.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto data = read_case_file(out / "case.h5");
  write_run_file(out, data, data.resolved_toml, 1);
  dir.write("out/snapshots/.snap_000002.h5.tmp4242", "half a snapshot");
  const auto r = run_command(post_bin + " " + quoted(out) + " --no-plots");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 snapshots: 2 .vtu written"), std::string::npos) << r.output;
  const auto summary = summary_text(out);
  EXPECT_NE(summary.find("\"status\": \"running or killed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"snapshots\": 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\": null"), std::string::npos) << summary;
  EXPECT_TRUE(fs::is_regular_file(out / "vtk" / "particles_000001.vtu"));
  EXPECT_FALSE(fs::exists(out / "vtk" / "particles_000002.vtu")) << "the temporary was read";
}

// ---- 3b. one process at a time in a run folder ------------------------------------------------

// A solver started in the background on `out` (stderr to `log`); its pid.
pid_t start_solver(const fs::path& out, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stderr);
    (void)f;
    execl(solve_bin.c_str(), solve_bin.c_str(), out.c_str(), "--quiet", "--threads", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

bool wait_for(const fs::path& file) {
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(file))
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(60))
      return false;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return true;
}

TEST(LiveFolder, ASecondSolveOrAPreprocessIsRefusedAndTouchesNothing) {
  // A second solver on a folder being solved removed the live run's temporaries (the first run
  // then died on its checkpoint) or wrote its outputs between the first one's. It must be refused
  // in one line naming the folder and the holder before it reads or removes anything.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  const auto case_file = fs::path(BFSPH_GEOMETRIES) / "dam_break_flat" / "case.toml";
  const auto pre = run_command(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) +
                               " --set particles.dx=0.0073 --set time.end=5"
                               " --set time.checkpoint_interval=0 -o " +
                               quoted(out));
  ASSERT_EQ(pre.status, 0) << pre.output;
  const auto case_bytes = testing::read_file_bytes(out / "case.h5");
  const pid_t first = start_solver(out, dir.path() / "first.log");
  ASSERT_GT(first, 0);
  ASSERT_TRUE(wait_for(snapshot_path(out, 1)))
      << testing::read_file_bytes(dir.path() / "first.log");
  // What a second solver would sweep as a killed run's temporary: it must stay.
  const auto bait = out / ".checkpoint.h5.tmp999999999";
  dir.write("out/.checkpoint.h5.tmp999999999", "a temporary of a live writer");
  const std::string holder = out.string() + " is being solved by pid " + std::to_string(first);

  const auto second = solve_one_thread(out);
  EXPECT_EQ(second.status, 1) << second.output;
  expect_one_line_naming(second, {holder});
  const auto restart = solve_one_thread(out, " --restart");
  EXPECT_EQ(restart.status, 1) << restart.output;
  expect_one_line_naming(restart, {holder});
  const auto again = run_command(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) +
                                 " --set particles.dx=0.01 -o " + quoted(out));
  EXPECT_EQ(again.status, 1) << again.output;
  expect_one_line_naming(again, {holder});
  EXPECT_TRUE(fs::exists(bait));
  EXPECT_EQ(testing::read_file_bytes(out / "case.h5"), case_bytes);
  // Only the first run ever started in the folder: run.h5 (written at its start) has no record
  // of a process that has finished, and none of a second.
  EXPECT_TRUE(read_process_records(out).empty());

  // SIGKILL leaves no lock behind: the kernel releases it with the process.
  ASSERT_EQ(::kill(first, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  const auto after = run_command(solve_bin + " " + quoted(out) + " --quiet --threads 1 --restart" +
                                 " --max-steps 1");
  EXPECT_EQ(after.status, 0) << after.output;
  EXPECT_FALSE(fs::exists(bait)) << "a run after the kill sweeps its temporaries";
  EXPECT_FALSE(fs::exists(out / ".lock")) << "a run that ended removes its lock file";
}

// ---- 3c. results of two cases are never mixed --------------------------------------------------

Run preprocess_dam_break(const fs::path& out, const std::string& sets) {
  const auto case_file = fs::path(BFSPH_GEOMETRIES) / "dam_break_flat" / "case.toml";
  return run_command(std::string(BFSPH_PREPROCESS) + " " + quoted(case_file) +
                     " --set particles.dx=0.0073 --set time.end=0.03"
                     " --set time.output_interval=0.01 --set time.checkpoint_interval=0 " +
                     sets + " -o " + quoted(out));
}

TEST(MixedResults, PreprocessingAnotherCaseRemovesTheOldRunAndNothingElse) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  ASSERT_EQ(run_command(post_bin + " " + quoted(out) + " --no-plots").status, 0);
  dir.write("out/notes.txt", "the user's own file\n");
  dir.write("out/snapshots/README", "and one among the snapshots\n");
  const auto r = preprocess_dam_break(out, "--set physics.g=30.0");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("removed "), std::string::npos) << r.output;
  std::set<std::string> left;
  for (const auto& [name, bytes] : contents(out)) left.insert(name);
  EXPECT_EQ(left, (std::set<std::string>{"bottom.csv", "case.h5", "case.resolved.toml",
                                         "initial.vtu", "notes.txt", "snapshots/README"}));
}

TEST(MixedResults, PreprocessingWithAnotherEndKeepsTheRunForARestart) {
  // Only [time] changed: the run is still a run of this case, and --restart continues it.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto r = preprocess_dam_break(out, "--set time.end=0.04");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("kept the results"), std::string::npos) << r.output;
  EXPECT_EQ(list_snapshots(out).size(), 2u);
  const auto again = solve_one_thread(out, " --restart");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(root_text(run_file_path(out), "status"), "completed");
}

TEST(MixedResults, ARestartToALaterEndWritesItsSnapshotsAndStopsAtTheEnd) {
  // A completed run's checkpoint holds end + 1 as its next output time: continued to a later
  // time.end, it wrote no snapshot and stepped past the new end (0.1042 s for 0.1).
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_completed_run(out));
  ASSERT_EQ(preprocess_dam_break(out, "--set time.end=0.05").status, 0);
  const auto r = solve_one_thread(out, " --restart");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto snapshots = list_snapshots(out);
  ASSERT_EQ(snapshots.size(), 6u);
  for (std::size_t k = 0; k < snapshots.size(); ++k)
    EXPECT_NEAR(read_snapshot(snapshots[k]).time, 0.01 * static_cast<double>(k), 1e-12) << k;
  const auto run = H5File::open_read(run_file_path(out));
  EXPECT_NEAR(run.attribute_double("/", "end_time"), 0.05, 1e-12);
  EXPECT_EQ(run.attribute_text("/", "status"), "completed");
}

TEST(MixedResults, AFreshSolveRemovesTheSnapshotsAndCheckpointOfAnEarlierRun) {
  // A fresh run writing fewer snapshots than the last one had them presented as its own.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_completed_run(out));
  const auto fresh = solve_one_thread(out, " --max-steps 1");
  ASSERT_EQ(fresh.status, 0) << fresh.output;
  EXPECT_EQ(list_snapshots(out).size(), 1u);
  EXPECT_LE(read_checkpoint(checkpoint_path(out)).step, 1);  // not the earlier run's (step 8)
  const auto post = run_command(post_bin + " " + quoted(out) + " --no-plots");
  ASSERT_EQ(post.status, 0) << post.output;
  EXPECT_NE(summary_text(out).find("\"snapshots\": 1,"), std::string::npos) << summary_text(out);
}

TEST(MixedResults, RestartUnderChangedGravityAndDensityIsRefusedNamingBothFiles) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto kept = dir.path() / "kept";
  fs::create_directories(kept);
  for (const char* f : {"checkpoint.h5", "run.h5"}) fs::copy(out / f, kept / f);
  ASSERT_EQ(preprocess_dam_break(out, "--set physics.g=30.0 --set physics.rho=500.0").status, 0);
  // The old run's files put back, as a user copying them in would.
  for (const char* f : {"checkpoint.h5", "run.h5"})
    fs::copy(kept / f, out / f, fs::copy_options::overwrite_existing);
  const auto before = contents(out);
  const auto r = solve_one_thread(out, " --restart");
  EXPECT_EQ(r.status, 1) << r.output;
  expect_one_line_naming(r, {checkpoint_path(out).string() + ": belongs to a run of another case",
                             (out / "case.h5").string()});
  expect_same_contents(before, contents(out));
}

TEST(MixedResults, PostprocessRefusesSnapshotsOfAnotherCaseNamingBothFiles) {
  // Snapshots of a run at dx = 0.0073 next to a case.h5 of dx = 0.0146: the gauges would read
  // the depth of one particle set as the other's.
  testing::TempDir dir;
  const auto out = dir.path() / "out", other = dir.path() / "other";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  ASSERT_EQ(preprocess_dam_break(other, "--set particles.dx=0.0146").status, 0);
  fs::copy(snapshot_dir(out), snapshot_dir(other));
  auto before = contents(other);
  auto r = run_command(post_bin + " " + quoted(other) + " --no-plots");
  EXPECT_EQ(r.status, 1) << r.output;
  expect_one_line_naming(r, {snapshot_path(other, 0).string() + ": belongs to a run of another",
                             (other / "case.h5").string()});
  expect_same_contents(before, contents(other));
  // And a run.h5 of the other run.
  fs::remove_all(snapshot_dir(other));
  fs::copy(run_file_path(out), run_file_path(other));
  before = contents(other);
  r = run_command(post_bin + " " + quoted(other) + " --no-plots");
  EXPECT_EQ(r.status, 1) << r.output;
  expect_one_line_naming(r, {run_file_path(other).string() + ": belongs to a run of another",
                             (other / "case.h5").string()});
  expect_same_contents(before, contents(other));
}

// ---- 3d. messages that name the real cause ------------------------------------------------------

Run h5py(const fs::path& file, const std::string& edit) {
  return run_command("/usr/bin/python3 -c 'import sys, h5py; h = h5py.File(sys.argv[1], \"r+\"); " +
                     edit + "' " + quoted(file));
}

TEST(Messages, NameTheRealCauseOfAnUnreadableInput) {
  testing::TempDir dir;
  const auto base = dir.path() / "base";
  ASSERT_EQ(preprocess_dam_break(base, "").status, 0);
  const auto solve_in = [&](const fs::path& out, const std::string& args) {
    return run_command(solve_bin + " " + quoted(out) + " --quiet --threads 1 " + args);
  };
  int k = 0;
  const auto fresh = [&] {
    const auto out = dir.path() / ("out" + std::to_string(k++));
    fs::copy(base, out, fs::copy_options::recursive);
    return out;
  };
  {
    // Held open for writing by h5py: locked, not "corrupted?".
    const auto out = fresh();
    const auto ready = dir.path() / "ready";
    const auto holder = run_command(
        "(/usr/bin/python3 -c 'import sys, time, h5py; f = h5py.File(sys.argv[1], \"r+\"); "
        "open(sys.argv[2], \"w\").close(); time.sleep(20)' " +
        quoted(out / "case.h5") + " " + quoted(ready) + " >/dev/null 2>&1 & echo $!)");
    ASSERT_TRUE(wait_for(ready));
    const auto r = solve_in(out, "");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / "case.h5").string() + ": is open for writing in another"});
    run_command("kill " + holder.output);
  }
  {
    const auto out = fresh();
    fs::remove(out / "case.h5");
    fs::create_directory(out / "case.h5");
    const auto r = solve_in(out, "");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / "case.h5").string() + ": is a folder, not an HDF5 file"});
  }
  {
    const auto out = fresh();
    ASSERT_EQ(run_command("mkfifo " + quoted(out / "checkpoint.h5")).status, 0);
    const auto r = solve_in(out, "--restart");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / "checkpoint.h5").string() + ": is not a regular file"});
  }
  {
    // A file in place of the snapshots' folder: a raw filesystem error (exit 2) at the first
    // snapshot of a restart, and "no snapshots yet" with exit 0 from the postprocess.
    const auto out = fresh();
    dir.write(fs::relative(out / "snapshots", dir.path()).string(), "not a folder\n");
    const auto before = contents(out);
    for (const auto& r : {solve_in(out, "--restart"), solve_in(out, ""),
                          run_command(post_bin + " " + quoted(out) + " --no-plots")}) {
      EXPECT_EQ(r.status, 1) << r.output;
      expect_one_line_naming(r, {(out / "snapshots").string() + ": is not a folder"});
    }
    expect_same_contents(before, contents(out));
  }
  {
    // A NaN position stopped the run in the neighbour search, naming no file; kind 7 passed.
    auto out = fresh();
    ASSERT_EQ(h5py(out / "case.h5", "h[\"particles/xi\"][5] = float(\"nan\")").status, 0);
    auto r = solve_in(out, "");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / "case.h5").string() + ": /particles/xi[5] (particle id 5)"
                                                            " is not finite"});
    EXPECT_FALSE(fs::exists(run_file_path(out)));
    out = fresh();
    ASSERT_EQ(h5py(out / "case.h5", "h[\"particles/kind\"][3] = 7").status, 0);
    r = solve_in(out, "");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(r, {(out / "case.h5").string() + ": /particles/kind[3]", "is 7"});
  }
}

// ---- 3e. checksums
// ---------------------------------------------------------------------------------

// Flips bit `bit` of element `index` of a 1-D float64 dataset in the file's bytes, below HDF5.
void flip_bit(const fs::path& file, const std::string& dataset, int index, int bit) {
  const auto r = run_command(
      "/usr/bin/python3 -c 'import sys, h5py\n"
      "with h5py.File(sys.argv[1], \"r\") as h:\n"
      "    d = h[sys.argv[2]]\n"
      "    assert d.chunks is not None and d.compression is None, \"not a plain chunked set\"\n"
      "    at = d.id.get_chunk_info(0).byte_offset + 8 * int(sys.argv[3]) + int(sys.argv[4]) // 8\n"
      "with open(sys.argv[1], \"r+b\") as f:\n"
      "    f.seek(at); b = f.read(1); f.seek(at)\n"
      "    f.write(bytes([b[0] ^ (1 << (int(sys.argv[4]) % 8))]))' " +
      quoted(file) + " " + dataset + " " + std::to_string(index) + " " + std::to_string(bit));
  ASSERT_EQ(r.status, 0) << r.output;
}

TEST(Checksums, AFlippedBitInACheckpointOrSnapshotIsNamed) {
  // One mantissa bit of a fluid particle's zeta went unnoticed (the restart completed 2.4e-4 m
  // off), an exponent bit read as a blow-up at step 0.
  testing::TempDir dir;
  const auto base = dir.path() / "base";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(base));
  for (const int bit : {3, 60}) {  // a low mantissa bit, an exponent bit
    SCOPED_TRACE("bit " + std::to_string(bit));
    const auto out = dir.path() / ("out" + std::to_string(bit));
    fs::copy(base, out, fs::copy_options::recursive);
    ASSERT_NO_FATAL_FAILURE(flip_bit(checkpoint_path(out), "/particles/zeta", 100, bit));
    const auto before = contents(out);
    const auto r = solve_one_thread(out, " --restart");
    EXPECT_EQ(r.status, 1) << r.output;
    expect_one_line_naming(
        r, {checkpoint_path(out).string() + ": cannot read dataset /particles/zeta (corrupted: its "
                                            "checksum does not match the data)"});
    expect_same_contents(before, contents(out));
  }
  const auto out = dir.path() / "snap";
  fs::copy(base, out, fs::copy_options::recursive);
  ASSERT_NO_FATAL_FAILURE(flip_bit(snapshot_path(out, 1), "/id", 7, 2));
  const auto r = run_command(post_bin + " " + quoted(out) + " --no-plots");
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(snapshot_path(out, 1).string() +
                          ": cannot read dataset /id (corrupted: its checksum"),
            std::string::npos)
      << r.output;
}

TEST(KilledPreprocess, ItsTemporariesAreSweptByTheNextPreprocessOrSolve) {
  // 26 full-size temporaries piled up over 37 preprocesses killed at random; only the
  // postprocess swept them.
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_EQ(preprocess_dam_break(out, "").status, 0);
  const std::vector<std::string> left = {".case.h5.tmp4194301", ".bottom.csv.tmp4194302",
                                         ".case.resolved.toml.tmp4194303", ".initial.vtu.tmp1"};
  const auto leave = [&] {
    for (const auto& name : left) dir.write("out/" + name, "half written\n");
  };
  leave();
  dir.write("out/.notes.txt.tmp7", "not a bfsph temporary\n");
  ASSERT_EQ(preprocess_dam_break(out, "").status, 0);
  for (const auto& name : left) EXPECT_FALSE(fs::exists(out / name)) << name;
  leave();
  const auto r = solve_one_thread(out, " --max-steps 1");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const auto& name : left) EXPECT_FALSE(fs::exists(out / name)) << name;
  EXPECT_TRUE(fs::exists(out / ".notes.txt.tmp7"));
}

// ---- 3f. structure-aware mutants of every bfsph file ------------------------------------------

// Valid HDF5 files with datasets and attributes of the wrong shape, type, length or kind
// (tests/robustness/h5_mutants.py): every reader must accept them or throw an InputError naming
// the file, never crash, hang or throw anything else.
TEST(Mutants, EveryReaderRefusesAWrongShapeTypeOrStringInOneMessage) {
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  ASSERT_NO_FATAL_FAILURE(make_stopped_run(out));
  const auto script =
      fs::path(BFSPH_GEOMETRIES).parent_path() / "tests" / "robustness" / "h5_mutants.py";
  struct Target {
    fs::path base;
    std::function<void(const fs::path&)> read;
  };
  const std::vector<Target> targets = {
      {out / "case.h5",
       [](const fs::path& p) {
         const auto data = read_case_file(p);
         parse_case_text(data.resolved_toml, p.string() + ":/case", p.parent_path(), false);
         run_identity(data);
       }},
      {checkpoint_path(out),
       [](const fs::path& p) {
         read_checkpoint(p);
         read_checkpoint_log(p);
         read_run_identity(p, checkpoint_format, checkpoint_version);
       }},
      {snapshot_path(out, 1), [](const fs::path& p) { read_snapshot(p); }},
      {run_file_path(out),
       [](const fs::path& p) {
         const auto folder = p.parent_path() / ("run_" + p.stem().string());
         fs::create_directories(folder);
         fs::copy_file(p, run_file_path(folder), fs::copy_options::overwrite_existing);
         check_run_file(folder);
       }},
  };
  int seed = 1;
  for (const auto& target : targets) {
    const auto mutants = dir.path() / ("mutants_" + std::to_string(seed));
    fs::create_directories(mutants);
    const auto made = run_command("/usr/bin/python3 " + quoted(script) + " " + quoted(target.base) +
                                  " " + quoted(mutants) + " 40 " + std::to_string(seed++));
    ASSERT_EQ(made.status, 0) << made.output;
    std::istringstream lines(made.output);
    for (std::string line; std::getline(lines, line);) {
      const auto tab = line.find('\t');
      const fs::path mutant = line.substr(0, tab);
      SCOPED_TRACE(mutant.filename().string() + " of " + target.base.filename().string() + ": " +
                   line.substr(tab + 1));
      try {
        target.read(mutant);
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(mutant.stem().string()), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
      }
    }
  }
}

// ---- 4. bad command lines ----------------------------------------------------------------------

struct BadCommandLine {
  const char* name;
  const char* command;  // "solve" or "postprocess"
  const char* args;     // "%OUT%" is replaced by an existing folder
  const char* message;
};

const BadCommandLine bad_command_lines[] = {
    {"solve_missing_folder", "solve", "%OUT%/nope", "nope: no such folder"},
    {"solve_file_not_folder", "solve", "%OUT%/notes.txt", "notes.txt: not a folder"},
    {"solve_folder_without_case", "solve", "%OUT%", "case.h5: no such file"},
    {"solve_threads_zero", "solve", "%OUT% --threads 0", "--threads: must be at least 1, got 0"},
    {"solve_threads_negative", "solve", "%OUT% --threads -2", "--threads: must be at least 1"},
    {"solve_threads_text", "solve", "%OUT% --threads many", "--threads"},
    // Thread creation failed in OpenMP (SIGSEGV); 4 per core is the most.
    {"solve_threads_huge", "solve", "%OUT% --threads 100000", "--threads: at most "},
    {"solve_max_steps_zero", "solve", "%OUT% --max-steps 0", "--max-steps: must be at least 1"},
    {"solve_max_steps_huge", "solve", "%OUT% --max-steps 99999999999999999999",
     "--max-steps: too large"},
    {"solve_unknown_option", "solve", "%OUT% --bogus", "--bogus"},
    {"solve_no_folder", "solve", "--quiet", "out is required"},
    {"solve_two_folders", "solve", "%OUT% %OUT%", "not expected"},
    {"post_file_not_folder", "postprocess", "%OUT%/notes.txt", "notes.txt: no such run folder"},
    {"post_unknown_option", "postprocess", "%OUT% --bogus", "--bogus"},
    {"post_plot_times_text", "postprocess", "%OUT% --plot-times 0.1,soon", "--plot-times"},
    {"post_plot_times_nan", "postprocess", "%OUT% --plot-times 0.1,nan",
     "--plot-times: not a time (finite, at least 0): nan"},
    {"post_plot_times_negative", "postprocess", "%OUT% --plot-times -1", "--plot-times: not a"},
    {"post_no_folder", "postprocess", "--no-plots", "out is required"},
    {"post_two_folders", "postprocess", "%OUT% %OUT%", "not expected"},
};

void PrintTo(const BadCommandLine& bad, std::ostream* os) {
  *os << bad.name;
}

class BadCommandLineCase : public ::testing::TestWithParam<BadCommandLine> {};

TEST_P(BadCommandLineCase, FailsWithOneClearMessageAndWritesNothing) {
  const auto& bad = GetParam();
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  dir.write("out/notes.txt", "not a run folder\n");
  std::string args = bad.args;
  for (auto at = args.find("%OUT%"); at != std::string::npos; at = args.find("%OUT%"))
    args.replace(at, 5, out.string());
  const auto before = contents(out);
  const auto r =
      run_command((std::string(bad.command) == "solve" ? solve_bin : post_bin) + " " + args);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_LT(r.status, 128) << "killed by a signal:\n" << r.output;
  expect_one_line_naming(r, {bad.message});
  expect_same_contents(before, contents(out));
  EXPECT_FALSE(fs::exists(out / "nope"));
}

INSTANTIATE_TEST_SUITE_P(Commands, BadCommandLineCase, ::testing::ValuesIn(bad_command_lines),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BadCommandLine, EveryUsageErrorExitsWithTwo) {
  // The same class of error exited 1, 2, 104 (a conversion) or 105 (a validation).
  testing::TempDir dir;
  const auto out = dir.path() / "out";
  fs::create_directories(out);
  const std::string o = " " + quoted(out);
  for (const auto& command :
       {solve_bin + o + " --threads 0", solve_bin + o + " --threads many",
        solve_bin + o + " --bogus", solve_bin + " --quiet", solve_bin + o + o,
        solve_bin + o + " --max-steps 99999999999999999999", post_bin + o + " --plot-times nan",
        post_bin + o + " --plot-times soon", post_bin + " --no-plots",
        std::string(BFSPH_PREPROCESS) + " --bogus", std::string(BFSPH_PREPROCESS) + " case.toml"}) {
    const auto r = run_command(command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.output;
  }
}

}  // namespace
}  // namespace bfsph::solver
