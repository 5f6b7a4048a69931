// OUT/summary.json: what a run cost and how well it did, in one small file a script can read.
// Written with nlohmann::json, keys in a fixed order; NaN, infinite and missing values are null.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cavity.hpp"
#include "reference_data.hpp"

namespace bfsph::post {

// From OUT/run.h5. A run still going (or killed) has no end-of-run data yet: those stay empty.
struct RunInfo {
  std::string status;  // "completed" | "interrupted" | "failed: ..." | "running or killed" | ...
  std::optional<std::int64_t> steps;           // the run's last step, counted from step 0
  std::optional<std::int64_t> process_steps;   // steps of the last solve process (older: absent)
  std::optional<double> wall_seconds;          // of the last solve process
  std::optional<std::int64_t> peak_rss_bytes;  // absent in run files of older versions
  std::optional<double> ppe_solve_share;       // /timing ppe_solve over the sum of all phases
};

// Never throws: a missing or unreadable run.h5 gives status "no run.h5" / "unreadable run.h5".
RunInfo read_run_info(const std::filesystem::path& run_file);

// Depth, arrival and `comparison` are of the vol depth, `comparison_top` of the top depth
// (gauges.hpp).
struct GaugeResult {
  std::string name;
  double x = 0;
  double max_depth = 0;
  std::optional<double> arrival_sim;
  // Present when a gauge_depth reference is declared for this gauge.
  std::optional<std::string> reference_label, reference_file;
  Comparison comparison, comparison_top;
  std::optional<double> arrival_exp;
};

struct FrontResult {
  std::string label, file;
  Comparison comparison;  // of Z = front / L over T = t sqrt(2g/L)
};

struct SummaryData {
  std::string case_name;
  RunInfo run;
  std::size_t snapshots = 0;
  double first_time = 0, last_time = 0;
  std::size_t fluid_initial = 0, fluid_final = 0;  // case.h5, last snapshot
  // Mean over interior fluid particles of C_i / C0 − 1 (summation density), at the first snapshot
  // with free-surface flags and at the last one; empty when not computed.
  std::optional<double> density_error_first, density_error_last;
  std::vector<GaugeResult> gauges;
  std::optional<double> column_width;  // L of the front references
  std::vector<FrontResult> fronts;
  std::optional<CavityResult> cavity;  // closed domains (geometry.lid)
};

std::string summary_json(const SummaryData& data);

}  // namespace bfsph::post
