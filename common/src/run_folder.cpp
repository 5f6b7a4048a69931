#include "bfsph/run_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "bfsph/atomic_file.hpp"
#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/particles_h5.hpp"
#include "bfsph/timestamp.hpp"
#include "bfsph/version.hpp"

namespace bfsph {

namespace fs = std::filesystem;

fs::path run_file_path(const fs::path& out_dir) {
  return out_dir / "run.h5";
}
fs::path checkpoint_path(const fs::path& out_dir) {
  return out_dir / "checkpoint.h5";
}
fs::path snapshot_dir(const fs::path& out_dir) {
  return out_dir / "snapshots";
}

fs::path snapshot_path(const fs::path& out_dir, std::int64_t index) {
  char name[40];
  std::snprintf(name, sizeof name, "snap_%06lld.h5", static_cast<long long>(index));
  return snapshot_dir(out_dir) / name;
}

namespace {

// The number of a snapshot's file name snap_<digits>.h5, none for any other name.
std::optional<std::int64_t> snapshot_index(std::string_view name) {
  constexpr std::string_view prefix = "snap_", suffix = ".h5";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return std::nullopt;
  const auto digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  std::int64_t index = 0;
  if (!all_digits(digits)) return std::nullopt;
  const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (err != std::errc()) return std::nullopt;
  return index;
}

bool is_snapshot_name(std::string_view name) {
  return snapshot_index(name).has_value();
}

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& out_dir) {
  // Only one solver writes a run folder (it holds the folder lock, bfsph/folder_lock.hpp): any
  // temporary of its files is a killed run's.
  // The preprocessor's too: it cannot be writing while the solver holds the lock.
  return remove_temporaries(
             out_dir,
             [](std::string_view t) {
               return t == "run.h5" || t == "checkpoint.h5" || is_preprocess_output(t);
             },
             true) +
         remove_temporaries(snapshot_dir(out_dir), is_snapshot_name, true);
}

// ---- run.h5 -------------------------------------------------------------------------------------

namespace {

// The root attribute run_identity of run.h5, a checkpoint or a snapshot; "" in one written
// before identities were kept.
std::string stored_run_identity(const H5File& file) {
  return file.has_attribute("/", "run_identity") ? file.attribute_text("/", "run_identity") : "";
}

// Everything write_run_file puts in run.h5. finish_run_file reads it back from the file rather
// than asking the caller to keep the case around until the end of the run.
struct RunStart {
  std::string run_identity;
  double dx = 0;
  std::int64_t threads = 0;
  std::string started;
  std::string code_version, code_commit;  // of the bfsph-solve that started the run
  std::string resolved_toml;
  std::vector<double> bottom_x, bottom_h, bottom_dh, bottom_d2h;
  std::vector<double> knots, values, moments;
  std::vector<std::int64_t> wall_id;
  std::vector<double> wall_xi, wall_zeta, wall_x, wall_y;
  std::vector<std::int32_t> wall_kind;
};

void write_start(H5File& file, const RunStart& s) {
  file.set_attribute("/", "format", std::string(run_file_format));
  file.set_attribute("/", "version", run_file_version);
  file.set_attribute("/", "dx", s.dx);
  file.set_attribute("/", "threads", s.threads);
  file.set_attribute("/", "started", s.started);
  file.set_attribute("/", "bfsph_version", s.code_version);
  file.set_attribute("/", "bfsph_commit", s.code_commit);
  file.set_attribute("/", "run_identity", s.run_identity);
  file.write_text("/case", s.resolved_toml);
  file.write("/bottom/x", s.bottom_x);
  file.write("/bottom/h", s.bottom_h);
  file.write("/bottom/dh", s.bottom_dh);
  file.write("/bottom/d2h", s.bottom_d2h);
  file.write("/bottom/spline/knots", s.knots);
  file.write("/bottom/spline/values", s.values);
  file.write("/bottom/spline/moments", s.moments);
  file.write("/walls/id", s.wall_id);
  file.write("/walls/xi", s.wall_xi);
  file.write("/walls/zeta", s.wall_zeta);
  file.write("/walls/x", s.wall_x);
  file.write("/walls/y", s.wall_y);
  file.write("/walls/kind", s.wall_kind);
}

RunStart read_start(const H5File& file) {
  require_format(file, run_file_format, run_file_version);
  RunStart s;
  s.dx = file.attribute_double("/", "dx");
  s.threads = file.attribute_int("/", "threads");
  s.started = file.attribute_text("/", "started");
  // Not in a run.h5 written before the commit was recorded.
  if (file.has_attribute("/", "bfsph_commit")) {
    s.code_version = file.attribute_text("/", "bfsph_version");
    s.code_commit = file.attribute_text("/", "bfsph_commit");
  }
  s.run_identity = stored_run_identity(file);
  s.resolved_toml = file.read_text("/case");
  s.bottom_x = file.read_doubles("/bottom/x");
  s.bottom_h = file.read_doubles("/bottom/h");
  s.bottom_dh = file.read_doubles("/bottom/dh");
  s.bottom_d2h = file.read_doubles("/bottom/d2h");
  s.knots = file.read_doubles("/bottom/spline/knots");
  s.values = file.read_doubles("/bottom/spline/values");
  s.moments = file.read_doubles("/bottom/spline/moments");
  s.wall_id = file.read_int64("/walls/id");
  s.wall_xi = file.read_doubles("/walls/xi");
  s.wall_zeta = file.read_doubles("/walls/zeta");
  s.wall_x = file.read_doubles("/walls/x");
  s.wall_y = file.read_doubles("/walls/y");
  s.wall_kind = file.read_int32("/walls/kind");
  return s;
}

template <class... Sizes>
bool all_equal(std::size_t n, Sizes... sizes) {
  return ((sizes == n) && ...);
}

std::string join_lines(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += '\n';
    out += names[k];
  }
  return out;
}

}  // namespace

