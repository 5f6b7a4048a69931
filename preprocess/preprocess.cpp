#include "preprocess.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "bed_smoothing.hpp"
#include "bfsph/atomic_file.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/folder_lock.hpp"
#include "bfsph/vtk_particles.hpp"
#include "reference_data.hpp"
#include "seeding.hpp"
#include "water_regions.hpp"

namespace bfsph {

namespace {

// The seeded water may differ from the regions' area by this fraction before the preprocessor
// warns: the cases of geometries/ differ by 0.13 % at most (cadam_long, dx = 0.04), and a
// region thinner than the spacing by tens of per cent.
constexpr double seeded_volume_tolerance = 0.02;

int wall_layers(const CaseConfig& c) {
  if (c.particles.wall_layers > 0) return c.particles.wall_layers;
  return static_cast<int>(std::ceil(c.support_radius() / c.particles.dx - 1e-9));
}

// Spacing of the fine grid the spline and the samples live on.
double fine_spacing(const CaseConfig& c) {
  double ds = c.particles.dx / 4;
  if (c.geometry.smoothing_length > 0) ds = std::min(ds, c.geometry.smoothing_length / 8);
  const double length = c.geometry.x_max - c.geometry.x_min;
  return std::max(ds, length / 2e6);
}

void require_coverage(const BedProfile& p, const CaseConfig& c) {
  const double tol = 1e-9 * std::max(1.0, c.geometry.x_max - c.geometry.x_min);
  if (p.x.front() > c.geometry.x_min + tol || p.x.back() < c.geometry.x_max - tol) {
    std::ostringstream os;
    os << c.geometry.bottom.string() << ": the bed covers x in [" << p.x.front() << ", "
       << p.x.back() << "] but the domain is [" << c.geometry.x_min << ", " << c.geometry.x_max
       << "] (geometry.x_min, geometry.x_max)";
    throw InputError(os.str());
  }
}

BottomSamples sample_bed(const BedProfile& profile, const CubicSpline& bed, const CaseConfig& c) {
  BottomSamples s;
  const double ds = fine_spacing(c);
  const auto n = static_cast<std::size_t>(std::ceil((c.geometry.x_max - c.geometry.x_min) / ds));
  for (std::size_t k = 0; k <= n; ++k) {
    const double x = c.geometry.x_min + (c.geometry.x_max - c.geometry.x_min) *
                                            static_cast<double>(k) / static_cast<double>(n);
    const auto b = bed(x);
    s.x.push_back(x);
    s.h_input.push_back(profile_value(profile, x));
    s.h.push_back(b.h);
    s.dh.push_back(b.dh);
    s.d2h.push_back(b.d2h);
  }
  return s;
}

// An upper bound of the water area, in doubles and in time proportional to the bed samples:
// each level region's depth integrated over its span, each polygon's area within the domain's
// x-range and above the lowest bed (overlaps counted twice).
double water_area_bound(const CaseConfig& c, const CubicSpline& bed) {
  const auto& g = c.geometry;
  const double ds = fine_spacing(c);
  double bed_low = bed.value(g.x_min);
  for (double x = g.x_min; x <= g.x_max; x += ds) bed_low = std::min(bed_low, bed.value(x));
  double area = 0;
  for (const auto& f : c.fluid) {
    if (f.type == "level") {
      const double a = std::max(g.x_min, *f.x0), b = std::min(g.x_max, *f.x1);
      if (!(b > a)) continue;
      const auto n = static_cast<std::size_t>(std::ceil((b - a) / ds));
      const double step = (b - a) / static_cast<double>(n);
      for (std::size_t k = 0; k < n; ++k)
        area +=
            std::max(0.0, *f.level - bed.value(a + (static_cast<double>(k) + 0.5) * step)) * step;
      continue;
    }
    // Sutherland-Hodgman against x >= x_min, x <= x_max, y >= bed_low, then the shoelace.
    std::vector<Point2> poly = f.points;
    const auto clip = [&](auto inside, auto cross) {
      std::vector<Point2> out;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const auto& p = poly[k];
        const auto& q = poly[(k + 1) % poly.size()];
        if (inside(p)) out.push_back(p);
        if (inside(p) != inside(q)) out.push_back(cross(p, q));
      }
      poly = std::move(out);
    };
    const auto at_x = [](double x) {
      return [x](const Point2& p, const Point2& q) {
        const double t = (x - p[0]) / (q[0] - p[0]);
        return Point2{x, p[1] + t * (q[1] - p[1])};
      };
    };
    clip([&](const Point2& p) { return p[0] >= g.x_min; }, at_x(g.x_min));
    clip([&](const Point2& p) { return p[0] <= g.x_max; }, at_x(g.x_max));
    clip([&](const Point2& p) { return p[1] >= bed_low; },
         [&](const Point2& p, const Point2& q) {
           const double t = (bed_low - p[1]) / (q[1] - p[1]);
           return Point2{p[0] + t * (q[0] - p[0]), bed_low};
         });
    double twice = 0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const auto& p = poly[k];
      const auto& q = poly[(k + 1) % poly.size()];
      twice += p[0] * q[1] - q[0] * p[1];
    }
    area += 0.5 * std::abs(twice);
  }
  return area;
}

