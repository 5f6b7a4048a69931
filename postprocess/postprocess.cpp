#include "postprocess.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "bfsph/atomic_file.hpp"
#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/run_folder.hpp"
#include "cavity.hpp"
#include "density_check.hpp"
#include "gauges.hpp"
#include "plots.hpp"
#include "probes.hpp"
#include "reference_data.hpp"
#include "summary.hpp"
#include "surface_profile.hpp"
#include "vtk_output.hpp"

namespace bfsph::post {

namespace fs = std::filesystem;

namespace {

// The arrival of a wave at a gauge: the first time the depth exceeds this (docs/file-formats.md,
// summary.json).
constexpr double arrival_depth = 0.02;

struct GaugeReference {
  std::size_t gauge;  // index into config.gauges
  std::string label, file;
  Series series;
};

struct FrontReference {
  std::string label, file;
  Series series;  // Z over T
};

// Everything read before any output is written, so bad input leaves nothing behind.
struct Inputs {
  CaseData case_data;
  CaseConfig config;
  std::unordered_map<std::int64_t, double> fluid_volume;   // by particle id, from case.h5
  std::vector<double> fixed_xi, fixed_zeta, fixed_volume;  // wall and dummy particles
  std::size_t fluid_initial = 0;
  double column_width = 0;  // L: x-extent of the initial fluid, for the front references
  std::vector<GaugeReference> gauge_refs;
  std::vector<FrontReference> front_refs;
  std::vector<fs::path> snapshots;
};

// What the pass over the snapshots gathers.
struct History {
  std::vector<PvdEntry> pvd;
  std::vector<double> times;
  std::vector<Series> gauge_depth;                // per gauge, the vol definition (gauges.hpp)
  std::vector<Series> gauge_top;                  // per gauge, the top definition
  std::vector<SurfaceProfile> surface;            // per snapshot
  std::vector<std::vector<ProbeReading>> probes;  // per snapshot, per probe
  Series front;                                   // front x over t
  std::size_t fluid_last = 0;
  std::optional<double> density_error_first, density_error_last;
  std::size_t vtu_written = 0, vtu_up_to_date = 0;
  std::vector<double> kinetic_energy;  // per snapshot, closed domains only
};

Inputs load_inputs(const fs::path& out, std::ostream& warnings) {
  if (!fs::is_directory(out)) throw InputError(out.string() + ": no such run folder");
  Inputs in;
  const auto case_path = out / "case.h5";
  in.case_data = read_case_file(case_path);
  in.config =
      parse_case_text(in.case_data.resolved_toml, case_path.string() + ":/case", out, false);
  const auto& pa = in.case_data.particles;
  const double dx = in.case_data.dx;
  double x_max_fluid = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] == static_cast<std::int32_t>(ParticleKind::fluid)) {
      in.fluid_volume[pa.id[i]] = pa.volume[i];
      x_max_fluid = std::max(x_max_fluid, pa.xi[i]);
      ++in.fluid_initial;
    } else {
      in.fixed_xi.push_back(pa.xi[i]);
      in.fixed_zeta.push_back(pa.zeta[i]);
      in.fixed_volume.push_back(pa.volume[i]);
    }
  }
  in.column_width = x_max_fluid + 0.5 * dx - in.config.geometry.x_min;

  // A reference file that has gone missing (a run folder copied elsewhere) only loses its
  // comparison; a malformed one is an error, as for any input.
  for (const auto& r : in.config.references) {
    if (!fs::exists(r.file)) {
      warnings << "warning: " << r.file.string() << ": no such reference file; not compared\n";
      continue;
    }
    if (r.quantity == "gauge_depth") {
      const auto& gauges = in.config.gauges;
      const auto g = std::find_if(gauges.begin(), gauges.end(),
                                  [&](const auto& gauge) { return gauge.name == r.gauge; });
      in.gauge_refs.push_back({static_cast<std::size_t>(g - gauges.begin()), r.label,
                               r.file.string(), read_reference_csv(r.file, "t_s", "depth_m")});
    } else if (r.quantity == "front_position") {
      in.front_refs.push_back({r.label, r.file.string(), read_reference_csv(r.file, "T", "Z")});
    }
  }
  in.snapshots = list_snapshots(out);
  // Every file is written atomically, so a damaged one is not a run in progress but a fault:
  // named here, before any output is written. Opening checks the header and the file's length
  // (HDF5 refuses a file shorter than its superblock says); the data are read later.
  // Each must also come from a run of this case.h5: snapshots left by a run of another case (or
  // of this one preprocessed again with another dx or g) would be read as this case's.
  const auto identity = run_identity(in.case_data);
  for (const auto& path : in.snapshots)
    require_same_run(path, read_run_identity(path, snapshot_format, snapshot_version), case_path,
                     identity);
  // bfsph-solve writes run.h5 before its first snapshot, so a folder without it was never solved:
  // its "results" were a table of NaN and plots of nothing, with exit status 0.
  if (!fs::exists(run_file_path(out)))
    throw InputError(out.string() + ": not solved yet (no run.h5); run bfsph-solve " +
                     out.string() + " first");
  require_same_run(run_file_path(out), check_run_file(out), case_path, identity);
  return in;
}