void StepLog::add(std::int64_t step_, double time_, double dt_, int ppe_iterations_,
                  double ppe_residual_) {
  step.push_back(step_);
  time.push_back(time_);
  dt.push_back(dt_);
  ppe_iterations.push_back(ppe_iterations_);
  ppe_residual.push_back(ppe_residual_);
}

StepLog StepLog::first(std::size_t n) const {
  n = std::min(n, size());
  const auto head = [n](const auto& v) {
    return std::decay_t<decltype(v)>(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  };
  StepLog out{head(step), head(time), head(dt), head(ppe_iterations), head(ppe_residual), monitors};
  for (auto& m : out.monitors)
    for (auto& column : m.values) column.resize(std::min(n, column.size()));
  return out;
}

ProcessRecord begin_process_record(std::int64_t start_step, double start_time, int threads) {
  ProcessRecord r;
  r.start_step = start_step;
  r.start_time = start_time;
  r.threads = threads;
  r.started = utc_timestamp();
  r.version = version();
  r.commit = commit();
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  r.host = host;
  return r;
}

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

void write_step_log(H5File& file, const StepLog& log) {
  file.write("/log/step", log.step);
  file.write("/log/time", log.time);
  file.write("/log/dt", log.dt);
  file.write("/log/ppe_iterations", log.ppe_iterations);
  file.write("/log/ppe_residual", log.ppe_residual);
  for (const auto& m : log.monitors) {
    if (m.values.size() != m.columns.size() || m.units.size() != m.columns.size())
      throw std::invalid_argument("monitor " + m.name + ": columns, units and values disagree");
    for (std::size_t k = 0; k < m.columns.size(); ++k) {
      if (m.values[k].size() != log.size())
        throw std::invalid_argument("monitor " + m.name + "/" + m.columns[k] + ": " +
                                    std::to_string(m.values[k].size()) + " rows for " +
                                    std::to_string(log.size()) + " steps");
      const auto path = "/monitors/" + m.name + "/" + m.columns[k];
      file.write(path, m.values[k]);
      file.set_attribute(path, "unit", m.units[k]);
    }
    for (const auto& [key, value] : m.attributes)
      if (!m.columns.empty()) file.set_attribute("/monitors/" + m.name, key, value);
  }
}

void write_process_records(H5File& file, const std::vector<ProcessRecord>& records) {
  if (records.empty()) return;
  std::vector<std::int64_t> start_step, steps, threads;
  std::vector<double> start_time, wall;
  std::vector<std::string> started, versions, commits, hosts;
  for (const auto& r : records) {
    start_step.push_back(r.start_step);
    steps.push_back(r.steps);
    threads.push_back(r.threads);
    start_time.push_back(r.start_time);
    wall.push_back(r.wall_seconds);
    started.push_back(r.started);
    versions.push_back(r.version);
    commits.push_back(r.commit);
    hosts.push_back(r.host);
  }
  const std::string g = "/monitors/processes/";
  file.write(g + "start_step", start_step);
  file.write(g + "start_time", start_time);
  file.write(g + "steps", steps);
  file.write(g + "threads", threads);
  file.write(g + "wall_seconds", wall);
  file.set_attribute(g + "start_time", "unit", std::string("s"));
  file.set_attribute(g + "wall_seconds", "unit", std::string("s"));
  // Text, one line per process (the HDF5 text layer holds scalar strings only).
  file.write_text(g + "started", join_lines(started));
  file.write_text(g + "version", join_lines(versions));
  file.write_text(g + "commit", join_lines(commits));
  file.write_text(g + "host", join_lines(hosts));
}

}  // namespace

