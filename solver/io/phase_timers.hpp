// Wall-clock time per solver phase (after CabanaPD's timers): the run report and run.h5 say where
// the time went, e.g. the share spent in the pressure solve; and, once track_peak() is on, which
// phase raised the process's peak memory (what to shrink to fit a finer dx in the same RAM).
//
//   PhaseTimers timers;
//   timers.track_peak(peak_resident_bytes);            // optional
//   { auto t = timers.scope("ppe_solve"); solve(); }   // adds the scope's duration
//   timers.report(std::cout);
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bfsph::solver {

class PhaseTimers {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::array<std::string_view, 7> phase_names = {
      "neighbours", "operators", "ppe_assembly", "ppe_solve", "shifting", "output", "other"};

  // Adds the time from construction to stop() or destruction to its phase. Phases do not nest:
  // an inner scope's time is counted in both phases (a peak raise only in the innermost open
  // one, whatever order the scopes stop in).
  class ScopedPhase {
   public:
    ScopedPhase(ScopedPhase&& other) noexcept;
    ScopedPhase(const ScopedPhase&) = delete;
    ScopedPhase& operator=(const ScopedPhase&) = delete;
    ScopedPhase& operator=(ScopedPhase&&) = delete;
    ~ScopedPhase() { stop(); }
    void stop();

   private:
    friend class PhaseTimers;
    ScopedPhase(PhaseTimers* timers, std::size_t phase, std::uint64_t id)
        : timers_(timers), phase_(phase), id_(id), start_(Clock::now()) {}
    PhaseTimers* timers_;
    std::size_t phase_;
    std::uint64_t id_;  // its entry among the timers' open scopes
    Clock::time_point start_;
  };

  // Throws std::invalid_argument for a name not in phase_names (a typo should not time nothing).
  [[nodiscard]] ScopedPhase scope(std::string_view phase);
  void add(std::string_view phase, double seconds);

  double seconds(std::string_view phase) const;
  double total_seconds() const;
  std::vector<std::string> names() const;  // in phase_names order
  std::vector<double> seconds() const;     // same order as names()

  // Per-step series. start_steps() marks the start of the first step; each end_step() closes one:
  // every phase's step_seconds() gains the time the phase took since the last end_step() (or
  // start_steps()), and step_wall_seconds() the wall time in between, phases or not. A benchmark
  // can then leave out a process's first step (which allocates and first touches every buffer)
  // from one run, instead of differencing two runs of which that step is the noisiest part.
  void start_steps();
  void end_step();
  // Per phase (names() order), one entry per end_step().
  const std::vector<std::vector<double>>& step_seconds() const { return step_seconds_; }
  const std::vector<double>& step_wall_seconds() const { return step_wall_seconds_; }

  // From now on, `peak` (bytes, never decreasing, e.g. peak_resident_bytes) is read at the start
  // and end of every scope: a rise inside a scope is its phase's, a rise between scopes "other"'s.
  void track_peak(std::int64_t (*peak)());
  std::int64_t peak_at_start() const { return peak_at_start_; }  // when track_peak was called
  std::vector<std::int64_t> peak_raises() const;                 // same order as names()

  // Table of phase, seconds and share of the total (and the peak raise, if tracked).
  void report(std::ostream& os) const;

 private:
  static std::size_t index(std::string_view phase);
  void note_peak(std::size_t phase);
  std::size_t innermost_open() const;  // the phase of the last scope still open, else "other"
  void close(std::uint64_t id);
  std::array<double, phase_names.size()> seconds_{};
  std::array<double, phase_names.size()> seconds_at_step_end_{};
  std::vector<std::vector<double>> step_seconds_ =
      std::vector<std::vector<double>>(phase_names.size());
  std::vector<double> step_wall_seconds_;
  Clock::time_point step_start_ = Clock::now();
  std::int64_t (*peak_)() = nullptr;
  std::int64_t peak_at_start_ = 0, last_peak_ = 0;
  // The open scopes (id, phase), oldest first; scopes of the solver nest at most 2 deep.
  std::vector<std::pair<std::uint64_t, std::size_t>> open_ =
      std::vector<std::pair<std::uint64_t, std::size_t>>(8);
  std::size_t depth_ = 0;
  std::uint64_t next_id_ = 0;
  std::array<std::int64_t, phase_names.size()> peak_raises_{};
};

using ScopedPhase = PhaseTimers::ScopedPhase;

}  // namespace bfsph::solver