std::vector<double> volumes(const Inputs& in, const Snapshot& s) {
  const double dx = in.case_data.dx;
  std::vector<double> v(s.size(), dx * dx);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (const auto it = in.fluid_volume.find(s.id[i]); it != in.fluid_volume.end())
      v[i] = it->second;
  return v;
}

double density_error(const Inputs& in, const Snapshot& s) {
  const auto v = volumes(in, s);
  return mean_density_error(
      {s.xi, s.zeta, v}, s.free_surface, {in.fixed_xi, in.fixed_zeta, in.fixed_volume},
      in.config.particles.kernel, in.config.particles.h_over_dx, in.case_data.dx);
}

History process_snapshots(const Inputs& in, const fs::path& out) {
  History h;
  h.gauge_depth.resize(in.config.gauges.size());
  h.gauge_top.resize(in.config.gauges.size());
  const double dx = in.case_data.dx;
  fs::create_directories(out / "vtk");
  for (std::size_t k = 0; k < in.snapshots.size(); ++k) {
    const auto& path = in.snapshots[k];
    const auto s = read_snapshot(path);
    const auto volume = volumes(in, s);
    const auto vtu = vtu_path_for(out, path);
    if (is_up_to_date(vtu, path)) {
      ++h.vtu_up_to_date;
    } else {
      write_snapshot_vtu(vtu, s, volume);
      ++h.vtu_written;
    }
    h.pvd.push_back({s.time, fs::relative(vtu, out).string()});
    h.times.push_back(s.time);
    for (std::size_t g = 0; g < in.config.gauges.size(); ++g) {
      const double x = in.config.gauges[g].x;
      h.gauge_depth[g].t.push_back(s.time);
      h.gauge_depth[g].value.push_back(gauge_depth_vol(s.x, volume, x, dx));
      h.gauge_top[g].t.push_back(s.time);
      h.gauge_top[g].value.push_back(
          gauge_depth_top(s.x, s.y, x, dx, in.case_data.bottom.value(x)));
    }
    h.surface.push_back(
        surface_profile(s.x, volume, in.config.geometry.x_min, in.config.geometry.x_max, dx));
    auto& readings = h.probes.emplace_back();
    for (const auto& probe : in.config.probes)
      readings.push_back(probe_reading({s.xi, s.zeta, volume, s.u, s.v, s.p}, probe.x,
                                       probe.y - in.case_data.bottom.value(probe.x),
                                       in.config.particles.kernel, in.config.particles.h_over_dx,
                                       dx));
    h.front.t.push_back(s.time);
    h.front.value.push_back(front_position(s.x, s.zeta, dx));
    // The interior is found from the free-surface flags; the solver's first snapshot (t = 0,
    // before any step) has none yet, so the baseline is the first snapshot that has them.
    const bool flagged = std::any_of(s.free_surface.begin(), s.free_surface.end(),
                                     [](std::int32_t f) { return f != 0; });
    if (!h.density_error_first && flagged) h.density_error_first = density_error(in, s);
    if (in.config.geometry.lid) h.kinetic_energy.push_back(kinetic_energy(s, volume));
    if (k + 1 == in.snapshots.size()) {
      if (flagged) h.density_error_last = density_error(in, s);
      h.fluid_last = s.size();
    }
  }
  return h;
}

// Per gauge: the vol depth, the top depth, and the level h(x_g) + vol depth above the datum y = 0
// (what a water-level gauge reads; the bed's own height where it is dry).
void write_gauges_csv(const fs::path& file, const Inputs& in, const History& h) {
  const auto& gauges = in.config.gauges;
  std::ostringstream csv;
  csv << "t_s";
  for (const auto& g : gauges)
    csv << ',' << g.name << "_depth_m," << g.name << "_top_m," << g.name << "_level_m";
  csv << '\n' << std::setprecision(9);
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    csv << h.times[k];
    for (std::size_t g = 0; g < gauges.size(); ++g)
      csv << ',' << h.gauge_depth[g].value[k] << ',' << h.gauge_top[g].value[k] << ','
          << in.case_data.bottom.value(gauges[g].x) + h.gauge_depth[g].value[k];
    csv << '\n';
  }
  write_text_atomically(file, csv.str());
}

