// The solver's result files (docs/file-formats.md), every one written under a temporary name and
// renamed when complete, so a killed run leaves each file whole or absent:
//   OUT/run.h5                      once at start; rewritten with the end-of-run data at the end
//   OUT/snapshots/snap_NNNNNN.h5    fluid particles at one output time, float32, deflated
//   OUT/checkpoint.h5               the full double-precision SolverState, for restart
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bfsph/bottom_spline.hpp"
#include "bfsph/case_file.hpp"
#include "solver_state.hpp"

namespace bfsph::solver {

inline constexpr const char* run_file_format = "bfsph-run";
inline constexpr const char* snapshot_format = "bfsph-snapshot";
inline constexpr const char* checkpoint_format = "bfsph-checkpoint";
inline constexpr std::int64_t run_file_version = 1;
inline constexpr std::int64_t snapshot_version = 1;
inline constexpr std::int64_t checkpoint_version = 1;

std::filesystem::path run_file_path(const std::filesystem::path& out_dir);
std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir);
std::filesystem::path snapshot_dir(const std::filesystem::path& out_dir);
// OUT/snapshots/snap_NNNNNN.h5 (at least six digits).
std::filesystem::path snapshot_path(const std::filesystem::path& out_dir, std::int64_t index);

// A run killed while writing (SIGKILL, power loss) leaves that file's temporary behind (see
// bfsph/atomic_file.hpp); a checkpoint's is full size. Removes every temporary of a solver output
// (.run.h5.tmp<pid>, .checkpoint.h5.tmp<pid>, snapshots/.snap_<digits>.h5.tmp<pid>) and of a
// killed preprocessor (.case.h5.tmp<pid>, ...; see is_preprocess_output) and returns how many.
// Only those names: a bfsph-postprocess writing into the same folder meanwhile keeps its
// temporaries.
std::size_t remove_stale_temporaries(const std::filesystem::path& out_dir);

// ---- run.h5 -------------------------------------------------------------------------------------

// Root attributes format, version, dx, threads, started (UTC ISO 8601), run_identity (of
// case_data); /case (resolved TOML);
// /bottom/{x,h,dh,d2h} and /bottom/spline/{knots,values,moments}; /walls/{id,xi,zeta,x,y,kind} for
// every non-fluid particle, with x = ξ and y = ζ + h(ξ).
void write_run_file(const std::filesystem::path& out_dir, const CaseData& case_data,
                    const std::string& resolved_toml, int threads);

// Reads OUT/run.h5 as finish_run_file will: throws InputError naming the file if it is missing,
// truncated, foreign or of another version. A restart checks it first, so that a damaged run.h5
// stops the restart at once instead of after the whole remaining run. Returns its run identity
// ("" for a file written before identities were kept).
std::string check_run_file(const std::filesystem::path& out_dir);

// The root attribute run_identity of a run.h5, snapshot or checkpoint ("" if it has none), after
// checking the file's format and version; throws InputError naming the file otherwise.
std::string read_run_identity(const std::filesystem::path& file, const char* format,
                              std::int64_t version);

// Throws InputError naming `file` and `case_file` unless `found` (the run identity in `file`)
// is `expected` (case_file's run_identity()): results of another case, or of the same case
// preprocessed again with other physics or particles.
void require_same_run(const std::filesystem::path& file, const std::string& found,
                      const std::filesystem::path& case_file, const std::string& expected);

// What a fresh (not --restart) solve removes before it starts: every snapshot (and snapshot
// temporary) in OUT/snapshots and OUT/checkpoint.h5, so that no result of an earlier run is
// taken for one of this run. Returns how many files were removed.
std::size_t clear_previous_run(const std::filesystem::path& out_dir);

// One monitor's series: a row per completed step, named columns with their units. run.h5 holds
// them as /monitors/<name>/<column> (float64, attribute "unit"), the checkpoint too, so that a
// restarted run continues them.
struct MonitorSeries {
  std::string name;
  std::vector<std::string> columns, units;
  std::vector<std::vector<double>> values;                 // by column
  std::vector<std::pair<std::string, double>> attributes;  // of the group (e.g. E(0) in J/m)
  std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

// Per-step history, one entry per completed step, all five arrays (and every monitor's columns)
// the same length.
struct StepLog {
  std::vector<std::int64_t> step;
  std::vector<double> time, dt;
  std::vector<std::int32_t> ppe_iterations;
  std::vector<double> ppe_residual;
  std::vector<MonitorSeries> monitors;

