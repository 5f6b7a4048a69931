#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "bfsph/error.hpp"
#include "bfsph/h5_file.hpp"
#include "bfsph/run_folder.hpp"
#include "temp_dir.hpp"

namespace bfsph {
namespace {

namespace fs = std::filesystem;

const CubicSpline& bump() {
  static const CubicSpline spline({0, 1, 2, 3, 4}, {0, 0.1, 0.3, 0.1, 0});
  return spline;
}

// Fluid particles with awkward (non-float-representable) values, interleaved with walls and
// dummies so that filtering by kind is exercised.
SolverState sample_state() {
  SolverState s;
  auto& pa = s.particles;
  for (int i = 0; i < 30; ++i) {
    const auto kind = i % 5 == 0   ? ParticleKind::wall
                      : i % 7 == 0 ? ParticleKind::dummy
                                   : ParticleKind::fluid;
    pa.add(100 + i, kind, 0.1 * i + 1.0 / 3.0, 0.01 * i + 1e-9, 0.01);
    pa.u.back() = std::sin(i) / 7.0;
    pa.v.back() = std::cos(i) / 11.0;
    pa.p.back() = 9810.0 * (0.3 - 0.01 * i) + 1.0 / 7.0;
    s.free_surface.push_back(i % 3 == 0);
    s.accel_x.push_back(std::cos(3.0 * i) * 9.81);
    s.accel_y.push_back(-std::sin(2.0 * i) / 3.0);
  }
  s.time = 1.0 / 3.0;
  s.step = 12345;
  s.dt = 2.2e-3 / 3.0;
  s.next_output_time = 0.4;
  s.max_speed = 1.25;
  s.output_index = 4;
  return s;
}

CaseData sample_case() {
  CaseData d;
  d.resolved_toml = "[case]\nname = \"bump\"\n";
  d.dx = 0.1;
  d.bottom = bump();
  for (int k = 0; k <= 40; ++k) {
    const double x = 0.1 * k;
    const auto b = d.bottom(x);
    d.samples.x.push_back(x);
    d.samples.h_input.push_back(b.h);
    d.samples.h.push_back(b.h);
    d.samples.dh.push_back(b.dh);
    d.samples.d2h.push_back(b.d2h);
  }
  d.particles = sample_state().particles;
  return d;
}

std::vector<std::string> temporary_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().starts_with(".")) out.push_back(e.path().string());
  return out;
}

template <class F>
void expect_input_error_naming(const fs::path& file, F&& read, const std::string& also = "") {
  try {
    read();
    FAIL() << "expected an InputError for " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
    if (!also.empty()) {
      EXPECT_NE(what.find(also), std::string::npos) << what;
    }
  }
}

TEST(Snapshot, RoundTripsFluidParticlesAtFloatPrecision) {
  testing::TempDir dir;
  const auto state = sample_state();
  write_snapshot(dir.path(), state, bump());
  const auto path = dir.path() / "snapshots" / "snap_000004.h5";
  ASSERT_TRUE(fs::exists(path));
  EXPECT_TRUE(temporary_files(dir.path()).empty());

  const auto snap = read_snapshot(path);
  EXPECT_DOUBLE_EQ(snap.time, state.time);
  EXPECT_EQ(snap.step, state.step);
  const auto& pa = state.particles;
  std::size_t k = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] != 0) continue;
    ASSERT_LT(k, snap.size());
    EXPECT_EQ(snap.id[k], pa.id[i]);
    auto near = [](double got, double want) {
      EXPECT_NEAR(got, want, 1e-6 * std::max(1.0, std::abs(want)));
    };
    near(snap.xi[k], pa.xi[i]);
    near(snap.zeta[k], pa.zeta[i]);
    near(snap.x[k], pa.xi[i]);
    near(snap.y[k], pa.zeta[i] + bump().value(pa.xi[i]));
    near(snap.u[k], pa.u[i]);
    near(snap.v[k], pa.v[i]);
    near(snap.p[k], pa.p[i]);
    EXPECT_EQ(snap.free_surface[k], state.free_surface[i]);
    ++k;
  }
  EXPECT_EQ(k, snap.size());
  EXPECT_EQ(snap.size(), pa.count(ParticleKind::fluid));
  // Stored as float32: the round trip is not exact for a value like 1/3.
  EXPECT_NE(snap.xi[0], pa.xi[1]);
}