// Checked before the water regions are built or a particle is allocated: a huge water polygon
// or a tiny dx grew the preprocessor's memory without bound (4 GB after 22 s for a polygon
// 2e12 m wide, and dx = 1e-6 asks for 10^11 particles).
void require_particle_budget(const CaseConfig& c, const CubicSpline& bed, int wall_layers) {
  const double dx = c.particles.dx;
  const double area = water_area_bound(c, bed);
  const double columns = (c.geometry.x_max - c.geometry.x_min) / dx + 2.0 * wall_layers;
  const double estimate = area / (dx * dx) + 2.0 * wall_layers * columns;
  if (estimate <= c.particles.max_count) return;
  std::ostringstream os;
  os << c.source.string() << ": about " << std::setprecision(3) << estimate
     << " particles (water area up to " << area << " m2 at particles.dx = " << dx
     << " m, and the bed's wall layers) exceed particles.max_count = " << c.particles.max_count
     << "; raise particles.dx, shrink the water regions, or raise particles.max_count";
  throw InputError(os.str());
}

}  // namespace

BedReport check_bed(const BedProfile& profile, const CubicSpline& bed, const CaseConfig& c) {
  BedReport r;
  const auto& g = c.geometry;
  auto deviation_at = [&](double x, double z) {
    const double d = std::abs(bed.value(x) - z);
    if (d > r.max_deviation) {
      r.max_deviation = d;
      r.deviation_x = x;
    }
  };
  for (std::size_t k = 0; k < profile.x.size(); ++k)
    if (profile.x[k] >= g.x_min && profile.x[k] <= g.x_max)
      deviation_at(profile.x[k], profile.z[k]);
  const double ds = fine_spacing(c);
  for (double x = g.x_min; x <= g.x_max; x += ds) {
    deviation_at(x, profile_value(profile, x));
    const auto b = bed(x);
    // A non-finite spline passed every comparison below (NaN > max is false) and reached CGAL.
    if (!std::isfinite(b.h) || !std::isfinite(b.dh) || !std::isfinite(b.d2h)) {
      std::ostringstream os;
      os << g.bottom.string() << ": the bed's spline is not finite at x = " << x << " (h = " << b.h
         << ", h' = " << b.dh << ", h'' = " << b.d2h << "); check the bed points near there";
      throw InputError(os.str());
    }
    if (std::abs(b.dh) > r.max_slope) {
      r.max_slope = std::abs(b.dh);
      r.slope_x = x;
    }
    if (std::abs(b.d2h) > r.max_curvature) {
      r.max_curvature = std::abs(b.d2h);
      r.curvature_x = x;
    }
  }
  if (!(r.max_slope <= g.max_slope)) {
    std::ostringstream os;
    os << g.bottom.string() << ": the bed slope |dh/dx| reaches " << r.max_slope
       << " at x = " << r.slope_x << ", above geometry.max_slope = " << g.max_slope
       << " (raise geometry.smoothing_length or geometry.max_slope)";
    throw InputError(os.str());
  }
  // h'' enters the Laplacian directly; if it changes by a large fraction of its range between
  // neighbouring particle columns, the particles cannot resolve it.
  const double dx = c.particles.dx;
  double worst = 0, worst_x = g.x_min;
  for (double x = g.x_min + dx / 2; x + dx < g.x_max; x += dx) {
    const double jump = std::abs(bed(x + dx).d2h - bed(x).d2h);
    if (jump > worst) {
      worst = jump;
      worst_x = x;
    }
  }
  r.curvature_jump = r.max_curvature > 0 ? worst / r.max_curvature : 0;
  if (r.max_curvature * dx > 1e-3 && r.curvature_jump > 0.25) {
    std::ostringstream os;
    os << "h'' is not resolved by the particle spacing: it changes by " << std::setprecision(3)
       << 100 * r.curvature_jump << " % of max |h''| = " << r.max_curvature
       << " 1/m between columns near x = " << worst_x << " (dx = " << dx
       << "); raise geometry.smoothing_length to a few dx";
    r.warnings.push_back(os.str());
  }
  return r;
}