  void add(std::int64_t step_, double time_, double dt_, int ppe_iterations_, double ppe_residual_);
  std::size_t size() const { return step.size(); }
  StepLog first(std::size_t n) const;  // the first n entries
};

// One process of a run (a restarted run has several): run.h5 /monitors/processes.
struct ProcessRecord {
  std::int64_t start_step = 0, steps = 0, threads = 0;
  double start_time = 0, wall_seconds = 0;
  std::string started, version, commit, host;
};

// This process's record, begun now: start step and time, threads, UTC start, version, commit and
// host name.
ProcessRecord begin_process_record(std::int64_t start_step, double start_time, int threads);
// The records run.h5 holds ({} for none, or a run.h5 written before they were kept).
std::vector<ProcessRecord> read_process_records(const std::filesystem::path& out_dir);

struct RunSummary {
  std::int64_t steps = 0;            // the run's last step (a restarted run counts from step 0)
  std::int64_t process_steps = 0;    // the steps this process took (what wall_seconds timed)
  std::int64_t process_threads = 0;  // this process's (the root "threads" is the first process's)
  double end_time = 0;
  double wall_seconds = 0;                // this process's
  std::string status;                     // "completed" | "interrupted" | "failed: <cause>"
  std::vector<std::string> phase_names;   // e.g. PhaseTimers::names()
  std::vector<double> phase_seconds;      // e.g. PhaseTimers::seconds()
  std::int64_t peak_rss_bytes = 0;        // this process's peak resident set (peak_resident_bytes)
  std::int64_t peak_rss_start_bytes = 0;  // that peak before the first step (case, state, buffers)
  std::vector<std::int64_t> phase_peak_raise_bytes;  // PhaseTimers::peak_raises(), by phase_names
  std::vector<std::vector<double>> phase_step_seconds;  // PhaseTimers::step_seconds(), ditto
  std::vector<double> step_wall_seconds;                // PhaseTimers::step_wall_seconds()
  StepLog log;
  std::vector<ProcessRecord> processes;  // every process of the run so far, this one last
};

// Rewrites OUT/run.h5 (atomically) with what write_run_file put there plus attributes steps,
// process_steps, process_threads, end_time, wall_seconds, status, /timing/{names (newline-joined
// text), seconds, peak_rss_bytes, peak_rss_start_bytes, peak_raise_bytes (by name)},
// /timing/step_seconds/<name> and /timing/step_wall_seconds (this process's steps, if given) and
// /log/{step,time,dt,ppe_iterations,ppe_residual}. May be called more than once (e.g. at every
// checkpoint): each call replaces the previous end-of-run data. Throws RunError if run.h5 is
// missing or unreadable, or the summary's arrays disagree in length.
void finish_run_file(const std::filesystem::path& out_dir, const RunSummary& summary);

// ---- snapshots ----------------------------------------------------------------------------------

// Writes OUT/snapshots/snap_<state.output_index>.h5, creating the folder if needed: root
// attributes format, version, time, step, index, run_identity; for fluid particles only, id
// (int64), xi, zeta, x, y, u, v, p (float32, deflated) and free_surface (int32). state.free_surface
// is indexed like state.particles; an empty one is written as all zeros.
void write_snapshot(const std::filesystem::path& out_dir, const SolverState& state,
                    const CubicSpline& bottom);

struct Snapshot {
  std::string run_identity;  // "" in a file written before identities were kept
  double time = 0;
  std::int64_t step = 0;
  std::vector<std::int64_t> id;
  std::vector<double> xi, zeta, x, y, u, v, p;  // stored as float32
  std::vector<std::int32_t> free_surface;
  std::size_t size() const { return id.size(); }
};

// Throws InputError naming the file for a missing, truncated, foreign, wrong-version or
// inconsistent file.
Snapshot read_snapshot(const std::filesystem::path& path);

// Throws InputError naming OUT/snapshots if it exists and is not a folder (a run would fail
// on its first snapshot, and a postprocess would see none).
void require_snapshot_folder(const std::filesystem::path& out_dir);

// The snapshot files in OUT/snapshots in output order; temporary files (names beginning with '.')
// and anything not named snap_<digits>.h5 are ignored. Empty if the folder does not exist;
// require_snapshot_folder() first.
std::vector<std::filesystem::path> list_snapshots(const std::filesystem::path& out_dir);

// ---- checkpoint ---------------------------------------------------------------------------------

// Writes OUT/checkpoint.h5: every field of SolverState, all particles, full double precision, and
// the per-step log up to state.step (/log/..., as in run.h5), so that a run restarted after a kill
// still ends with the whole history in run.h5, not only that of its last part.
void write_checkpoint(const std::filesystem::path& out_dir, const SolverState& state,
                      const StepLog& log = {});

// Reads a checkpoint file back bit-identically. Throws InputError naming the file for a missing,
// truncated, foreign, wrong-version or inconsistent file.
SolverState read_checkpoint(const std::filesystem::path& path);

// The per-step log stored with a checkpoint; empty for a checkpoint without one. Throws
// InputError naming the file if its arrays disagree in length.
// `layout`: the monitors to read back (their names, columns and units; values ignored). A column
// the checkpoint lacks (written before that monitor existed) is NaN for its steps.
StepLog read_checkpoint_log(const std::filesystem::path& path,
                            const std::vector<MonitorSeries>& layout = {});

}  // namespace bfsph::solver
