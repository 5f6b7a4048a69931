#include "io/phase_timers.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace bfsph::solver {

PhaseTimers::ScopedPhase::ScopedPhase(ScopedPhase&& other) noexcept
    : timers_(other.timers_), phase_(other.phase_), id_(other.id_), start_(other.start_) {
  other.timers_ = nullptr;
}

void PhaseTimers::ScopedPhase::stop() {
  if (!timers_) return;
  timers_->seconds_[phase_] += std::chrono::duration<double>(Clock::now() - start_).count();
  timers_->note_peak(timers_->innermost_open());
  timers_->close(id_);
  timers_ = nullptr;
}

std::size_t PhaseTimers::index(std::string_view phase) {
  for (std::size_t k = 0; k < phase_names.size(); ++k)
    if (phase_names[k] == phase) return k;
  throw std::invalid_argument("PhaseTimers: unknown phase \"" + std::string(phase) + "\"");
}

PhaseTimers::ScopedPhase PhaseTimers::scope(std::string_view phase) {
  const auto k = index(phase);
  note_peak(innermost_open());  // a rise since the last check belongs to the scope it happened in
  if (depth_ == open_.size()) open_.resize(std::max<std::size_t>(8, 2 * depth_));
  open_[depth_++] = {++next_id_, k};
  return ScopedPhase(this, k, next_id_);
}

std::size_t PhaseTimers::innermost_open() const {
  return depth_ > 0 ? open_[depth_ - 1].second : phase_names.size() - 1;
}

void PhaseTimers::close(std::uint64_t id) {
  const auto end = open_.begin() + static_cast<std::ptrdiff_t>(depth_);
  const auto at = std::find_if(open_.begin(), end, [id](const auto& e) { return e.first == id; });
  if (at == end) return;
  std::rotate(at, at + 1, end);
  --depth_;
}

void PhaseTimers::track_peak(std::int64_t (*peak)()) {
  peak_ = peak;
  peak_at_start_ = last_peak_ = peak ? peak() : 0;
  peak_raises_.fill(0);
}

void PhaseTimers::note_peak(std::size_t phase) {
  if (!peak_) return;
  const auto now = peak_();
  if (now > last_peak_) peak_raises_[phase] += now - last_peak_;
  last_peak_ = std::max(last_peak_, now);
}

std::vector<std::int64_t> PhaseTimers::peak_raises() const {
  return {peak_raises_.begin(), peak_raises_.end()};
}

void PhaseTimers::add(std::string_view phase, double seconds) {
  seconds_[index(phase)] += seconds;
}

void PhaseTimers::start_steps() {
  step_start_ = Clock::now();
  seconds_at_step_end_ = seconds_;
}

void PhaseTimers::end_step() {
  const auto now = Clock::now();
  step_wall_seconds_.push_back(std::chrono::duration<double>(now - step_start_).count());
  step_start_ = now;
  for (std::size_t k = 0; k < phase_names.size(); ++k) {
    step_seconds_[k].push_back(seconds_[k] - seconds_at_step_end_[k]);
    seconds_at_step_end_[k] = seconds_[k];
  }
}

double PhaseTimers::seconds(std::string_view phase) const {
  return seconds_[index(phase)];
}

double PhaseTimers::total_seconds() const {
  return std::accumulate(seconds_.begin(), seconds_.end(), 0.0);
}

std::vector<std::string> PhaseTimers::names() const {
  return {phase_names.begin(), phase_names.end()};
}

std::vector<double> PhaseTimers::seconds() const {
  return {seconds_.begin(), seconds_.end()};
}

void PhaseTimers::report(std::ostream& os) const {
  const double total = total_seconds();
  constexpr double mib = 1 << 20;
  char line[128];
  std::snprintf(line, sizeof line, "%-14s %12s %8s%s\n", "phase", "seconds", "share",
                peak_ ? "  peak raise [MiB]" : "");
  os << line;
  for (std::size_t k = 0; k < phase_names.size(); ++k) {
    const double share = total > 0 ? 100 * seconds_[k] / total : 0;
    std::snprintf(line, sizeof line, "%-14s %12.3f %7.1f%%", std::string(phase_names[k]).c_str(),
                  seconds_[k], share);
    os << line;
    if (peak_) {
      std::snprintf(line, sizeof line, " %17.1f", static_cast<double>(peak_raises_[k]) / mib);
      os << line;
    }
    os << "\n";
  }
  std::snprintf(line, sizeof line, "%-14s %12.3f %7.1f%%", "total", total, total > 0 ? 100.0 : 0);
  os << line;
  if (peak_) {
    std::snprintf(line, sizeof line, " %17.1f (peak %.1f MiB, %.1f before the first step)",
                  static_cast<double>(last_peak_ - peak_at_start_) / mib,
                  static_cast<double>(last_peak_) / mib, static_cast<double>(peak_at_start_) / mib);
    os << line;
  }
  os << "\n";
}

}  // namespace bfsph::solver
