// OUT/case.h5: what the preprocessor hands the solver (docs/file-formats.md).
//   /            attributes format = "bfsph-case", version, dx, n_fluid, n_wall, n_dummy
//   /case        resolved case TOML (text)
//   /bottom/{x, h_input, h, dh, d2h}            dense samples, for plots and checks
//   /bottom/spline/{knots, values, moments}      the C² spline itself (CubicSpline::from_moments)
//   /particles/{id, kind, xi, zeta, x, y, u, v, p, volume}  initial particles; kind 0 fluid,
//                1 wall, 2 dummy
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "bfsph/bottom_spline.hpp"
#include "bfsph/particles.hpp"

namespace bfsph {

inline constexpr const char* case_file_format = "bfsph-case";
inline constexpr std::int64_t case_file_version = 1;

struct BottomSamples {
  std::vector<double> x, h_input, h, dh, d2h;
};

struct CaseData {
  std::string resolved_toml;
  double dx = 0;
  CubicSpline bottom;
  BottomSamples samples;
  Particles particles;
};

// Written under a temporary name and renamed when complete.
void write_case_file(const std::filesystem::path& path, const CaseData& data);
// Writes to `path` as it is, for callers that stage several outputs together.
void write_case_file_direct(const std::filesystem::path& path, const CaseData& data);
// Throws InputError naming the file for a missing, truncated, foreign or wrong-version file.
CaseData read_case_file(const std::filesystem::path& path);

// The file names bfsph-preprocess writes into OUT: case.h5, case.resolved.toml, bottom.csv,
// initial.vtu (for sweeping the temporaries of a killed preprocessor).
bool is_preprocess_output(std::string_view name);

// The identity of a run of this case: a hash (16 hex digits) of everything the solver's results
// depend on but time — the resolved case text without its comments, its [time] table and the
// tables only the postprocess reads ([case], [[gauge]], [[probe]], [[reference]], [[plot]]), dx,
// the bed spline and every particle array. bfsph-solve writes it into run.h5, the checkpoint and
// every snapshot; --restart and bfsph-postprocess refuse files whose identity differs from
// case.h5's, so results of two cases are never mixed, while a case preprocessed again with another
// time.end continues its run.
std::string run_identity(const CaseData& data);

}  // namespace bfsph
