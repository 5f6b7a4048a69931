// Structure-aware libFuzzer harness for the CAD bed import (read_cad_bed through gmsh). The input
// is not the .geo text itself: gmsh is not instrumented, so random text would be fuzzing blind
// inside its parser, and a .geo can run shell commands (SystemCall) or exit the process. Instead
// the bytes become a model that gmsh's built-in kernel builds: points (coordinates from the input:
// duplicates, huge, tiny, vertical runs, in the x-z plane), curves through them (straight lines,
// splines, B-splines, in any order and direction, overlapping or disjoint), and physical curve
// groups named from the input. What the reader does with what gmsh returns is the target: the
// contract is a bed profile of at least two finite points (require_function_of_x accepts it or
// refuses it with an InputError) or an InputError naming the file in one line.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bed_profile.hpp"
#include "bfsph/error.hpp"

namespace fs = std::filesystem;

namespace {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool empty() const { return at >= size; }
  std::uint8_t next() { return at < size ? data[at++] : 0; }
};

// A coordinate: mostly small integers and fractions (so that curves meet and overlap), sometimes
// a value at the edges of what a double or a survey holds. Huge ones are rare: each curve is
// sampled with up to 2e6 points then, which is bounded but slow.
double coordinate(Bytes& in) {
  const std::uint8_t b = in.next();
  switch (b >> 5) {
    case 0:
      return 1e-9 * (b & 31);
    case 1:
      return (b & 31) >= 30 ? 1e12 * ((b & 1) - 0.5) : 10.0 * (b & 31);
    case 2:
      return -static_cast<double>(b & 31) / 8;
    default:
      return static_cast<double>(b & 31) / 4 + (b >> 5) - 3;
  }
}

std::string model_text(Bytes& in, double& spacing) {
  std::ostringstream geo;
  geo.precision(17);
  spacing = std::ldexp(1.0, -static_cast<int>(in.next() % 8));  // 1 m to 8 mm
  const int points = 2 + in.next() % 12;
  const bool xz_plane = in.next() % 8 == 0;
  for (int p = 1; p <= points; ++p) {
    const double x = coordinate(in), y = coordinate(in);
    geo << "Point(" << p << ") = {" << x << ", " << (xz_plane ? 0.0 : y) << ", "
        << (xz_plane ? y : 0.0) << "};\n";
  }
  const int curves = 1 + in.next() % 6;
  for (int c = 1; c <= curves; ++c) {
    const std::uint8_t kind = in.next();
    const int n = kind % 3 == 0 ? 2 : 2 + in.next() % 4;
    std::ostringstream list;
    int last = -1;
    bool repeated = false;
    for (int k = 0; k < n; ++k) {
      const int p = 1 + in.next() % points;
      repeated = repeated || p == last;
      list << (k ? ", " : "") << p;
      last = p;
    }
    // The built-in kernel refuses a curve through one point twice in a row at once (a message,
    // which is what read_cad_bed must pass on); both kinds of input are worth trying.
    if (repeated && kind & 64) continue;
    const char* type = kind % 3 == 0 ? "Line" : kind % 3 == 1 ? "Spline" : "BSpline";
    geo << type << "(" << c << ") = {" << list.str() << "};\n";
  }
  const int groups = in.next() % 3;
  for (int g = 0; g < groups; ++g) {
    const std::uint8_t b = in.next();
    const std::string name = b % 2 ? "bed" : b % 4 == 0 ? "wall" : "";
    std::ostringstream members;
    for (int c = 1, k = 0; c <= curves; ++c)
      if (in.next() % 2) members << (k++ ? ", " : "") << c;
    geo << "Physical Curve(\"" << name << "\", " << 10 + g << ") = {" << members.str() << "};\n";
  }
  return geo.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  double spacing = 1;
  const std::string text = model_text(in, spacing);
  static const fs::path file =
      fs::temp_directory_path() / ("bfsph-fuzz-cad-" + std::to_string(getpid()) + ".geo");
  {
    std::ofstream out(file, std::ios::trunc);
    out << text;
  }
  bfsph::BedProfile profile;
  try {
    profile = bfsph::read_cad_bed(file, "bed", spacing);
  } catch (const bfsph::InputError& e) {
    const std::string what = e.what();
    if (what.find(file.filename().string()) == std::string::npos) {
      std::fprintf(stderr, "message does not name the file: %s\n--- model:\n%s", e.what(),
                   text.c_str());
      std::abort();
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n--- model:\n%s", e.what(), text.c_str());
    std::abort();
  }
  if (profile.x.size() < 2 || profile.z.size() != profile.x.size() ||
      profile.origin.size() != profile.x.size()) {
    std::fprintf(stderr, "profile of %zu points\n--- model:\n%s", profile.x.size(), text.c_str());
    std::abort();
  }
  for (std::size_t k = 0; k < profile.x.size(); ++k)
    if (!std::isfinite(profile.x[k]) || !std::isfinite(profile.z[k])) {
      std::fprintf(stderr, "non-finite point %zu\n--- model:\n%s", k, text.c_str());
      std::abort();
    }
  try {
    bfsph::require_function_of_x(profile);
  } catch (const bfsph::InputError&) {
  }
  return 0;
}
