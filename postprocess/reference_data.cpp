#include "reference_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include "bfsph/error.hpp"

namespace bfsph::post {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  return out;
}

bool parse_number(const std::string& s, double& value) {
  if (s.empty()) return false;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(value);
}

// Calls row(fields, where) for each line of a comma-separated file that is not blank or a '#'
// comment, where = "file:line: "; reading stops when row returns false.
template <class Row>
void for_each_row(const std::filesystem::path& file, const std::string& what, Row&& row) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open " + what);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    if (!row(split_fields(line), file.string() + ":" + std::to_string(number) + ": ")) return;
  }
}

}  // namespace

Series read_reference_csv(const std::filesystem::path& file, const std::string& t_column,
                          const std::string& value_column) {
  std::vector<std::pair<double, double>> rows;
  bool header_seen = false;
  for_each_row(
      file, "reference data",
      [&](const std::vector<std::string>& fields, const std::string& where) {
        if (!header_seen) {
          if (fields.size() != 2 || fields[0] != t_column || fields[1] != value_column)
            throw InputError(where + "expected the header \"" + t_column + "," + value_column +
                             "\"");
          header_seen = true;
          return true;
        }
        double t = 0, v = 0;
        if (fields.size() != 2 || !parse_number(fields[0], t) || !parse_number(fields[1], v))
          throw InputError(where + "expected two numbers");
        rows.emplace_back(t, v);
        return true;
      });
  if (rows.empty()) throw InputError(file.string() + ": no data rows");
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  Series s;
  for (const auto& [t, v] : rows) {
    s.t.push_back(t);
    s.value.push_back(v);
  }
  return s;
}

double interpolate(const Series& s, double t) {
  if (t <= s.t.front()) return s.value.front();
  if (t >= s.t.back()) return s.value.back();
  const auto k =
      static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin());
  const double t0 = s.t[k - 1], t1 = s.t[k];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
  return (1 - w) * s.value[k - 1] + w * s.value[k];
}

Comparison compare(const Series& simulated, const Series& measured) {
  Comparison c;
  double sum = 0, sum_sq = 0;
  if (!simulated.empty())
    for (std::size_t k = 0; k < measured.size(); ++k) {
      const double t = measured.t[k];
      if (t < simulated.t.front() || t > simulated.t.back()) continue;
      const double d = interpolate(simulated, t) - measured.value[k];
      sum += d;
      sum_sq += d * d;
      ++c.points;
    }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto n = static_cast<double>(c.points);
  c.rmse = c.points ? std::sqrt(sum_sq / n) : nan;
  c.mean_diff = c.points ? sum / n : nan;
  return c;
}

std::optional<double> arrival_time(const Series& s, double threshold) {
  if (s.empty() || s.value.front() > threshold) return std::nullopt;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s.value[k] > threshold) {
      const double v0 = s.value[k - 1], v1 = s.value[k];
      const double w = (threshold - v0) / (v1 - v0);
      return s.t[k - 1] + w * (s.t[k] - s.t[k - 1]);
    }
  return std::nullopt;
}

std::optional<CavityTable> read_cavity_table(const std::filesystem::path& file,
                                             const std::string& coordinate,
                                             const std::string& quantity, double re) {
  CavityTable t;
  t.file = file.string();
  std::size_t column = 0;
  bool header_seen = false, no_column = false;
  for_each_row(
      file, "the cavity reference table",
      [&](const std::vector<std::string>& fields, const std::string& where) {
        if (!header_seen) {
          if (fields.empty() || fields[0] != coordinate)
            throw InputError(where + "expected a header starting with \"" + coordinate + "\"");
          const std::string prefix = quantity + "_Re";
          for (std::size_t c = 1; c < fields.size(); ++c) {
            if (fields[c].rfind(prefix, 0) != 0) continue;
            const double n = std::strtod(fields[c].c_str() + prefix.size(), nullptr);
            if (n > 0 && std::abs(n - re) <= 0.01 * n) column = c;
          }
          no_column = column == 0;
          if (!no_column) t.column = fields[column];
          header_seen = true;
          return !no_column;
        }
        if (fields.size() <= column) throw InputError(where + "too few columns");
        char* end = nullptr;
        const double s = std::strtod(fields[0].c_str(), &end);
        const double v = std::strtod(fields[column].c_str(), nullptr);
        if (end == fields[0].c_str()) throw InputError(where + "expected numbers");
        t.s.push_back(s);
        t.value.push_back(v);
        return true;
      });
  if (no_column) return std::nullopt;
  if (t.s.empty()) throw InputError(file.string() + ": no data rows");
  return t;
}

}  // namespace bfsph::post
