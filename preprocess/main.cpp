// bfsph-preprocess CASE.toml -o OUT
// bfsph-preprocess --print-bed-extent BED [--bed-group NAME]   (used by `make new-case`)
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <iostream>

#include "bed_profile.hpp"
#include "bfsph/case_config.hpp"
#include "bfsph/error.hpp"
#include "bfsph/folder_lock.hpp"
#include "bfsph/version.hpp"
#include "preprocess.hpp"

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The x- and z-range of a bed file as the preprocessor reads it, before any case exists. A CAD
// bed is read twice: curve end points only (the x-range), then sampled at 1/4000 of it.
int print_bed_extent(const std::string& file, const std::string& group) {
  auto profile = bfsph::read_bed_profile(file, group, 1e30);
  if (bfsph::is_cad_file(file)) {
    const double length = profile.x.back() - profile.x.front();
    if (length > 0) profile = bfsph::read_bed_profile(file, group, length / 4000);
  }
  const auto [z_min, z_max] = std::minmax_element(profile.z.begin(), profile.z.end());
  std::cout << "x_min = " << shortest(profile.x.front())
            << "\nx_max = " << shortest(profile.x.back()) << "\nz_min = " << shortest(*z_min)
            << "\nz_max = " << shortest(*z_max) << "\npoints = " << profile.x.size() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bfsph-preprocess: bed geometry -> smooth h(x) -> particles in the (xi, zeta) plane"};
  std::string case_file, out_dir;
  bool list = false;
  std::vector<std::string> overrides;
  app.add_option("case", case_file, "case.toml");
  app.add_option("--set", overrides, "override a case key: section.key=value (TOML value)");
  app.add_option("-o,--output", out_dir, "output folder (created if needed)");
  app.add_flag("--list-parameters", list, "print every case key with type, default and doc");
  std::string extent_file, bed_group = "bottom";
  app.add_option("--print-bed-extent", extent_file,
                 "print a bed file's x_min, x_max, z_min, z_max and point count, then exit");
  app.add_option("--bed-group", bed_group, "with --print-bed-extent: the CAD physical group")
      ->capture_default_str();
  app.set_version_flag("--version", bfsph::version_line("bfsph-preprocess"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0. Every command-line error exits 2, whatever its kind (CLI11's
    // own codes were 104 to 106 by kind): 1 is bad input, 2 a usage error, 3 a failed run.
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (!extent_file.empty()) {
    try {
      return print_bed_extent(extent_file, bed_group);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  if (list) {
    bfsph::describe_parameters(std::cout);
    return 0;
  }
  if (case_file.empty() || out_dir.empty()) {
    std::cerr << "bfsph-preprocess: need CASE.toml and -o OUT (see --help)\n";
    return 2;
  }
  try {
    // Refused at once rather than after the seeding; write_outputs takes the lock itself.
    bfsph::FolderLock::require_free(out_dir);
    const auto result = bfsph::preprocess(case_file, overrides);
    for (const auto& w : result.bed.warnings) std::cerr << "warning: " << w << "\n";
    for (const auto& w : result.warnings) std::cerr << "warning: " << w << "\n";
    const auto note = bfsph::write_outputs(result, out_dir);
    bfsph::print_report(result, std::cout);
    if (!note.empty()) std::cout << note << "\n";
    std::cout << "  wrote " << out_dir
              << "/{case.h5, case.resolved.toml, bottom.csv, initial.vtu}\n";
    return 0;
  } catch (const bfsph::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