std::vector<ProcessRecord> read_process_records(const fs::path& out_dir) {
  const auto path = run_file_path(out_dir);
  if (!fs::exists(path)) return {};
  const auto file = H5File::open_read(path);
  const std::string g = "/monitors/processes/";
  if (!file.exists(g + "start_step")) return {};
  const auto start_step = file.read_int64(g + "start_step");
  const auto start_time = file.read_doubles(g + "start_time");
  const auto steps = file.read_int64(g + "steps");
  const auto threads = file.read_int64(g + "threads");
  const auto wall = file.read_doubles(g + "wall_seconds");
  const auto started = split_lines(file.read_text(g + "started"));
  const auto versions = split_lines(file.read_text(g + "version"));
  const auto commits = split_lines(file.read_text(g + "commit"));
  const auto hosts = split_lines(file.read_text(g + "host"));
  const auto n = start_step.size();
  if (!all_equal(n, start_time.size(), steps.size(), threads.size(), wall.size(), started.size(),
                 versions.size(), commits.size(), hosts.size()))
    throw InputError(path.string() + ": the /monitors/processes records have different lengths");
  std::vector<ProcessRecord> out(n);
  for (std::size_t k = 0; k < n; ++k)
    out[k] = {start_step[k], steps[k],    threads[k], start_time[k], wall[k],
              started[k],    versions[k], commits[k], hosts[k]};
  return out;
}

void write_run_file(const fs::path& out_dir, const CaseData& case_data,
                    const std::string& resolved_toml, int threads) {
  RunStart s;
  s.run_identity = run_identity(case_data);
  s.dx = case_data.dx;
  s.threads = threads;
  s.started = utc_timestamp();
  s.code_version = version();
  s.code_commit = commit();
  s.resolved_toml = resolved_toml;
  s.bottom_x = case_data.samples.x;
  s.bottom_h = case_data.samples.h;
  s.bottom_dh = case_data.samples.dh;
  s.bottom_d2h = case_data.samples.d2h;
  s.knots = case_data.bottom.knots();
  s.values = case_data.bottom.values();
  s.moments = case_data.bottom.moments();
  const auto& pa = case_data.particles;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] == static_cast<std::int32_t>(ParticleKind::fluid)) continue;
    s.wall_id.push_back(pa.id[i]);
    s.wall_xi.push_back(pa.xi[i]);
    s.wall_zeta.push_back(pa.zeta[i]);
    s.wall_x.push_back(pa.xi[i]);
    s.wall_y.push_back(pa.zeta[i] + case_data.bottom.value(pa.xi[i]));
    s.wall_kind.push_back(pa.kind[i]);
  }
  fs::create_directories(out_dir);
  write_atomically(run_file_path(out_dir), [&](const fs::path& tmp) {
    auto file = H5File::create(tmp);
    write_start(file, s);
    file.close();
  });
}

std::string check_run_file(const fs::path& out_dir) {
  return read_start(H5File::open_read(run_file_path(out_dir))).run_identity;
}

std::string read_run_identity(const fs::path& file, const char* format, std::int64_t version) {
  const auto f = H5File::open_read(file);
  require_format(f, format, version);
  return stored_run_identity(f);
}

void require_same_run(const fs::path& file, const std::string& found, const fs::path& case_file,
                      const std::string& expected) {
  if (found == expected) return;
  if (found.empty())
    throw InputError(file.string() +
                     ": has no run identity (written before bfsph kept one), so "
                     "it cannot be matched with " +
                     case_file.string() + "; solve the case again without --restart");
  throw InputError(file.string() + ": belongs to a run of another case than " + case_file.string() +
                   " (run identity " + printable(found) + ", the case's " + expected +
                   "; the physics or particles differ): solve the case again without --restart");
}

