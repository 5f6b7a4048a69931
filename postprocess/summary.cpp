#include "summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <utility>

#include "bfsph/h5_file.hpp"

namespace bfsph::post {

RunInfo read_run_info(const std::filesystem::path& run_file) {
  RunInfo info;
  if (!std::filesystem::exists(run_file)) {
    info.status = "no run.h5";
    return info;
  }
  try {
    const auto file = H5File::open_read(run_file);
    // finish_run_file adds these at the end of the run; before that only the start data exist.
    if (!file.exists("/timing/seconds")) {
      info.status = "running or killed";
      return info;
    }
    info.status = file.attribute_text("/", "status");
    info.steps = file.attribute_int("/", "steps");
    info.wall_seconds = file.attribute_double("/", "wall_seconds");
    // Older run files lack it: they are right for a run that never restarted.
    if (file.has_attribute("/", "process_steps"))
      info.process_steps = file.attribute_int("/", "process_steps");
    if (file.exists("/timing/peak_rss_bytes"))
      info.peak_rss_bytes = file.read_int64("/timing/peak_rss_bytes").at(0);
    const auto seconds = file.read_doubles("/timing/seconds");
    std::stringstream names(file.read_text("/timing/names"));
    const double total = std::accumulate(seconds.begin(), seconds.end(), 0.0);
    std::string name;
    for (std::size_t k = 0; std::getline(names, name) && k < seconds.size(); ++k)
      if (name == "ppe_solve" && total > 0) info.ppe_solve_share = seconds[k] / total;
  } catch (const std::exception&) {
    info = RunInfo{};
    info.status = "unreadable run.h5";
  }
  return info;
}

// ---- summary.json -------------------------------------------------------------------------------

namespace {

// Keys stay in the order they are set, so the file reads (and diffs) as before.
using Json = nlohmann::ordered_json;

// JSON has no NaN or infinity: a non-finite number, like a missing one, is null.
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}
Json number(const std::optional<double>& v) {
  return v ? number(*v) : Json(nullptr);
}
Json integer(const std::optional<std::int64_t>& v) {
  return v ? Json(*v) : Json(nullptr);
}
Json count(std::size_t n) {
  return static_cast<std::int64_t>(n);
}

}  // namespace