PreprocessResult preprocess(const std::filesystem::path& case_file,
                            const std::vector<std::string>& overrides) {
  PreprocessResult r;
  r.config = read_case(case_file, overrides);
  const CaseConfig& c = r.config;
  // Read as the postprocess will: a malformed file (no rows, NaN, wrong columns) was found only
  // after the solve, which may take hours.
  for (const auto& ref : c.references) {
    if (ref.quantity == "gauge_depth") post::read_reference_csv(ref.file, "t_s", "depth_m");
    if (ref.quantity == "front_position") post::read_reference_csv(ref.file, "T", "Z");
    // The postprocess scores the column of the run's Reynolds number U L / ν (none: no score).
    const double re = c.physics.nu > 0 ? std::abs(c.physics.lid_velocity) *
                                             (c.geometry.x_max - c.geometry.x_min) / c.physics.nu
                                       : 0;
    if (ref.quantity == "cavity_u") post::read_cavity_table(ref.file, "y", "u", re);
    if (ref.quantity == "cavity_v") post::read_cavity_table(ref.file, "x", "v", re);
  }
  const double dx = c.particles.dx;
  const double cad_spacing =
      c.geometry.cad_sample_spacing > 0 ? c.geometry.cad_sample_spacing : dx / 8;
  r.profile = read_bed_profile(c.geometry.bottom, c.geometry.bottom_group, cad_spacing);
  require_coverage(r.profile, c);

  r.wall_layers = wall_layers(c);
  const double margin = (r.wall_layers + 1) * dx;
  CubicSpline bed = fit_bed(r.profile, c.geometry.smoothing_length, c.geometry.x_min - margin,
                            c.geometry.x_max + margin, fine_spacing(c));
  r.bed = check_bed(r.profile, bed, c);

  require_particle_budget(c, bed, r.wall_layers);
  const WaterRegions water = build_water_regions(c, bed, fine_spacing(c));
  r.water_area = water.area;
  Lattice lattice{c.geometry.x_min,        c.geometry.x_max, dx, r.wall_layers, c.geometry.height,
                  c.particles.fit_surface, c.geometry.lid};
  SeedResult seeded = seed_particles(water, bed, lattice);
  // Water above the side walls' top is held by nothing (only the position clamp), and above a lid
  // it was dropped; either way the case is not the one described.
  if (c.geometry.height > 0 && seeded.water_top > seeded.height + 1e-9 * std::max(1.0, dx)) {
    std::ostringstream os;
    os << c.source.string() << ": the water reaches " << seeded.water_top
       << " m above the bed (at x = " << seeded.water_top_xi
       << " m), above geometry.height = " << c.geometry.height << " m, the top of the "
       << (c.geometry.lid ? "domain, where the lid is" : "side walls") << "; raise geometry.height"
       << (c.geometry.lid ? "" : ", or set it to 0 to make the walls twice the deepest water")
       << ", or lower the water";
    throw InputError(os.str());
  }
  if (seeded.particles.count(ParticleKind::fluid) == 0)
    throw InputError(c.source.string() + ": particles.dx = " + format_real(dx) +
                     " leaves no fluid particle in the water regions");
  for (std::size_t i = 0; i < seeded.particles.size(); ++i)
    if (seeded.particles.kind[i] == static_cast<int>(ParticleKind::fluid))
      r.seeded_volume += seeded.particles.volume[i];
  // The lattice holds the regions to within about half a spacing around their outline; more than
  // that is water the case describes but the solver will not have (a region thinner than the
  // spacing, or cut by the domain), and nothing else would say so.
  if (std::abs(r.seeded_volume - r.water_area) > seeded_volume_tolerance * r.water_area) {
    std::ostringstream os;
    os << std::setprecision(3) << "the " << seeded.particles.count(ParticleKind::fluid)
       << " fluid particles hold " << r.seeded_volume << " m2 of water, "
       << 100 * (r.seeded_volume - r.water_area) / r.water_area << " % of the " << r.water_area
       << " m2 the water regions describe; the regions are not resolved by particles.dx = " << dx
       << " (lower it" << (c.particles.fit_surface ? "" : ", or set particles.fit_surface")
       << ") or lie partly outside the domain";
    r.warnings.push_back(os.str());
  }
  r.config.geometry.height = seeded.height;  // resolved values, written back
  r.config.particles.wall_layers = r.wall_layers;

  r.data.resolved_toml = resolved_toml(r.config);
  r.data.dx = dx;
  r.data.samples = sample_bed(r.profile, bed, c);
  r.data.bottom = std::move(bed);
  r.data.particles = std::move(seeded.particles);
  return r;
}