TEST(Snapshot, EmptyFreeSurfaceIsWrittenAsZeros) {
  testing::TempDir dir;
  auto state = sample_state();
  state.free_surface.clear();
  write_snapshot(dir.path(), state, bump());
  const auto snap = read_snapshot(snapshot_path(dir.path(), state.output_index));
  EXPECT_TRUE(std::all_of(snap.free_surface.begin(), snap.free_surface.end(),
                          [](int f) { return f == 0; }));
  EXPECT_EQ(snap.free_surface.size(), snap.size());
}

TEST(Snapshot, ListIsInOutputOrderAndIgnoresTemporaryFiles) {
  testing::TempDir dir;
  auto state = sample_state();
  for (std::int64_t index : {10, 2, 0, 1000000, 7}) {
    state.output_index = index;
    write_snapshot(dir.path(), state, bump());
  }
  dir.write("snapshots/.snap_000011.h5.tmp123", "partial");
  dir.write("snapshots/snap_000012.h5.tmp", "not a snapshot name");
  dir.write("snapshots/snap_abc.h5", "not a number");
  dir.write("snapshots/notes.txt", "");
  const auto list = list_snapshots(dir.path());
  std::vector<std::string> names;
  for (const auto& p : list) names.push_back(p.filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"snap_000000.h5", "snap_000002.h5", "snap_000007.h5",
                                             "snap_000010.h5", "snap_1000000.h5"}));
  EXPECT_TRUE(list_snapshots(dir.path() / "nowhere").empty());
}

TEST(Snapshot, TruncatedAndForeignFilesAreInputErrors) {
  testing::TempDir dir;
  const auto state = sample_state();
  write_snapshot(dir.path(), state, bump());
  const auto path = snapshot_path(dir.path(), state.output_index);
  fs::resize_file(path, fs::file_size(path) / 2);
  expect_input_error_naming(path, [&] { read_snapshot(path); });

  write_checkpoint(dir.path(), state);
  const auto other = checkpoint_path(dir.path());
  expect_input_error_naming(
      other, [&] { read_snapshot(other); }, "bfsph-snapshot");
  expect_input_error_naming(dir.path() / "missing.h5",
                            [&] { read_snapshot(dir.path() / "missing.h5"); });
}

TEST(Checkpoint, RoundTripsExactly) {
  testing::TempDir dir;
  const auto state = sample_state();
  write_checkpoint(dir.path(), state);
  EXPECT_TRUE(temporary_files(dir.path()).empty());
  const auto back = read_checkpoint(dir.path() / "checkpoint.h5");
  EXPECT_EQ(back.particles.id, state.particles.id);
  EXPECT_EQ(back.particles.kind, state.particles.kind);
  EXPECT_EQ(back.particles.xi, state.particles.xi);
  EXPECT_EQ(back.particles.zeta, state.particles.zeta);
  EXPECT_EQ(back.particles.u, state.particles.u);
  EXPECT_EQ(back.particles.v, state.particles.v);
  EXPECT_EQ(back.particles.p, state.particles.p);
  EXPECT_EQ(back.free_surface, state.free_surface);
  EXPECT_EQ(back.accel_x, state.accel_x);
  EXPECT_EQ(back.accel_y, state.accel_y);
  EXPECT_EQ(back.time, state.time);
  EXPECT_EQ(back.step, state.step);
  EXPECT_EQ(back.dt, state.dt);
  EXPECT_EQ(back.next_output_time, state.next_output_time);
  EXPECT_EQ(back.max_speed, state.max_speed);
  EXPECT_EQ(back.output_index, state.output_index);
}

