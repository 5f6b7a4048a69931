// bfsph-solve OUT [--threads N] [--restart] [--max-steps N]
#include <sched.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <thread>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/folder_lock.hpp"
#include "bfsph/run_folder.hpp"
#include "bfsph/version.hpp"
#include "io/signals.hpp"
#include "solver.hpp"

namespace {

// --threads 0 would silently mean "all cores" and --max-steps 0 one step: counts must be >= 1.
// Text that is not a number is left to the conversion, which names it.
CLI::Validator at_least_one() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), value);
        // 99999999999999999999 fits no count: it was accepted.
        if (err == std::errc::result_out_of_range) return "too large: " + text;
        if (err != std::errc() || end != text.data() + text.size() || value >= 1) return {};
        return "must be at least 1, got " + text;
      },
      "INT >= 1");
}

// The cores this process may run on (its affinity mask: taskset, a container's or a batch job's
// CPU set), not the machine's: OpenMP's default of every core oversubscribed a job given two of
// them.
unsigned available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

// --threads 100000 crashed in OpenMP (thread creation failed) and 30000 on 2 cores ran 10^4
// times slower without a word: at most 4 threads per core.
unsigned max_threads() {
  return 4 * available_cores();
}

CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long value = 0;
        const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (err != std::errc() || end != text.data() + text.size() || value <= max_threads())
          return {};
        return "at most " + std::to_string(max_threads()) + " (4 per core of this machine's " +
               std::to_string(max_threads() / 4) + "), got " + text;
      },
      "INT <= 4 per core");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bfsph-solve: stabilized ISPH with SPH(2) in bottom-fitted coordinates"};
  bfsph::solver::SolveOptions options;
  std::string out_dir;
  app.add_option("out", out_dir, "folder written by bfsph-preprocess (holds case.h5)")->required();
  app.add_option("--threads", options.threads,
                 "OpenMP threads (default: one per core available to the process, " +
                     std::to_string(available_cores()) + " here)")
      ->check(at_least_one())
      ->check(thread_count());
  app.add_flag("--restart", options.restart, "continue from OUT/checkpoint.h5");
  app.add_option("--max-steps", options.max_steps,
                 "stop after this many steps, writing a checkpoint (for chunked runs and tests)")
      ->check(at_least_one());
  app.add_flag("--quiet", options.quiet, "no progress line and no timing table");
  // One line, like every other error of the command (CLI11's default adds a second).
  app.set_version_flag("--version", bfsph::version_line("bfsph-solve"));
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "error: " + std::string(e.what()) + " (see --help)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0. Every command-line error exits 2, whatever its kind (CLI11's
    // own codes were 104 to 106 by kind): 1 is bad input, 2 a usage error, 3 a failed run.
    return app.exit(e) == 0 ? 0 : 2;
  }
  options.out_dir = out_dir;
  // OMP_NUM_THREADS, where a user or a batch script set it, has the last word over the default.
  if (options.threads == 0 && !std::getenv("OMP_NUM_THREADS"))
    options.threads = static_cast<int>(available_cores());
  try {
    if (!std::filesystem::is_directory(options.out_dir))
      throw bfsph::InputError(
          out_dir +
          (std::filesystem::exists(options.out_dir) ? ": not a folder" : ": no such folder") +
          " (bfsph-preprocess CASE -o OUT writes it)");
    // Before anything in OUT is read or written: a second solver would remove the first one's
    // temporaries and interleave its outputs with them.
    const auto lock = bfsph::FolderLock::acquire(options.out_dir, "solved");
    bfsph::require_snapshot_folder(options.out_dir);
    auto data = bfsph::read_case_file(options.out_dir / "case.h5");
    if (options.restart) {
      // Checked before anything is written (solve.log included): a checkpoint or run.h5 of
      // another case (case.h5 preprocessed again with another g, rho, dx...) would continue
      // under the new physics. Only [time] may change between the parts of a run.
      namespace io = bfsph;
      const auto identity = bfsph::run_identity(data);
      const auto case_file = options.out_dir / "case.h5";
      const auto checkpoint = io::checkpoint_path(options.out_dir);
      io::require_same_run(
          checkpoint,
          io::read_run_identity(checkpoint, io::checkpoint_format, io::checkpoint_version),
          case_file, identity);
      const auto run_file = io::run_file_path(options.out_dir);
      io::require_same_run(run_file, io::check_run_file(options.out_dir), case_file, identity);
    }
    const auto config = bfsph::parse_case_text(data.resolved_toml, out_dir + "/case.h5:/case",
                                               options.out_dir, false);
    bfsph::solver::Solver solver(config, std::move(data), options);
    const auto outcome = solver.run();
    if (outcome == bfsph::solver::RunOutcome::interrupted && bfsph::solver::stop_requested())
      return 128 + bfsph::solver::stop_signal();
    return 0;
  } catch (const bfsph::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const bfsph::RunError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