std::string summary_json(const SummaryData& d) {
  Json j;
  j["case"] = d.case_name;
  j["status"] = d.run.status;
  j["snapshots"] = count(d.snapshots);
  j["first_time_s"] = number(d.first_time);
  j["last_time_s"] = number(d.last_time);
  j["fluid_particles"] = count(d.fluid_final);
  j["steps"] = integer(d.run.steps);
  // A restarted run's wall time is its last process's: the rate divides that process's steps.
  const auto timed_steps = d.run.process_steps ? d.run.process_steps : d.run.steps;
  j["process_steps"] = integer(timed_steps);
  j["wall_seconds"] = number(d.run.wall_seconds);
  std::optional<double> rate;
  if (timed_steps && d.run.wall_seconds && *d.run.wall_seconds > 0)
    rate = static_cast<double>(d.fluid_final) * static_cast<double>(*timed_steps) /
           *d.run.wall_seconds;
  j["particle_steps_per_second"] = number(rate);
  j["ppe_solve_share"] = number(d.run.ppe_solve_share);
  // The solve process's own peak (a restarted run: the restart's).
  j["peak_rss_bytes"] = integer(d.run.peak_rss_bytes);

  // Every particle keeps its volume, so the fluid volume changes only if particles are lost.
  Json drift;
  drift["fluid_particles_initial"] = count(d.fluid_initial);
  drift["fluid_particles_final"] = count(d.fluid_final);
  drift["relative_change"] =
      d.fluid_initial
          ? number((static_cast<double>(d.fluid_final) - static_cast<double>(d.fluid_initial)) /
                   static_cast<double>(d.fluid_initial))
          : Json(nullptr);
  drift["density_error_mean_first"] = number(d.density_error_first);
  drift["density_error_mean_last"] = number(d.density_error_last);
  drift["density_error_note"] =
      "mean over interior fluid particles (no free-surface particle within the "
      "kernel support) at the first snapshot with free-surface flags (first) and "
      "the last one (last) of C_i/C0 - 1, C_i = sum_j V_j w_ij over fluid, wall and "
      "dummy particles in the computational "
      "plane, C0 the full-lattice value; "
      "positive = compressed";
  j["volume_drift"] = std::move(drift);

  // Older summaries scored another depth under the same keys: the definition is named, so a
  // reader comparing runs can tell.
  if (!d.gauges.empty())
    j["gauge_depth_note"] =
        "depth_definition \"vol\": the fluid particles' volume in the strip "
        "x_g - dx <= x < x_g + dx over 2 dx (max_depth_m, arrival_sim_s, rmse_m, "
        "mean_diff_m; gauges.csv <name>_depth_m); \"top\": the highest fluid "
        "particle with |x - x_g| < dx, + dx/2, - the bed at x_g, 0 if none "
        "(rmse_top_m, mean_diff_top_m; gauges.csv <name>_top_m)";
  Json gauges = Json::array();
  for (const auto& g : d.gauges) {
    Json o;
    o["name"] = g.name;
    o["x_m"] = number(g.x);
    o["depth_definition"] = "vol";
    o["max_depth_m"] = number(g.max_depth);
    o["arrival_sim_s"] = number(g.arrival_sim);
    if (g.reference_file) {
      o["reference_label"] = *g.reference_label;
      o["reference_file"] = *g.reference_file;
      o["reference_points"] = count(g.comparison.points);
      o["rmse_m"] = number(g.comparison.rmse);
      o["mean_diff_m"] = number(g.comparison.mean_diff);
      o["rmse_top_m"] = number(g.comparison_top.rmse);
      o["mean_diff_top_m"] = number(g.comparison_top.mean_diff);
      o["arrival_exp_s"] = number(g.arrival_exp);
    }
    gauges.push_back(std::move(o));
  }
  j["gauges"] = std::move(gauges);

  j["column_width_m"] = number(d.column_width);
  Json fronts = Json::array();
  for (const auto& f : d.fronts)
    fronts.push_back({{"reference_label", f.label},
                      {"reference_file", f.file},
                      {"reference_points", count(f.comparison.points)},
                      {"rmse_Z", number(f.comparison.rmse)},
                      {"mean_diff_Z", number(f.comparison.mean_diff)}});
  j["fronts"] = std::move(fronts);

  if (d.cavity) {
    const auto& c = *d.cavity;
    Json o;
    o["re"] = number(c.re);
    o["u_rmse"] = number(c.u_rmse);
    o["v_rmse"] = number(c.v_rmse);
    o["resolution"] = number(c.resolution);
    o["dx_m"] = number(c.dx);
    o["time_s"] = number(c.time);
    o["u_points"] = count(c.u_points);
    o["v_points"] = count(c.v_points);
    o["u_reference"] = c.u_ref ? c.u_ref->file + " [" + c.u_ref->column + "]" : "";
    o["v_reference"] = c.v_ref ? c.v_ref->file + " [" + c.v_ref->column + "]" : "";
    o["kinetic_energy_m4_per_s2"] = number(c.kinetic_energy);
    o["kinetic_energy_change_last_tenth"] = number(c.kinetic_energy_change);
    o["note"] =
        "RMSE of u/U on x = L/2 and v/U on y = H/2 over the reference's "
        "interior points (end points are boundary values), sampled by a "
        "Shepard-normalised kernel sum of the fluid particles of the "
        "last snapshot; resolution = L/dx";
    j["cavity"] = std::move(o);
  }
  // Two-space indent as before; a byte that is not UTF-8 (a path, a status from run.h5) becomes
  // U+FFFD rather than an exception or a file a JSON reader refuses.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace bfsph::post
