#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bed_profile.hpp"
#include "bfsph/error.hpp"

namespace bfsph {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  bool separator_seen = false;
  for (char c : line) {
    if (c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r') {
      if (!current.empty()) fields.push_back(current);
      // Two commas in a row mean an empty field, which is malformed for numbers.
      if (current.empty() && (c == ',' || c == ';') && separator_seen) fields.push_back("");
      separator_seen = c == ',' || c == ';';
      current.clear();
      continue;
    }
    separator_seen = false;
    current += c;
  }
  if (!current.empty()) fields.push_back(current);
  return fields;
}

bool parse_number(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

BedProfile read_profile_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the bed profile");
  return parse_profile_table(in, file.string());
}

BedProfile parse_profile_table(std::istream& in, const std::string& name) {
  BedProfile profile;
  std::string line;
  int number = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = name + ":" + std::to_string(number);
    // A spreadsheet's "CSV UTF-8" begins with a byte-order mark: left in place, it made the first
    // line unparsable, and a first line of numbers was then dropped as if it were the header.
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    auto fields = split_fields(line);
    if (fields.empty()) continue;
    double x = 0, z = 0;
    const bool ok = fields.size() == 2 && parse_number(fields[0], x) && parse_number(fields[1], z);
    if (!ok) {
      // The header: the first line, and names only (a line holding a number is data).
      const bool names_only = std::none_of(fields.begin(), fields.end(), [](const auto& f) {
        double dummy;
        return parse_number(f, dummy);
      });
      if (header_allowed && names_only) {
        header_allowed = false;
        continue;
      }
      // Fields past the second were ignored: "0,0;0,3" (decimal commas) read as a flat bed.
      throw InputError(where + ": expected two numbers \"x, z\" (metres), got \"" + line + "\"" +
                       (fields.size() > 2 ? " (" + std::to_string(fields.size()) +
                                                " fields; decimal commas are not read: write "
                                                "0.5, not 0,5)"
                                          : ""));
    }
    header_allowed = false;
    if (!std::isfinite(x) || !std::isfinite(z))
      throw InputError(where + ": non-finite value (NaN or Inf) in the bed profile");
    profile.x.push_back(x);
    profile.z.push_back(z);
    profile.origin.push_back(where);
  }
  if (profile.x.size() < 2)
    throw InputError(name + ": the bed profile needs at least two points, found " +
                     std::to_string(profile.x.size()));
  return profile;
}

void require_function_of_x(const BedProfile& p) {
  // Points closer than this are one point: 1e-310 apart (a sub-normal spacing) made the spline
  // non-finite, which CGAL then met as a floating-point exception (SIGFPE).
  const double length = p.x.empty() ? 0 : p.x.back() - p.x.front();
  const double min_spacing = 1e-9 * std::max(std::abs(length), 1e-300);
  for (std::size_t k = 1; k < p.x.size(); ++k) {
    if (p.x[k] > p.x[k - 1] && !(p.x[k] - p.x[k - 1] >= min_spacing)) {
      std::ostringstream os;
      os << p.origin[k] << ": the bed point x = " << p.x[k] << " lies " << p.x[k] - p.x[k - 1]
         << " m from the previous one, closer than 1e-9 of the bed's length (" << length
         << " m); merge the two points";
      throw InputError(os.str());
    }
    if (p.x[k] > p.x[k - 1]) continue;
    const char* what = p.x[k] == p.x[k - 1] ? "a vertical segment" : "an overhang";
    throw InputError(p.origin[k] + ": the bed is not a function of x (" + what + "): point (" +
                     std::to_string(p.x[k]) + ", " + std::to_string(p.z[k]) +
                     ") does not lie to the right of the previous point (" +
                     std::to_string(p.x[k - 1]) + ", " + std::to_string(p.z[k - 1]) + ")");
  }
}

bool is_cad_file(const std::filesystem::path& file) {
  auto ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".geo" || ext == ".step" || ext == ".stp" || ext == ".brep" || ext == ".iges" ||
         ext == ".igs" || ext == ".msh";
}

BedProfile read_bed_profile(const std::filesystem::path& file, const std::string& group,
                            double sample_spacing) {
  auto ext = file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError(file.string() + ": no such bed file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(file.string() + ": is not a regular file (a folder, FIFO or device)");
  BedProfile profile;
  if (ext == ".csv" || ext == ".txt" || ext == ".dat" || ext == ".xy" || ext == ".xyz")
    profile = read_profile_table(file);
  else if (is_cad_file(file))
    profile = read_cad_bed(file, group, sample_spacing);
  else
    throw InputError(file.string() + ": unsupported bed file extension \"" + ext +
                     "\" (profiles: .csv .txt .dat .xy; CAD: .geo .step .stp .brep .iges .igs "
                     ".msh)");
  require_function_of_x(profile);
  return profile;
}

}  // namespace bfsph