// Per probe: u, v and p at every snapshot (NaN while the probe is dry).
void write_probes_csv(const fs::path& file, const Inputs& in, const History& h) {
  std::ostringstream csv;
  csv << "t_s";
  for (const auto& p : in.config.probes)
    csv << ',' << p.name << "_u_m_s," << p.name << "_v_m_s," << p.name << "_p_pa";
  csv << '\n' << std::setprecision(9);
  for (std::size_t k = 0; k < h.times.size(); ++k) {
    csv << h.times[k];
    for (const auto& r : h.probes[k]) csv << ',' << r.u << ',' << r.v << ',' << r.p;
    csv << '\n';
  }
  write_text_atomically(file, csv.str());
}

// The surface along x at every snapshot, one block per time (blank lines between: gnuplot's
// blocks for a space-time map; CSV readers skip them).
void write_surface_csv(const fs::path& file, const Inputs& in, const History& h) {
  std::ostringstream csv;
  csv << "t_s,x_m,depth_m,level_m\n" << std::setprecision(9);
  std::vector<double> bed;
  for (std::size_t k = 0; k < h.surface.size(); ++k) {
    const auto& p = h.surface[k];
    if (bed.size() != p.x.size()) {
      bed.clear();
      for (double x : p.x) bed.push_back(in.case_data.bottom.value(x));
    }
    if (k) csv << '\n';
    for (std::size_t j = 0; j < p.x.size(); ++j)
      csv << h.times[k] << ',' << p.x[j] << ',' << p.depth[j] << ',' << bed[j] + p.depth[j] << '\n';
  }
  write_text_atomically(file, csv.str());
}

// The simulated front in the references' variables: T = t sqrt(2g/L), Z = (front − x_min) / L.
Series dimensionless_front(const Inputs& in, const Series& front) {
  const double L = in.column_width;
  const double scale = std::sqrt(2 * in.config.physics.g / L);
  Series z;
  for (std::size_t k = 0; k < front.size(); ++k) {
    if (!std::isfinite(front.value[k])) continue;
    z.t.push_back(front.t[k] * scale);
    z.value.push_back((front.value[k] - in.config.geometry.x_min) / L);
  }
  return z;
}

void write_front_csv(const fs::path& file, const Series& front, const Series& dimensionless) {
  std::ostringstream csv;
  csv << "t_s,front_m,T,Z\n" << std::setprecision(9);
  std::size_t j = 0;
  for (std::size_t k = 0; k < front.size(); ++k) {
    if (!std::isfinite(front.value[k])) continue;
    csv << front.t[k] << ',' << front.value[k] << ',' << dimensionless.t[j] << ','
        << dimensionless.value[j] << '\n';
    ++j;
  }
  write_text_atomically(file, csv.str());
}

// Indices of the snapshots to draw: nearest to each requested time, or four evenly spaced.
std::vector<std::size_t> plot_snapshots(const std::vector<double>& times,
                                        const std::vector<double>& requested,
                                        std::ostream& warnings) {
  std::vector<std::size_t> picks;
  if (times.empty()) return picks;
  // A run that stopped early has no snapshot near a later time; its last one would be mislabelled.
  const double spacing = times.size() > 1 ? times.back() - times[times.size() - 2] : 0.0;
  if (requested.empty()) {
    const std::size_t n = times.size(), count = std::min<std::size_t>(4, n);
    for (std::size_t k = 0; k < count; ++k)
      picks.push_back(count == 1 ? n - 1 : k * (n - 1) / (count - 1));
  } else {
    for (const double t : requested) {
      if (t > times.back() + 0.5 * spacing + 1e-9) {
        warnings << "warning: no particle plot at t = " << t << " s: the snapshots end at "
                 << times.back() << " s\n";
        continue;
      }
      const auto nearest = std::min_element(times.begin(), times.end(), [&](double a, double b) {
        return std::abs(a - t) < std::abs(b - t);
      });
      picks.push_back(static_cast<std::size_t>(nearest - times.begin()));
    }
  }
  std::sort(picks.begin(), picks.end());
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  return picks;
}

