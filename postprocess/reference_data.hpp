// Measured time series declared by [[reference]] entries, and how a simulated series is scored
// against them.
//   gauge_depth:    CSV with header t_s,depth_m (m over s)
//   front_position: CSV with header T,Z (T = t sqrt(2g/L), Z = front / L; L the initial column
//   width)
//   cavity_u, cavity_v: Ghia-style tables, `y,u_Re<N>,...` and `x,v_Re<N>,...`
// Digitised curves often list points out of time order; rows are sorted by time on reading.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bfsph::post {

// A time series sorted by t (ties keep file order).
struct Series {
  std::vector<double> t, value;
  std::size_t size() const { return t.size(); }
  bool empty() const { return t.empty(); }
};

// Reads a two-column CSV whose header names `t_column` and `value_column` (in that order; blanks
// around names ignored, '#' starts a comment). Throws InputError naming file:line.
Series read_reference_csv(const std::filesystem::path& file, const std::string& t_column,
                          const std::string& value_column);

// Linear interpolation of a sorted series at t in [t.front(), t.back()].
double interpolate(const Series& s, double t);

struct Comparison {
  std::size_t points = 0;  // measured points inside the simulated time range
  double rmse = 0;         // sqrt(mean (sim − measured)²); NaN when points == 0
  double mean_diff = 0;    // mean (sim − measured); NaN when points == 0
};

// The simulated series interpolated onto the measured times that lie within the simulated range.
Comparison compare(const Series& simulated, const Series& measured);

// The first time the series rises above `threshold`, linearly interpolated between the sample at
// or below it and the first one above it. Empty when it never rises above it, or when it is above
// from its first sample on (already wet: there is no arrival to time).
std::optional<double> arrival_time(const Series& s, double threshold);

// One column of a Ghia table: coordinate s (y/L or x/L) and value (u/U or v/U).
struct CavityTable {
  std::string file, column;
  std::vector<double> s, value;
};

// Reads a comma-separated table with '#' comments whose header is `coordinate,<quantity>_Re<N>,...`
// and keeps the column whose N is within 1 % of `re`. Empty when no column matches; InputError
// naming file:line for a malformed file.
std::optional<CavityTable> read_cavity_table(const std::filesystem::path& file,
                                             const std::string& coordinate,
                                             const std::string& quantity, double re);

}  // namespace bfsph::post