namespace {

namespace fs = std::filesystem;

bool has_extension(const fs::path& p, std::initializer_list<const char*> extensions) {
  for (const auto* e : extensions)
    if (p.extension() == e) return true;
  return false;
}

bool numbered(const std::string& name, const std::string& prefix, const std::string& suffix) {
  return name.size() > prefix.size() + suffix.size() && name.starts_with(prefix) &&
         name.ends_with(suffix) &&
         all_digits(std::string_view(name).substr(prefix.size(),
                                                  name.size() - prefix.size() - suffix.size()));
}

// The results in `out` of a run of the case it held (the solver's and the postprocess's
// outputs, by their names only: nothing else in the folder), as removal candidates.
std::vector<fs::path> run_results(const fs::path& out) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const char* name :
       {"run.h5", "checkpoint.h5", "solve.log", "particles.pvd", "gauges.csv", "surface.csv",
        "probes.csv", "front.csv", "cavity_energy.csv", "summary.json"})
    if (fs::is_regular_file(out / name, ec)) found.push_back(out / name);
  const auto in_folder = [&](const char* folder, const auto& is_result) {
    if (!fs::is_directory(out / folder, ec)) return;
    for (const auto& e : fs::directory_iterator(out / folder, ec)) {
      auto name = e.path().filename().string();
      if (const auto t = parse_temporary(name)) name = std::string(t->target);
      if (e.is_regular_file(ec) && is_result(e.path().parent_path() / name))
        found.push_back(e.path());
    }
  };
  in_folder("snapshots",
            [](const fs::path& p) { return numbered(p.filename().string(), "snap_", ".h5"); });
  in_folder("vtk", [](const fs::path& p) {
    return numbered(p.filename().string(), "particles_", ".vtu") || p.filename() == "bottom.vtp";
  });
  in_folder("plots", [](const fs::path& p) { return has_extension(p, {".dat", ".gp", ".png"}); });
  for (const char* target : {"run.h5", "checkpoint.h5"})
    for (const auto& e : fs::directory_iterator(out, ec))
      if (const auto t = parse_temporary(e.path().filename().string()); t && t->target == target)
        found.push_back(e.path());
  return found;
}

