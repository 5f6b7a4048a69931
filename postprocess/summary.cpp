#include "summary.hpp"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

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

// ---- JSON ---------------------------------------------------------------------------------------

void JsonWriter::newline() {
  // Appended piecewise: GCC 12 warns (-Wrestrict, a false positive) on "\n" + std::string(n, ' ').
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::key_prefix(const std::string& key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    newline();
  }
  if (!key.empty()) out_ += quoted(key) + ": ";
}

std::string JsonWriter::quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        q += "\\\"";
        break;
      case '\\':
        q += "\\\\";
        break;
      case '\n':
        q += "\\n";
        break;
      case '\t':
        q += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          q += buf;
        } else {
          q += c;
        }
    }
  }
  return q + "\"";
}

JsonWriter& JsonWriter::begin_object(const std::string& key) {
  key_prefix(key);
  out_ += "{";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "}";
  return *this;
}

JsonWriter& JsonWriter::begin_array(const std::string& key) {
  key_prefix(key);
  out_ += "[";
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += "]";
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& key, double v) {
  if (!std::isfinite(v)) return null(key);
  key_prefix(key);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  out_ += buf;
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& key, std::int64_t v) {
  key_prefix(key);
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& key, const std::string& v) {
  key_prefix(key);
  out_ += quoted(v);
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& key, const std::optional<double>& v) {
  return v ? value(key, *v) : null(key);
}

JsonWriter& JsonWriter::null(const std::string& key) {
  key_prefix(key);
  out_ += "null";
  return *this;
}

// ---- summary.json -------------------------------------------------------------------------------

std::string summary_json(const SummaryData& d) {
  JsonWriter j;
  const auto count = [](std::size_t n) { return static_cast<std::int64_t>(n); };
  j.begin_object();
  j.value("case", d.case_name);
  j.value("status", d.run.status);
  j.value("snapshots", count(d.snapshots));
  j.value("first_time_s", d.first_time);
  j.value("last_time_s", d.last_time);
  j.value("fluid_particles", count(d.fluid_final));
  if (d.run.steps)
    j.value("steps", *d.run.steps);
  else
    j.null("steps");
  // A restarted run's wall time is its last process's: the rate divides that process's steps.
  const auto timed_steps = d.run.process_steps ? d.run.process_steps : d.run.steps;
  if (timed_steps)
    j.value("process_steps", *timed_steps);
  else
    j.null("process_steps");
  j.value("wall_seconds", d.run.wall_seconds);
  std::optional<double> rate;
  if (timed_steps && d.run.wall_seconds && *d.run.wall_seconds > 0)
    rate = static_cast<double>(d.fluid_final) * static_cast<double>(*timed_steps) /
           *d.run.wall_seconds;
  j.value("particle_steps_per_second", rate);
  j.value("ppe_solve_share", d.run.ppe_solve_share);
  // The solve process's own peak (a restarted run: the restart's).
  if (d.run.peak_rss_bytes) {
    j.value("peak_rss_bytes", *d.run.peak_rss_bytes);
  } else {
    j.null("peak_rss_bytes");
  }

  // Every particle keeps its volume, so the fluid volume changes only if particles are lost.
  j.begin_object("volume_drift");
  j.value("fluid_particles_initial", count(d.fluid_initial));
  j.value("fluid_particles_final", count(d.fluid_final));
  j.value("relative_change", d.fluid_initial ? (static_cast<double>(d.fluid_final) -
                                                static_cast<double>(d.fluid_initial)) /
                                                   static_cast<double>(d.fluid_initial)
                                             : std::nan(""));
  j.value("density_error_mean_first", d.density_error_first);
  j.value("density_error_mean_last", d.density_error_last);
  j.value(
      "density_error_note",
      std::string("mean over interior fluid particles (no free-surface particle within the "
                  "kernel support) at the first snapshot with free-surface flags (first) and "
                  "the last one (last) of C_i/C0 - 1, C_i = sum_j V_j w_ij over fluid, wall and "
                  "dummy particles in the computational "
                  "plane, C0 the full-lattice value; "
                  "positive = compressed"));
  j.end_object();

  // Older summaries scored another depth under the same keys: the definition is named, so a
  // reader comparing runs can tell.
  if (!d.gauges.empty())
    j.value("gauge_depth_note",
            std::string("depth_definition \"vol\": the fluid particles' volume in the strip "
                        "x_g - dx <= x < x_g + dx over 2 dx (max_depth_m, arrival_sim_s, rmse_m, "
                        "mean_diff_m; gauges.csv <name>_depth_m); \"top\": the highest fluid "
                        "particle with |x - x_g| < dx, + dx/2, - the bed at x_g, 0 if none "
                        "(rmse_top_m, mean_diff_top_m; gauges.csv <name>_top_m)"));
  j.begin_array("gauges");
  for (const auto& g : d.gauges) {
    j.begin_object();
    j.value("name", g.name);
    j.value("x_m", g.x);
    j.value("depth_definition", std::string("vol"));
    j.value("max_depth_m", g.max_depth);
    j.value("arrival_sim_s", g.arrival_sim);
    if (g.reference_file) {
      j.value("reference_label", *g.reference_label);
      j.value("reference_file", *g.reference_file);
      j.value("reference_points", count(g.comparison.points));
      j.value("rmse_m", g.comparison.rmse);
      j.value("mean_diff_m", g.comparison.mean_diff);
      j.value("rmse_top_m", g.comparison_top.rmse);
      j.value("mean_diff_top_m", g.comparison_top.mean_diff);
      j.value("arrival_exp_s", g.arrival_exp);
    }
    j.end_object();
  }
  j.end_array();

  j.value("column_width_m", d.column_width);
  j.begin_array("fronts");
  for (const auto& f : d.fronts) {
    j.begin_object();
    j.value("reference_label", f.label);
    j.value("reference_file", f.file);
    j.value("reference_points", count(f.comparison.points));
    j.value("rmse_Z", f.comparison.rmse);
    j.value("mean_diff_Z", f.comparison.mean_diff);
    j.end_object();
  }
  j.end_array();

  if (d.cavity) {
    const auto& c = *d.cavity;
    j.begin_object("cavity");
    j.value("re", c.re);
    j.value("u_rmse", c.u_rmse);
    j.value("v_rmse", c.v_rmse);
    j.value("resolution", c.resolution);
    j.value("dx_m", c.dx);
    j.value("time_s", c.time);
    j.value("u_points", count(c.u_points));
    j.value("v_points", count(c.v_points));
    j.value("u_reference", c.u_ref ? c.u_ref->file + " [" + c.u_ref->column + "]" : "");
    j.value("v_reference", c.v_ref ? c.v_ref->file + " [" + c.v_ref->column + "]" : "");
    j.value("kinetic_energy_m4_per_s2", c.kinetic_energy);
    j.value("kinetic_energy_change_last_tenth", c.kinetic_energy_change);
    j.value("note", std::string("RMSE of u/U on x = L/2 and v/U on y = H/2 over the reference's "
                                "interior points (end points are boundary values), sampled by a "
                                "Shepard-normalised kernel sum of the fluid particles of the "
                                "last snapshot; resolution = L/dx"));
    j.end_object();
  }
  j.end_object();
  return j.str();
}

}  // namespace bfsph::post
