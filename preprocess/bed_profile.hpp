// Bed import: a surveyed profile (CSV / whitespace table) or a gmsh-readable CAD model or mesh,
// both giving the same ordered polyline (x_k, z_k) for the same shape.
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace bfsph {

struct BedProfile {
  std::vector<double> x, z;
  std::vector<std::string> origin;  // "file:line" or "file: curve 3" per point, for messages
};

// Chooses the reader by extension. Throws InputError naming the file (and line, for tables).
BedProfile read_bed_profile(const std::filesystem::path& file, const std::string& group,
                            double sample_spacing);

// x, z in metres; separators comma, semicolon, tab or blanks; optional header; `#` comments.
BedProfile read_profile_table(const std::filesystem::path& file);
// The same from a stream; `name` stands for the file in messages ("name:line: ...").
BedProfile parse_profile_table(std::istream& in, const std::string& name);

// The curves of the physical group `group` (or, without it, the lower envelope of all curves),
// sampled along their parametrisation every `sample_spacing` metres. Models are drawn in the x-y
// plane with y up.
BedProfile read_cad_bed(const std::filesystem::path& file, const std::string& group,
                        double sample_spacing);

// The bed must be a function of x: throws InputError naming the first point where x does not
// increase (an overhang or a vertical segment).
void require_function_of_x(const BedProfile& profile);

bool is_cad_file(const std::filesystem::path& file);

// A .geo script (and every file it includes) before gmsh runs it: throws InputError naming the
// file and line of an Include cycle, a missing include, or a statement that acts outside the
// model (SystemCall, Save, Exit, Printf > file, ...).
void check_geo_script(const std::filesystem::path& file);

}  // namespace bfsph
