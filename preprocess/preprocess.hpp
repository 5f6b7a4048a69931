// bfsph-preprocess: case.toml + bed geometry → OUT/case.h5, case.resolved.toml, bottom.csv,
// initial.vtu. Every check runs before the first byte is written, and the outputs appear together.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "bed_profile.hpp"
#include "bfsph/bottom_spline.hpp"
#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"

namespace bfsph {

// Where the fitted bed departs from the input, and how steep and curved it is (over the domain).
struct BedReport {
  double max_deviation = 0, deviation_x = 0;
  double max_slope = 0, slope_x = 0;
  double max_curvature = 0, curvature_x = 0;
  double curvature_jump = 0;  // largest |Δh''| between neighbouring particle columns / max |h''|
  std::vector<std::string> warnings;
};

struct PreprocessResult {
  CaseConfig config;
  BedProfile profile;
  BedReport bed;
  CaseData data;
  double water_area = 0;
  double seeded_volume = 0;  // of the fluid particles: the water the solver gets
  int wall_layers = 0;
  std::vector<std::string> warnings;  // of the seeding (the bed's are in `bed`)
};

// The whole stage except writing; throws InputError for any bad input.
PreprocessResult preprocess(const std::filesystem::path& case_file,
                            const std::vector<std::string>& overrides = {});
// Writes the four outputs into `out_dir` (created if needed), all or none, holding the folder's
// lock. A run already in `out_dir` is kept if it is a run of the new case too (the same
// run_identity: only [time] or the postprocess's tables changed), else its results are removed
// first. Returns a report line saying which ("" if the folder held no run).
std::string write_outputs(const PreprocessResult& result, const std::filesystem::path& out_dir);
void print_report(const PreprocessResult& result, std::ostream& os);

BedReport check_bed(const BedProfile& profile, const CubicSpline& bed, const CaseConfig& config);

}  // namespace bfsph