TEST(Checkpoint, LargeStateRoundTripsExactlyThroughCompression) {
  testing::TempDir dir;
  SolverState state;
  for (int i = 0; i < 10000; ++i) {
    state.particles.add(i, ParticleKind::fluid, std::sqrt(i + 0.5), std::exp(-1e-3 * i),
                        1e-4 * (1 + i % 3));
    state.particles.p.back() = std::log1p(i) * M_PI;
    state.free_surface.push_back(i % 2);
  }
  state.dt = 1e-4;
  write_checkpoint(dir.path(), state);
  const auto back = read_checkpoint(checkpoint_path(dir.path()));
  EXPECT_EQ(back.particles.xi, state.particles.xi);
  EXPECT_EQ(back.particles.zeta, state.particles.zeta);
  EXPECT_EQ(back.particles.p, state.particles.p);
  EXPECT_EQ(back.free_surface, state.free_surface);
  // A state without the last step's accelerations (none kept yet) reads back as at rest.
  EXPECT_EQ(back.accel_x, std::vector<double>(10000, 0.0));
  EXPECT_EQ(back.accel_y, std::vector<double>(10000, 0.0));
}

TEST(Checkpoint, CarriesTheStepLogForARestart) {
  testing::TempDir dir;
  const auto state = sample_state();
  StepLog log;
  for (int k = 1; k <= 5; ++k) log.add(k, 0.01 * k / 3.0, 1e-3 / 3.0, k % 3, 1e-9 / k);
  write_checkpoint(dir.path(), state, log);
  const auto back = read_checkpoint_log(checkpoint_path(dir.path()));
  EXPECT_EQ(back.step, log.step);
  EXPECT_EQ(back.time, log.time);
  EXPECT_EQ(back.dt, log.dt);
  EXPECT_EQ(back.ppe_iterations, log.ppe_iterations);
  EXPECT_EQ(back.ppe_residual, log.ppe_residual);
  write_checkpoint(dir.path(), state);  // no log: an empty one, not an error
  EXPECT_EQ(read_checkpoint_log(checkpoint_path(dir.path())).size(), 0u);
}

TEST(Checkpoint, OverwriteLeavesNoTemporaryFile) {
  testing::TempDir dir;
  auto state = sample_state();
  write_checkpoint(dir.path(), state);
  state.step += 1;
  write_checkpoint(dir.path(), state);
  EXPECT_TRUE(temporary_files(dir.path()).empty());
  EXPECT_EQ(read_checkpoint(checkpoint_path(dir.path())).step, state.step);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 1);
}

TEST(Checkpoint, TruncatedFileIsAnInputErrorNamingTheFile) {
  testing::TempDir dir;
  write_checkpoint(dir.path(), sample_state());
  const auto path = checkpoint_path(dir.path());
  for (auto size :
       {fs::file_size(path) - 1, fs::file_size(path) / 2, std::uintmax_t{700}, std::uintmax_t{0}}) {
    write_checkpoint(dir.path(), sample_state());
    fs::resize_file(path, size);
    expect_input_error_naming(path, [&] { read_checkpoint(path); });
  }
  expect_input_error_naming(
      dir.path() / "absent.h5", [&] { read_checkpoint(dir.path() / "absent.h5"); }, "no such file");
}

TEST(Checkpoint, WrongFormatAndVersionAreInputErrors) {
  testing::TempDir dir;
  const auto foreign = dir.path() / "foreign.h5";
  {
    auto f = H5File::create(foreign);
    f.set_attribute("/", "format", std::string("bfsph-snapshot"));
    f.set_attribute("/", "version", std::int64_t{1});
    f.close();
  }
  expect_input_error_naming(
      foreign, [&] { read_checkpoint(foreign); }, "bfsph-checkpoint");

  const auto future = dir.path() / "future.h5";
  {
    auto f = H5File::create(future);
    f.set_attribute("/", "format", std::string("bfsph-checkpoint"));
    f.set_attribute("/", "version", std::int64_t{99});
    f.close();
  }
  expect_input_error_naming(
      future, [&] { read_checkpoint(future); }, "version 99");

  const auto text = dir.write("text.h5", "this is not HDF5\n");
  expect_input_error_naming(text, [&] { read_checkpoint(text); });
}