std::size_t clear_previous_run(const fs::path& out_dir) {
  std::size_t removed = remove_temporaries(snapshot_dir(out_dir), is_snapshot_name, true);
  std::error_code ec;
  for (const auto& p : list_snapshots(out_dir))
    if (fs::remove(p, ec)) ++removed;
  if (fs::remove(checkpoint_path(out_dir), ec)) ++removed;
  return removed;
}

void finish_run_file(const fs::path& out_dir, const RunSummary& summary) {
  const auto path = run_file_path(out_dir);
  const auto& log = summary.log;
  const auto require_per_phase = [&](std::size_t size, const char* what) {
    if (size != summary.phase_names.size())
      throw RunError(path.string() + ": " + std::to_string(summary.phase_names.size()) +
                     " timing phase names but " + std::to_string(size) + " " + what);
  };
  require_per_phase(summary.phase_seconds.size(), "times");
  if (!summary.phase_peak_raise_bytes.empty())
    require_per_phase(summary.phase_peak_raise_bytes.size(), "peak raises");
  const auto require_per_step = [&](std::size_t size) {
    if (size != static_cast<std::size_t>(summary.process_steps))
      throw RunError(path.string() + ": a per-step time series holds " + std::to_string(size) +
                     " steps, the process took " + std::to_string(summary.process_steps));
  };
  if (!summary.phase_step_seconds.empty()) {
    require_per_phase(summary.phase_step_seconds.size(), "per-step time series");
    for (const auto& series : summary.phase_step_seconds) require_per_step(series.size());
    require_per_step(summary.step_wall_seconds.size());
  }
  const auto n = log.step.size();
  if (log.time.size() != n || log.dt.size() != n || log.ppe_iterations.size() != n ||
      log.ppe_residual.size() != n)
    throw RunError(path.string() + ": the per-step log arrays have different lengths");

  RunStart start;
  try {
    start = read_start(H5File::open_read(path));
  } catch (const InputError& e) {
    // Our own file from the start of this run: if it is gone or damaged, the run's output is.
    throw RunError(std::string("cannot finish the run file: ") + e.what());
  }
  write_atomically(path, [&](const fs::path& tmp) {
    auto file = H5File::create(tmp);
    write_start(file, start);
    file.set_attribute("/", "steps", summary.steps);
    file.set_attribute("/", "process_steps", summary.process_steps);
    file.set_attribute("/", "process_threads", summary.process_threads);
    file.set_attribute("/", "end_time", summary.end_time);
    file.set_attribute("/", "wall_seconds", summary.wall_seconds);
    file.set_attribute("/", "status", summary.status);
    file.write_text("/timing/names", join_lines(summary.phase_names));
    file.write("/timing/seconds", summary.phase_seconds);
    const std::int64_t peak[] = {summary.peak_rss_bytes};
    file.write("/timing/peak_rss_bytes", std::span<const std::int64_t>(peak));
    const std::int64_t peak_start[] = {summary.peak_rss_start_bytes};
    file.write("/timing/peak_rss_start_bytes", std::span<const std::int64_t>(peak_start));
    file.write("/timing/peak_raise_bytes",
               std::span<const std::int64_t>(summary.phase_peak_raise_bytes));
    for (std::size_t k = 0; k < summary.phase_step_seconds.size(); ++k)
      file.write("/timing/step_seconds/" + summary.phase_names[k], summary.phase_step_seconds[k]);
    if (!summary.phase_step_seconds.empty())
      file.write("/timing/step_wall_seconds", summary.step_wall_seconds);
    write_step_log(file, log);
    write_process_records(file, summary.processes);
    file.close();
  });
}

// ---- snapshots ----------------------------------------------------------------------------------

namespace {

void check_state_shape(const SolverState& state) {
  const auto& pa = state.particles;
  const auto n = pa.size();
  if (pa.id.size() != n || pa.kind.size() != n || pa.zeta.size() != n || pa.u.size() != n ||
      pa.v.size() != n || pa.p.size() != n || pa.volume.size() != n)
    throw std::invalid_argument("SolverState: particle arrays have different lengths");
  if (!state.free_surface.empty() && state.free_surface.size() != n)
    throw std::invalid_argument("SolverState: free_surface has " +
                                std::to_string(state.free_surface.size()) + " entries for " +
                                std::to_string(n) + " particles");
}

}  // namespace