// Returns whether any plot was made.
bool make_plots(const Options& options, const Inputs& in, const History& h, const Series& front_Z,
                const std::optional<CavityResult>& cavity, std::ostream& log,
                std::ostream& warnings) {
  if (!gnuplot_available()) {
    warnings << "warning: gnuplot not found on PATH; no plots made\n";
    return false;
  }
  const auto dir = options.out / "plots";
  fs::create_directories(dir);
  std::size_t made = 0;
  // One failed plot (e.g. a gnuplot quirk) should not cost the others; a full disk stops them all.
  const auto attempt = [&](const auto& plot) {
    try {
      plot();
      ++made;
    } catch (const WriteError&) {
      throw;
    } catch (const RunError& e) {
      warnings << "warning: " << e.what() << "\n";
    }
  };
  for (std::size_t g = 0; g < in.config.gauges.size(); ++g) {
    std::vector<LabelledSeries> measured;
    for (const auto& r : in.gauge_refs)
      if (r.gauge == g) measured.push_back({r.label, r.series});
    const auto& gauge = in.config.gauges[g];
    attempt(
        [&] { plot_gauge(dir, gauge.name, gauge.x, h.gauge_depth[g], h.gauge_top[g], measured); });
  }
  // A map needs two times at least; the profile's stations are the same at every snapshot.
  if (h.surface.size() > 1 && !h.surface.front().x.empty()) {
    std::vector<std::vector<double>> depth;
    for (const auto& p : h.surface) depth.push_back(p.depth);
    attempt([&] { plot_surface(dir, h.times, h.surface.front().x, depth); });
  }
  if (cavity) attempt([&] { plot_cavity(dir, *cavity); });
  if (!in.front_refs.empty()) {
    std::vector<LabelledSeries> measured;
    for (const auto& r : in.front_refs) measured.push_back({r.label, r.series});
    attempt([&] { plot_front(dir, front_Z, measured); });
  }
  const auto& samples = in.case_data.samples;
  // --plot-times first, then the case's [[plot]] times; when a shortened run (make demo) has
  // none of the case's times, the default pictures instead of none.
  auto requested = options.plot_times;
  if (requested.empty())
    for (const auto& p : in.config.plots) requested.push_back(p.time);
  auto picks = plot_snapshots(h.times, requested, warnings);
  if (picks.empty() && options.plot_times.empty() && !requested.empty()) {
    warnings << "warning: no [[plot]] time of the case lies within the run: plotting 4 evenly "
                "spaced snapshots instead\n";
    picks = plot_snapshots(h.times, {}, warnings);
  }
  for (const auto k : picks) {
    const auto s = read_snapshot(in.snapshots[k]);
    const auto name = vtu_path_for(options.out, in.snapshots[k]).stem().string();
    attempt([&] { plot_particles(dir, name, s, samples.x, samples.h); });
  }
  log << "  plots: " << made << " in " << dir.string() << "\n";
  return made > 0;
}

}  // namespace