TEST(Checkpoint, InconsistentArrayLengthsAreInputErrors) {
  testing::TempDir dir;
  const auto state = sample_state();
  const auto path = dir.path() / "bad.h5";
  {
    auto f = H5File::create(path);
    f.set_attribute("/", "format", std::string("bfsph-checkpoint"));
    f.set_attribute("/", "version", std::int64_t{1});
    for (const char* key : {"time", "dt", "next_output_time", "max_speed"})
      f.set_attribute("/", key, 0.1);
    f.set_attribute("/", "step", std::int64_t{1});
    f.set_attribute("/", "output_index", std::int64_t{1});
    const auto& pa = state.particles;
    f.write("/particles/id", pa.id);
    f.write("/particles/kind", pa.kind);
    f.write("/particles/xi", pa.xi);
    f.write("/particles/zeta", pa.zeta);
    std::vector<double> short_u(pa.u.begin(), pa.u.end() - 1);
    f.write("/particles/u", short_u);
    f.write("/particles/v", pa.v);
    f.write("/particles/p", pa.p);
    f.write("/particles/volume", pa.volume);
    f.write("/free_surface", state.free_surface);
    f.close();
  }
  expect_input_error_naming(
      path, [&] { read_checkpoint(path); }, "different lengths");
}

TEST(Checkpoint, MissingDatasetIsNamed) {
  testing::TempDir dir;
  const auto path = dir.path() / "partial.h5";
  {
    auto f = H5File::create(path);
    f.set_attribute("/", "format", std::string("bfsph-checkpoint"));
    f.set_attribute("/", "version", std::int64_t{1});
    for (const char* key : {"time", "dt", "next_output_time", "max_speed"})
      f.set_attribute("/", key, 0.1);
    f.set_attribute("/", "step", std::int64_t{1});
    f.set_attribute("/", "output_index", std::int64_t{1});
    f.close();
  }
  expect_input_error_naming(
      path, [&] { read_checkpoint(path); }, "/particles/id");
}

TEST(RunFile, HoldsCaseBottomAndWalls) {
  testing::TempDir dir;
  const auto data = sample_case();
  write_run_file(dir.path(), data, "[case]\nname = \"resolved\"\n", 3);
  EXPECT_TRUE(temporary_files(dir.path()).empty());
  const auto f = H5File::open_read(dir.path() / "run.h5");
  require_format(f, "bfsph-run", 1);
  EXPECT_EQ(f.read_text("/case"), "[case]\nname = \"resolved\"\n");
  EXPECT_EQ(f.attribute_int("/", "threads"), 3);
  EXPECT_DOUBLE_EQ(f.attribute_double("/", "dx"), 0.1);
  const auto started = f.attribute_text("/", "started");
  EXPECT_EQ(started.size(), 20u) << started;  // 2024-05-01T10:34:56Z
  EXPECT_EQ(started.back(), 'Z');

  EXPECT_EQ(f.read_doubles("/bottom/x"), data.samples.x);
  EXPECT_EQ(f.read_doubles("/bottom/h"), data.samples.h);
  EXPECT_EQ(f.read_doubles("/bottom/dh"), data.samples.dh);
  EXPECT_EQ(f.read_doubles("/bottom/d2h"), data.samples.d2h);
  const auto spline = CubicSpline::from_moments(f.read_doubles("/bottom/spline/knots"),
                                                f.read_doubles("/bottom/spline/values"),
                                                f.read_doubles("/bottom/spline/moments"));
  EXPECT_DOUBLE_EQ(spline.value(1.7), bump().value(1.7));

  const auto& pa = data.particles;
  const auto kind = f.read_int32("/walls/kind");
  const auto xi = f.read_doubles("/walls/xi"), zeta = f.read_doubles("/walls/zeta");
  const auto x = f.read_doubles("/walls/x"), y = f.read_doubles("/walls/y");
  ASSERT_EQ(kind.size(), pa.count(ParticleKind::wall) + pa.count(ParticleKind::dummy));
  ASSERT_EQ(xi.size(), kind.size());
  ASSERT_EQ(y.size(), kind.size());
  EXPECT_TRUE(std::count(kind.begin(), kind.end(), 1) > 0);
  EXPECT_TRUE(std::count(kind.begin(), kind.end(), 2) > 0);
  for (std::size_t k = 0; k < kind.size(); ++k) {
    EXPECT_NE(kind[k], 0);
    EXPECT_EQ(x[k], xi[k]);
    EXPECT_DOUBLE_EQ(y[k], zeta[k] + bump().value(xi[k]));
  }
}