void write_snapshot(const fs::path& out_dir, const SolverState& state, const CubicSpline& bottom) {
  check_state_shape(state);
  const auto& pa = state.particles;
  // In id order whatever order particles.reorder_interval keeps them in memory, so that entry k
  // of every snapshot is the same particle.
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.kind[i] == static_cast<std::int32_t>(ParticleKind::fluid)) fluid.push_back(i);
  const auto by_id = [&](std::size_t a, std::size_t b) { return pa.id[a] < pa.id[b]; };
  if (!std::is_sorted(fluid.begin(), fluid.end(), by_id))
    std::sort(fluid.begin(), fluid.end(), by_id);
  Snapshot s;
  for (const auto i : fluid) {
    s.id.push_back(pa.id[i]);
    s.xi.push_back(pa.xi[i]);
    s.zeta.push_back(pa.zeta[i]);
    s.x.push_back(pa.xi[i]);
    s.y.push_back(pa.zeta[i] + bottom.value(pa.xi[i]));
    s.u.push_back(pa.u[i]);
    s.v.push_back(pa.v[i]);
    s.p.push_back(pa.p[i]);
    s.free_surface.push_back(state.free_surface.empty() ? 0 : state.free_surface[i]);
  }
  fs::create_directories(snapshot_dir(out_dir));
  write_atomically(snapshot_path(out_dir, state.output_index), [&](const fs::path& tmp) {
    auto file = H5File::create(tmp);
    file.checksum_datasets();
    file.set_attribute("/", "format", std::string(snapshot_format));
    file.set_attribute("/", "version", snapshot_version);
    file.set_attribute("/", "time", state.time);
    file.set_attribute("/", "step", state.step);
    file.set_attribute("/", "index", state.output_index);
    file.set_attribute("/", "run_identity", state.run_identity);
    file.write("/id", s.id);
    constexpr auto f32 = Storage::float32;
    file.write("/xi", s.xi, f32);
    file.write("/zeta", s.zeta, f32);
    file.write("/x", s.x, f32);
    file.write("/y", s.y, f32);
    file.write("/u", s.u, f32);
    file.write("/v", s.v, f32);
    file.write("/p", s.p, f32);
    file.write("/free_surface", s.free_surface);
    file.close();
  });
}

Snapshot read_snapshot(const fs::path& path) {
  const auto file = H5File::open_read(path);
  require_format(file, snapshot_format, snapshot_version);
  Snapshot s;
  s.run_identity = stored_run_identity(file);
  s.time = file.attribute_double("/", "time");
  s.step = file.attribute_int("/", "step");
  s.id = file.read_int64("/id");
  s.xi = file.read_doubles("/xi");
  s.zeta = file.read_doubles("/zeta");
  s.x = file.read_doubles("/x");
  s.y = file.read_doubles("/y");
  s.u = file.read_doubles("/u");
  s.v = file.read_doubles("/v");
  s.p = file.read_doubles("/p");
  s.free_surface = file.read_int32("/free_surface");
  if (!all_equal(s.id.size(), s.xi.size(), s.zeta.size(), s.x.size(), s.y.size(), s.u.size(),
                 s.v.size(), s.p.size(), s.free_surface.size()))
    throw InputError(path.string() + ": the particle datasets have different lengths");
  return s;
}

void require_snapshot_folder(const fs::path& out_dir) {
  const auto dir = snapshot_dir(out_dir);
  std::error_code ec;
  const auto status = fs::symlink_status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(fs::status(dir, ec)))
    throw InputError(dir.string() +
                     ": is not a folder (bfsph-solve writes the snapshots there); "
                     "move it away");
}

std::vector<fs::path> list_snapshots(const fs::path& out_dir) {
  const auto dir = snapshot_dir(out_dir);
  std::vector<std::pair<std::int64_t, fs::path>> found;
  std::error_code ec;
  require_snapshot_folder(out_dir);
  if (!fs::is_directory(dir, ec)) return {};
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto index = snapshot_index(entry.path().filename().string());
    if (!index || !entry.is_regular_file(ec)) continue;
    found.emplace_back(*index, entry.path());
  }
  // By number, not by name: past snap_999999 the names stop sorting in output order.
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  out.reserve(found.size());
  for (auto& [index, path] : found) out.push_back(std::move(path));
  return out;
}

// ---- checkpoint ---------------------------------------------------------------------------------