void run(const Options& options, std::ostream& log, std::ostream& warnings) {
  const auto& out = options.out;
  const auto in = load_inputs(out, warnings);
  {
    // A postprocess (or preprocess) killed while writing left its temporary behind; one still
    // running next to this one keeps its own. The solver's are its own to sweep: it may run on
    // another machine writing to this folder, where a pid means nothing here.
    const auto any = [](std::string_view) { return true; };
    const auto not_the_solvers = [](std::string_view t) {
      return t != "run.h5" && t != "checkpoint.h5";
    };
    const auto left = remove_temporaries(out, not_the_solvers, false) +
                      remove_temporaries(out / "vtk", any, false) +
                      remove_temporaries(out / "plots", any, false);
    if (left > 0)
      log << "  removed " << left << " temporary file(s) left by a stage killed while writing\n";
  }
  if (in.snapshots.empty())
    warnings << "warning: " << snapshot_dir(out).string() << ": no snapshots yet\n";

  // 1. ParaView files and the per-snapshot measurements, in one pass over the snapshots.
  const auto h = process_snapshots(in, out);
  // The bed first: the collection names it.
  write_bottom_vtp(out / "vtk" / "bottom.vtp", in.case_data.samples.x, in.case_data.samples.h);
  write_pvd(out / "particles.pvd", h.pvd, "vtk/bottom.vtp");
  log << "  " << h.times.size() << " snapshots: " << h.vtu_written << " .vtu written, "
      << h.vtu_up_to_date << " up to date\n";

  // 2. Gauges.
  write_gauges_csv(out / "gauges.csv", in, h);
  write_surface_csv(out / "surface.csv", in, h);
  if (!in.config.probes.empty()) write_probes_csv(out / "probes.csv", in, h);

  // 3. Comparison with the measurements.
  SummaryData summary;
  for (std::size_t g = 0; g < in.config.gauges.size(); ++g) {
    const auto& series = h.gauge_depth[g];
    GaugeResult r;
    r.name = in.config.gauges[g].name;
    r.x = in.config.gauges[g].x;
    r.max_depth = series.empty() ? 0 : *std::max_element(series.value.begin(), series.value.end());
    r.arrival_sim = arrival_time(series, arrival_depth);
    const auto ref = std::find_if(in.gauge_refs.begin(), in.gauge_refs.end(),
                                  [&](const auto& x) { return x.gauge == g; });
    if (ref != in.gauge_refs.end()) {
      if (std::count_if(in.gauge_refs.begin(), in.gauge_refs.end(),
                        [&](const auto& x) { return x.gauge == g; }) > 1)
        warnings << "warning: gauge " << r.name
                 << " has several references; summary.json scores the first\n";
      r.reference_label = ref->label;
      r.reference_file = ref->file;
      r.comparison = compare(series, ref->series);
      r.comparison_top = compare(h.gauge_top[g], ref->series);
      r.arrival_exp = arrival_time(ref->series, arrival_depth);
      log << "  gauge " << r.name << ": RMSE " << r.comparison.rmse << " m (vol), "
          << r.comparison_top.rmse << " m (top) over " << r.comparison.points
          << " measured points\n";
    }
    summary.gauges.push_back(r);
  }
  Series front_Z;
  if (!in.front_refs.empty()) {
    front_Z = dimensionless_front(in, h.front);
    write_front_csv(out / "front.csv", h.front, front_Z);
    summary.column_width = in.column_width;
    // A measured front beyond the far wall (Martin & Moyce's channel was longer than this tank)
    // has nothing to compare with: the simulated front stops at the wall.
    const double wall_Z = (in.config.geometry.x_max - in.config.geometry.x_min) / in.column_width;
    for (const auto& ref : in.front_refs) {
      Series inside;
      for (std::size_t k = 0; k < ref.series.size(); ++k)
        if (ref.series.value[k] < wall_Z) {
          inside.t.push_back(ref.series.t[k]);
          inside.value.push_back(ref.series.value[k]);
        }
      summary.fronts.push_back({ref.label, ref.file, compare(front_Z, inside)});
      log << "  front vs " << ref.label << ": RMSE(Z) " << summary.fronts.back().comparison.rmse
          << " over " << summary.fronts.back().comparison.points << " points\n";
    }
  }

  // 3b. A closed domain: the cavity's centreline scores (Ghia et al. 1982) from the last snapshot.
  std::optional<CavityResult> cavity;
  if (in.config.geometry.lid && !in.snapshots.empty()) {
    const auto last = read_snapshot(in.snapshots.back());
    cavity =
        analyse_cavity(in.config, in.case_data, last, volumes(in, last), h.times, h.kinetic_energy);
    write_cavity_energy_csv(out / "cavity_energy.csv", h.times, h.kinetic_energy);
    log << "  cavity: Re " << cavity->re << ", L/dx " << cavity->resolution << ", u RMSE "
        << (cavity->u_rmse ? std::to_string(*cavity->u_rmse) : "-") << ", v RMSE "
        << (cavity->v_rmse ? std::to_string(*cavity->v_rmse) : "-") << " (/U)\n";
    if (!cavity->u_ref || !cavity->v_ref)
      warnings << "warning: no Ghia column for Re = " << cavity->re << "; centrelines not scored\n";
  }
  summary.cavity = cavity;

  // 4. Summary.
  summary.case_name = in.config.info.name;
  summary.run = read_run_info(run_file_path(out));
  summary.snapshots = h.times.size();
  summary.first_time = h.times.empty() ? 0 : h.times.front();
  summary.last_time = h.times.empty() ? 0 : h.times.back();
  summary.fluid_initial = in.fluid_initial;
  summary.fluid_final = h.times.empty() ? in.fluid_initial : h.fluid_last;
  summary.density_error_first = h.density_error_first;
  summary.density_error_last = h.density_error_last;
  write_text_atomically(out / "summary.json", summary_json(summary));

  // 5. Plots.
  const bool plotted = options.plots && make_plots(options, in, h, front_Z, cavity, log, warnings);
  log << "  wrote " << out.string()
      << "/{particles.pvd, vtk/, gauges.csv, surface.csv, summary.json"
      << (in.config.probes.empty() ? "" : ", probes.csv")
      << (in.front_refs.empty() ? "" : ", front.csv") << (cavity ? ", cavity_energy.csv" : "")
      << (plotted ? ", plots/" : "") << "}\n";
}

}  // namespace bfsph::post