// Re-seeding a folder that holds a run: the run's results stay if they are results of the new
// case too (the same run identity: only [time] or the postprocess's tables changed, and
// --restart continues the run under the new [time]); else they are removed, so that no result of
// the old case is taken for one of the new case. Returns the line for the report ("" if OUT held
// no run).
std::string settle_previous_run(const fs::path& out, const CaseData& new_case) {
  const auto results = run_results(out);
  if (results.empty()) return "";
  bool same = false;
  if (fs::is_regular_file(out / "case.h5")) {
    try {
      same = run_identity(read_case_file(out / "case.h5")) == run_identity(new_case);
    } catch (const InputError&) {
      same = false;  // a damaged case.h5: its run cannot be matched with anything
    }
  }
  if (same)
    return "  kept the results of the run in " + out.string() +
           ": same physics and particles (bfsph-solve --restart continues it)";
  for (const auto& p : results) {
    std::error_code ec;
    if (!fs::remove(p, ec) && ec)
      throw WriteError(p.string() +
                       ": cannot remove this result of the previous case's run: " + ec.message());
  }
  for (const char* folder : {"snapshots", "vtk", "plots"}) {
    std::error_code ec;
    if (fs::is_directory(out / folder, ec) && fs::is_empty(out / folder, ec))
      fs::remove(out / folder, ec);
  }
  return "  removed " + std::to_string(results.size()) + " result file(s) of the run of the " +
         "previous case in " + out.string() + " (other physics or particles)";
}

// Every file the three stages write into OUT, or remove from it (settle_previous_run): none may
// be an input of the case, or `-o` into the case's own folder replaced the user's survey.
void require_outputs_apart_from_inputs(const CaseConfig& c, const fs::path& out) {
  std::vector<std::pair<fs::path, std::string>> inputs = {{c.source, "the case file"},
                                                          {c.geometry.bottom, "geometry.bottom"}};
  for (std::size_t k = 0; k < c.references.size(); ++k)
    inputs.push_back({c.references[k].file, "reference[" + std::to_string(k) + "].file"});
  std::error_code ec;
  const auto out_abs = fs::weakly_canonical(fs::absolute(out), ec);
  for (const auto& [input, key] : inputs) {
    const auto in_abs = fs::weakly_canonical(fs::absolute(input), ec);
    const auto rel = in_abs.lexically_relative(out_abs);
    if (rel.empty() || rel.begin()->string() == "..") continue;  // not inside OUT
    const std::string first = rel.begin()->string();
    const bool single = std::next(rel.begin()) == rel.end();
    static const std::set<std::string> files = {
        "case.h5",           "case.resolved.toml", "bottom.csv",    "initial.vtu", "run.h5",
        "checkpoint.h5",     "solve.log",          "particles.pvd", "gauges.csv",  "front.csv",
        "cavity_energy.csv", "summary.json",       ".lock",         "surface.csv", "probes.csv"};
    const bool clash = (single && files.count(first)) ||
                       (!single && (first == "snapshots" || first == "vtk" || first == "plots"));
    if (clash)
      throw InputError(input.string() + " (" + key + ") is an output of bfsph in " + out.string() +
                       " and would be overwritten or removed; choose another output folder (-o)");
  }
}

}  // namespace