void write_checkpoint(const fs::path& out_dir, const SolverState& state, const StepLog& log) {
  check_state_shape(state);
  const auto& pa = state.particles;
  fs::create_directories(out_dir);
  write_atomically(checkpoint_path(out_dir), [&](const fs::path& tmp) {
    auto file = H5File::create(tmp);
    file.checksum_datasets();
    file.set_attribute("/", "format", std::string(checkpoint_format));
    file.set_attribute("/", "version", checkpoint_version);
    file.set_attribute("/", "time", state.time);
    file.set_attribute("/", "step", state.step);
    file.set_attribute("/", "dt", state.dt);
    file.set_attribute("/", "next_output_time", state.next_output_time);
    file.set_attribute("/", "max_speed", state.max_speed);
    file.set_attribute("/", "output_index", state.output_index);
    file.set_attribute("/", "written", utc_timestamp());
    file.set_attribute("/", "run_identity", state.run_identity);
    write_particles(file, "/particles", pa);
    file.write("/free_surface", state.free_surface);
    file.write("/accel_x", state.accel_x);
    file.write("/accel_y", state.accel_y);
    write_step_log(file, log);
    file.close();
  });
}

SolverState read_checkpoint(const fs::path& path) {
  const auto file = H5File::open_read(path);
  require_format(file, checkpoint_format, checkpoint_version);
  SolverState s;
  s.run_identity = stored_run_identity(file);
  s.time = file.attribute_double("/", "time");
  s.step = file.attribute_int("/", "step");
  s.dt = file.attribute_double("/", "dt");
  s.next_output_time = file.attribute_double("/", "next_output_time");
  s.max_speed = file.attribute_double("/", "max_speed");
  s.output_index = file.attribute_int("/", "output_index");
  s.particles = read_particles(file, "/particles");
  auto& pa = s.particles;
  s.free_surface = file.read_int32("/free_surface");
  const auto n = pa.xi.size();
  // Per-particle arrays may be empty (not kept yet), never of another length.
  const auto require_length = [&](const char* name, std::size_t size) {
    if (size != 0 && size != n)
      throw InputError(path.string() + ": " + name + " has " + std::to_string(size) +
                       " entries for " + std::to_string(n) + " particles");
  };
  require_length("/free_surface", s.free_surface.size());
  for (auto [a, name] : {std::pair{&s.accel_x, "/accel_x"}, std::pair{&s.accel_y, "/accel_y"}}) {
    if (file.exists(name)) *a = file.read_doubles(name);
    require_length(name, a->size());
    if (a->empty()) a->assign(n, 0.0);  // not kept (older files) or not stepped yet
  }
  for (auto k : pa.kind)
    if (k < 0 || k > 2)
      throw InputError(path.string() + ": /particles/kind holds " + std::to_string(k) +
                       " (expected 0 fluid, 1 wall, 2 dummy)");
  if (s.step < 0 || s.output_index < 0)
    throw InputError(path.string() + ": negative step (" + std::to_string(s.step) +
                     ") or output_index (" + std::to_string(s.output_index) + ")");
  return s;
}

StepLog read_checkpoint_log(const fs::path& path, const std::vector<MonitorSeries>& layout) {
  const auto file = H5File::open_read(path);
  require_format(file, checkpoint_format, checkpoint_version);
  StepLog log;
  if (!file.exists("/log/step")) return log;
  log.step = file.read_int64("/log/step");
  log.time = file.read_doubles("/log/time");
  log.dt = file.read_doubles("/log/dt");
  log.ppe_iterations = file.read_int32("/log/ppe_iterations");
  log.ppe_residual = file.read_doubles("/log/ppe_residual");
  if (!all_equal(log.step.size(), log.time.size(), log.dt.size(), log.ppe_iterations.size(),
                 log.ppe_residual.size()))
    throw InputError(path.string() + ": the /log arrays have different lengths");
  for (const auto& m : layout) {
    MonitorSeries series{m.name, m.columns, m.units, {}, m.attributes};
    for (const auto& column : m.columns) {
      const auto name = "/monitors/" + m.name + "/" + column;
      auto values = file.exists(name) ? file.read_doubles(name)
                                      : std::vector<double>(log.size(), std::nan(""));
      if (values.size() != log.size())
        throw InputError(path.string() + ": " + name + " has " + std::to_string(values.size()) +
                         " rows for " + std::to_string(log.size()) + " steps");
      series.values.push_back(std::move(values));
    }
    log.monitors.push_back(std::move(series));
  }
  return log;
}

}  // namespace bfsph