TEST(RunFile, FinishKeepsTheStartAndAddsTheEnd) {
  testing::TempDir dir;
  const auto data = sample_case();
  write_run_file(dir.path(), data, data.resolved_toml, 2);
  const auto started = H5File::open_read(dir.path() / "run.h5").attribute_text("/", "started");

  RunSummary summary;
  summary.steps = 3;
  summary.process_steps = 2;  // a restarted process
  summary.process_threads = 1;
  summary.end_time = 0.03;
  summary.wall_seconds = 1.5;
  summary.status = "interrupted";
  summary.phase_names = {"neighbours", "ppe_solve"};
  summary.phase_seconds = {0.25, 1.0};
  for (int k = 1; k <= 3; ++k) summary.log.add(k, 0.01 * k, 0.01, 20 + k, 1e-9 * k);
  finish_run_file(dir.path(), summary);
  // A second call (e.g. at the next checkpoint) replaces the end-of-run data.
  summary.status = "completed";
  summary.peak_rss_bytes = std::int64_t{64} << 20;  // any value: what is written is read back
  summary.peak_rss_start_bytes = summary.peak_rss_bytes - 300;
  summary.phase_peak_raise_bytes = {100, 200};
  summary.phase_step_seconds = {{0.125, 0.125}, {0.5, 0.5}};
  summary.step_wall_seconds = {0.75, 0.625};
  finish_run_file(dir.path(), summary);
  EXPECT_TRUE(temporary_files(dir.path()).empty());

  const auto f = H5File::open_read(dir.path() / "run.h5");
  require_format(f, "bfsph-run", 1);
  EXPECT_EQ(f.attribute_text("/", "started"), started);
  EXPECT_EQ(f.attribute_int("/", "threads"), 2);
  EXPECT_EQ(f.read_text("/case"), data.resolved_toml);
  EXPECT_EQ(f.read_doubles("/bottom/h"), data.samples.h);
  EXPECT_EQ(f.read_int32("/walls/kind").size(),
            data.particles.size() - data.particles.count(ParticleKind::fluid));
  EXPECT_EQ(f.attribute_int("/", "steps"), 3);
  EXPECT_EQ(f.attribute_int("/", "process_steps"), 2);
  EXPECT_EQ(f.attribute_int("/", "process_threads"), 1);
  EXPECT_EQ(f.attribute_double("/", "end_time"), 0.03);
  EXPECT_EQ(f.attribute_double("/", "wall_seconds"), 1.5);
  EXPECT_EQ(f.attribute_text("/", "status"), "completed");
  EXPECT_EQ(f.read_text("/timing/names"), "neighbours\nppe_solve");
  EXPECT_EQ(f.read_doubles("/timing/seconds"), summary.phase_seconds);
  // A process that has read files and built a case holds more than a megabyte.
  EXPECT_GT(summary.peak_rss_bytes, 1 << 20);
  EXPECT_EQ(f.read_int64("/timing/peak_rss_bytes"),
            std::vector<std::int64_t>{summary.peak_rss_bytes});
  EXPECT_EQ(f.read_int64("/timing/peak_rss_start_bytes"),
            std::vector<std::int64_t>{summary.peak_rss_bytes - 300});
  EXPECT_EQ(f.read_int64("/timing/peak_raise_bytes"), (std::vector<std::int64_t>{100, 200}));
  EXPECT_EQ(f.read_doubles("/timing/step_seconds/neighbours"), (std::vector<double>{0.125, 0.125}));
  EXPECT_EQ(f.read_doubles("/timing/step_seconds/ppe_solve"), (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(f.read_doubles("/timing/step_wall_seconds"), (std::vector<double>{0.75, 0.625}));
  EXPECT_EQ(f.read_int64("/log/step"), summary.log.step);
  EXPECT_EQ(f.read_doubles("/log/time"), summary.log.time);
  EXPECT_EQ(f.read_doubles("/log/dt"), summary.log.dt);
  EXPECT_EQ(f.read_int32("/log/ppe_iterations"), summary.log.ppe_iterations);
  EXPECT_EQ(f.read_doubles("/log/ppe_residual"), summary.log.ppe_residual);
}

TEST(RunFile, FinishWithoutStartOrWithBadSummaryIsARunError) {
  testing::TempDir dir;
  RunSummary summary;
  summary.status = "completed";
  EXPECT_THROW(finish_run_file(dir.path(), summary), RunError);
  write_run_file(dir.path(), sample_case(), "", 1);
  summary.phase_names = {"other"};
  EXPECT_THROW(finish_run_file(dir.path(), summary), RunError);
  summary.phase_seconds = {1.0};
  summary.process_steps = 2;
  summary.phase_step_seconds = {{0.5}};  // one step's times for a process of two
  summary.step_wall_seconds = {0.5, 0.5};
  EXPECT_THROW(finish_run_file(dir.path(), summary), RunError);
  summary.phase_step_seconds = {{0.5, 0.5}};
  summary.step_wall_seconds = {0.5};
  EXPECT_THROW(finish_run_file(dir.path(), summary), RunError);
  summary.step_wall_seconds = {};
  summary.phase_step_seconds = {};
  summary.log.step.push_back(1);
  EXPECT_THROW(finish_run_file(dir.path(), summary), RunError);
  // The failed calls left the start file as it was.
  EXPECT_FALSE(H5File::open_read(dir.path() / "run.h5").exists("/log"));
  EXPECT_TRUE(temporary_files(dir.path()).empty());
}

TEST(RunFile, StaleTemporariesOfTheSolverAreRemovedAndNothingElse) {
  // What a SIGKILL during a write leaves, next to names that merely look similar.
  testing::TempDir dir;
  const auto out = dir.path();
  // A preprocessor's too (.case.h5.tmp8): the solver holds the folder lock, so none is writing.
  for (const char* name : {".checkpoint.h5.tmp123", ".run.h5.tmp7", ".case.h5.tmp8",
                           "snapshots/.snap_000003.h5.tmp99", "snapshots/.snap_000004.h5.tmp1"})
    dir.write(name, "partial");
  const std::vector<std::string> kept{"checkpoint.h5",
                                      "case.h5",
                                      ".summary.json.tmp55",  // bfsph-postprocess's
                                      ".checkpoint.h5.tmp",   // no pid
                                      ".checkpoint.h5.tmp12x",
                                      "snapshots/snap_000003.h5",
                                      "snapshots/.snap_x.h5.tmp3",
                                      "snapshots/.notes.tmp4"};
  for (const auto& name : kept) dir.write(name, "keep");
  EXPECT_EQ(remove_stale_temporaries(out), 5u);
  EXPECT_FALSE(fs::exists(out / ".checkpoint.h5.tmp123"));
  EXPECT_FALSE(fs::exists(out / ".case.h5.tmp8"));
  EXPECT_FALSE(fs::exists(out / "snapshots/.snap_000003.h5.tmp99"));
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(out / name)) << name;
  EXPECT_EQ(remove_stale_temporaries(out), 0u);
  EXPECT_EQ(remove_stale_temporaries(out / "absent"), 0u);
}

}  // namespace
}  // namespace bfsph