std::string write_outputs(const PreprocessResult& r, const std::filesystem::path& out_dir) {
  require_outputs_apart_from_inputs(r.config, out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw RunError(out_dir.string() + ": cannot create the output folder: " + ec.message());
  // A solver (or another preprocessor) at work in OUT keeps it: replacing its case under it
  // would mix two cases in one run.
  const auto lock = FolderLock::acquire(out_dir, "preprocessed");
  // A preprocessor killed while writing left its temporaries (each a full-size case.h5 or
  // table); under the lock no other one is writing, so every one of them is a dead writer's.
  remove_temporaries(out_dir, is_preprocess_output, true);
  const auto note = settle_previous_run(out_dir, r.data);
  StagedOutputs out;
  out.add(out_dir / "case.h5",
          [&](const std::filesystem::path& tmp) { write_case_file_direct(tmp, r.data); });
  out.add(out_dir / "case.resolved.toml", [&](const std::filesystem::path& tmp) {
    std::ofstream f(tmp);
    f << r.data.resolved_toml;
    if (!f.flush())
      throw WriteError((out_dir / "case.resolved.toml").string() + ": write failed (disk full?)");
  });
  out.add(out_dir / "bottom.csv", [&](const std::filesystem::path& tmp) {
    std::ofstream f(tmp);
    f << "x,h_input,h,dh,d2h\n" << std::setprecision(12);
    const auto& s = r.data.samples;
    for (std::size_t k = 0; k < s.x.size(); ++k)
      f << s.x[k] << ',' << s.h_input[k] << ',' << s.h[k] << ',' << s.dh[k] << ',' << s.d2h[k]
        << '\n';
    if (!f.flush())
      throw WriteError((out_dir / "bottom.csv").string() + ": write failed (disk full?)");
  });
  out.add(out_dir / "initial.vtu", [&](const std::filesystem::path& tmp) {
    const auto& pa = r.data.particles;
    std::vector<double> x(pa.xi), y(pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i) y[i] = pa.zeta[i] + r.data.bottom.value(pa.xi[i]);
    write_particles_vtu(tmp, {x, y, pa.xi, pa.zeta, pa.u, pa.v, pa.p, pa.kind, {}, pa.id});
  });
  out.commit();
  return note;
}

void print_report(const PreprocessResult& r, std::ostream& os) {
  const auto& c = r.config;
  const auto& pa = r.data.particles;
  const double dx = c.particles.dx;
  os << std::setprecision(4);
  os << "case " << c.info.name << " (" << c.source.string() << ")\n";
  os << "  bed: " << r.profile.x.size() << " points from " << c.geometry.bottom.filename().string()
     << ", x in [" << r.profile.x.front() << ", " << r.profile.x.back() << "] m; smoothing length "
     << c.geometry.smoothing_length << " m\n";
  os << "  spline: " << r.data.bottom.knots().size()
     << " knots; max |h - h_input| = " << r.bed.max_deviation << " m at x = " << r.bed.deviation_x
     << "; max |h'| = " << r.bed.max_slope << " at x = " << r.bed.slope_x
     << "; max |h''| = " << r.bed.max_curvature << " 1/m at x = " << r.bed.curvature_x << "\n";
  os << "  water: area " << r.water_area << " m2 (area/dx^2 = " << r.water_area / (dx * dx)
     << "), seeded " << r.seeded_volume << " m2 (";
  // Round-off is not a difference: to the hundredth of a per cent, so "+0.00" when they agree.
  const double difference =
      std::round(1e4 * (r.seeded_volume - r.water_area) / std::max(r.water_area, 1e-300)) / 100;
  os << std::fixed << std::setprecision(2) << std::showpos << (difference == 0 ? 0.0 : difference)
     << std::noshowpos << std::defaultfloat << std::setprecision(4) << " %)\n";
  os << "  particles: " << pa.count(ParticleKind::fluid) << " fluid, "
     << pa.count(ParticleKind::wall) << " wall, " << pa.count(ParticleKind::dummy)
     << " dummy; dx = " << dx << " m, support " << c.support_radius() << " m, " << r.wall_layers
     << " wall layers, walls " << c.geometry.height << " m high\n";
}

}  // namespace bfsph
