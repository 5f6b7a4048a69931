#include "solver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numeric>
#include <sstream>

#include "bfsph/error.hpp"
#include "bfsph/version.hpp"
#include "io/peak_memory.hpp"
#include "io/signals.hpp"
#include "operators/adjoint_divergence.hpp"
#include "operators/number_density.hpp"
#include "scheme/bed_contact.hpp"
#include "scheme/bed_friction.hpp"
#include "scheme/blow_up_guard.hpp"
#include "scheme/corrector.hpp"
#include "scheme/pair_collision.hpp"
#include "scheme/particle_motion.hpp"
#include "scheme/particle_shifting.hpp"
#include "scheme/predictor.hpp"
#include "scheme/time_step_size.hpp"

namespace bfsph::solver {

namespace {

double wall_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

operators::Kernel kernel_of(const CaseConfig& c) {
  return operators::Kernel::named(c.particles.kernel, c.particles.dx, c.particles.h_over_dx);
}

// The next output time after `time`: the next multiple of the interval, the end at the latest,
// and past the end (end + 1) once it is reached. Output times are multiples of the interval, so
// restarts and reruns sample the same instants.
double next_output_after(double time, const TimeConfig& t) {
  const double next =
      std::min(t.end, t.output_interval * std::floor(time / t.output_interval + 1 + 1e-9));
  return next <= time ? t.end + 1 : next;
}

// values[k] belongs to the particle with id from_id[k]; the same values for the ids to_id.
std::vector<double> in_state_order(std::span<const std::int64_t> from_id,
                                   std::span<const std::int64_t> to_id,
                                   const std::vector<double>& values) {
  if (std::equal(from_id.begin(), from_id.end(), to_id.begin(), to_id.end())) return values;
  std::vector<std::size_t> by_id(from_id.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return from_id[a] < from_id[b]; });
  std::vector<double> out(to_id.size());
  for (std::size_t i = 0; i < to_id.size(); ++i) {
    const auto it =
        std::lower_bound(by_id.begin(), by_id.end(), to_id[i],
                         [&](std::size_t k, std::int64_t id) { return from_id[k] < id; });
    if (it == by_id.end() || from_id[*it] != to_id[i])
      throw InputError("the checkpoint holds particle id " + std::to_string(to_id[i]) +
                       ", which case.h5 does not");
    out[i] = values[*it];
  }
  return out;
}

}  // namespace

Solver::Solver(const CaseConfig& config, CaseData case_data, SolveOptions options)
    : config_(config),
      case_data_(std::move(case_data)),
      options_(std::move(options)),
      neighbours_(kernel_of(config)),
      ppe_solver_(config.ppe),
      progress_(10.0, std::cerr,
                options_.quiet ? Progress::Mode::plain : Progress::Mode::automatic),
      log_(options_.out_dir) {
  const auto& c = config_;
  constants_ = {c.physics.rho,
                c.physics.nu,
                c.physics.g,
                c.particles.dx,
                c.geometry.x_min,
                c.geometry.x_max,
                c.geometry.height,
                c.particles.wall_layers,
                c.physics.wall == "no_slip"};
  constants_.lid = c.geometry.lid;
  constants_.lid_velocity = c.physics.lid_velocity;
  if (c.physics.friction == "manning")
    bed_roughness_ = roughness_from_manning(c.physics.manning_n, c.physics.g);
  else if (c.physics.friction == "nikuradse")
    bed_roughness_ = c.physics.roughness_ks;
  relaxation_ = c.ppe.relaxation == "interior" ? Relaxation::interior
                : c.ppe.relaxation == "both"   ? Relaxation::both
                                               : Relaxation::compression;
  adjoint_divergence_ = c.ppe.divergence == "adjoint";
  morris_laplacian_ = c.ppe.laplacian == "morris";
  momentum_surface_pressure_ = c.free_surface.pressure == "momentum";
  predicted_surface_level_ = c.free_surface.level == "predicted";
  if (options_.threads > 0) omp_set_num_threads(options_.threads);

  const auto identity = run_identity(case_data_);
  if (options_.restart) {
    state_ = read_checkpoint(checkpoint_path(options_.out_dir));
    step_log_ = read_checkpoint_log(checkpoint_path(options_.out_dir), StepMonitors::layout());
    check_run_file(options_.out_dir);
    // Under the [time] of case.h5 as it is now, not only as the checkpoint's run had it: a run
    // that completed holds end + 1 there, and continued to a later time.end it wrote no snapshot
    // and stepped past the new end unclipped. The stored time stays when it comes first (an
    // unchanged [time]: the run continues bit for bit).
    const double next_output = next_output_after(state_.time, c.time);
    if (!(state_.next_output_time > state_.time) || state_.next_output_time > next_output)
      state_.next_output_time = next_output;
    // main() matched both files' run identities with case.h5's first; checked here too for a
    // Solver built without it.
    require_same_run(checkpoint_path(options_.out_dir), state_.run_identity,
                     options_.out_dir / "case.h5", identity);
    if (state_.particles.size() != case_data_.particles.size())
      throw InputError(checkpoint_path(options_.out_dir).string() +
                       ": holds a different particle set than case.h5");
  } else {
    state_.particles = case_data_.particles;
    state_.run_identity = identity;
    state_.free_surface.assign(state_.particles.size(), 0);
    state_.dt = c.time.dt_initial;
    state_.accel_x.assign(state_.particles.size(), 0.0);
    state_.accel_y.assign(state_.particles.size(), 0.0);
  }
  const auto n = state_.particles.size();
  for (auto* v : {&volume_, &colour_volume_, &u_star_, &v_star_, &lap_u_, &lap_v_, &divergence_,
                  &density_, &surface_pressure_, &dpdx_, &dpdy_, &u_old_, &v_old_, &shift_xi_,
                  &shift_zeta_, &scratch_a_, &scratch_b_, &scratch_c_, &scratch_d_})
    v->assign(n, 0.0);
  const auto& pa = state_.particles;
  volume_ = pa.volume;
  wall_side_ =
      classify_walls(pa.xi, pa.zeta, pa.kind, c.geometry.x_min, c.geometry.x_max,
                     c.geometry.lid ? c.geometry.height : std::numeric_limits<double>::infinity());
  bed_.update(case_data_.bottom, pa.xi, pa.zeta, pa.kind, true);
  c0_ = operators::lattice_number_density(neighbours_.kernel(), c.particles.dx);
  // Reference number density: a column fitted to the surface starts slightly denser or sparser
  // than the lattice, and must not read as compressed; taken from the seeding, so a restart
  // recomputes the same values.
  {
    // Summed in the order the first reordering will put the seeding in, so that the run does not
    // depend on the order case.h5 lists the particles in (a test holds it to that, bit for bit).
    Particles initial;
    if (c.particles.reorder_interval > 0) {
      initial = case_data_.particles;
      CellOrder order;
      order.compute(initial.kind, initial.xi, initial.zeta, c.geometry.x_min, c.particles.dx);
      for (auto* f : {&initial.xi, &initial.zeta, &initial.volume})
        apply_order(order.order(), *f, reorder_real_);
      apply_order(order.order(), initial.id, reorder_id_);
    }
    const auto& seeding = c.particles.reorder_interval > 0 ? initial : case_data_.particles;
    operators::NeighbourList initial_neighbours(neighbours_.kernel());
    initial_neighbours.build(seeding.xi, seeding.zeta);
    reference_density_.assign(n, c0_);
    operators::number_density(initial_neighbours, seeding.volume, reference_density_);
    for (auto& r : reference_density_) r = std::max(r, c0_);
    // A checkpoint holds the particles in the order the last reordering left them.
    reference_density_ = in_state_order(seeding.id, pa.id, reference_density_);
  }
  ppe_solution_ = Eigen::Map<const Eigen::VectorXd>(pa.p.data(), static_cast<Eigen::Index>(n));
  {
    // E(0) from the seeding, not the checkpoint: a restart holds the run to the same limit.
    const auto& initial = case_data_.particles;
    const auto& knots = case_data_.bottom.values();
    energy_y_ref_ = *std::min_element(knots.begin(), knots.end());
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i)
      y[i] = initial.zeta[i] + case_data_.bottom.value(initial.xi[i]);
    const double e0 =
        kinetic_energy(initial.kind, initial.volume, c.physics.rho, initial.u, initial.v) +
        potential_energy(initial.kind, initial.volume, c.physics.rho, c.physics.g, y,
                         energy_y_ref_);
    // A moving lid does work on the fluid: its energy is not conserved.
    const bool energy_checked = e0 > 0 && !(c.geometry.lid && c.physics.lid_velocity != 0);
    conservation_ = ConservationMonitor(c.guard, e0, energy_checked);
    monitors_.set_initial_energy(e0);
    // No fluid can fall faster than from its highest point to the lowest bed; pressure-driven
    // wall jets reach 2–3 times that (dam break: 6.5 m/s against 2.4 m/s). A particle far beyond
    // is a splash the scheme invented, even while the energy sum still looks moderate.
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
      if (initial.kind[i] == 0) top = std::max(top, y[i]);
    const double fall = std::sqrt(std::max(0.0, 2 * c.physics.g * (top - energy_y_ref_)));
    if (energy_checked && fall > 0) speed_limit_ = c.guard.speed_factor * fall;
  }
}

// ---- the time loop -----------------------------------------------------------------------

RunOutcome Solver::run() {
  try {
    return time_loop();
  } catch (const RunError& e) {
    // A blow-up has recorded itself in fail(); an output that could not be written (a full disk,
    // a quota) has not, and run.h5 would read as still running. Best effort: the same disk may
    // refuse this too, and the cause on stderr matters more.
    if (!finished_) {
      try {
        finish(std::string("failed: ") + e.what());
      } catch (...) {
      }
    }
    throw;
  }
}

RunOutcome Solver::time_loop() {
  install_stop_handlers();
  timers_.track_peak(peak_resident_bytes);
  wall_start_ = last_checkpoint_wall_ = wall_seconds();
  const double end = config_.time.end;
  if (const auto stale = remove_stale_temporaries(options_.out_dir))
    log_.line("removed " + std::to_string(stale) +
              " temporary file(s) left by a run killed while writing");
  if (!options_.restart) {
    if (const auto old = clear_previous_run(options_.out_dir))
      log_.line("removed " + std::to_string(old) +
                " file(s) of an earlier run (snapshots, checkpoint)");
    write_run_file(options_.out_dir, case_data_, case_data_.resolved_toml, omp_get_max_threads());
    write_snapshot_if_due();
  }
  // A restart adds its record to those of the processes before it.
  if (options_.restart) processes_ = read_process_records(options_.out_dir);
  processes_.push_back(begin_process_record(state_.step, state_.time, omp_get_max_threads()));
  log_.line(std::string(options_.restart ? "restart" : "start") +
            " at t = " + std::to_string(state_.time) + " s, step " + std::to_string(state_.step) +
            ", " + std::to_string(state_.particles.size()) + " particles, " +
            std::to_string(omp_get_max_threads()) + " threads, " + version_line("bfsph-solve"));
  timers_.start_steps();
  while (state_.time < end - 1e-12 * std::max(1.0, end)) {
    remember_restart_point();
    step();
    write_snapshot_if_due();
    const double now = wall_seconds();
    if (now - last_checkpoint_wall_ > config_.time.checkpoint_interval) write_checkpoint_now();
    if (stop_requested() || (options_.max_steps >= 0 && steps_this_run_ >= options_.max_steps)) {
      const auto held = write_checkpoint_now();
      if (held != state_.step)
        log_.line("checkpoint at step " + std::to_string(held) +
                  ", where the PPE multigrid hierarchy was last built (ppe.amg_reuse_steps): "
                  "--restart redoes the " +
                  std::to_string(state_.step - held) +
                  " steps after it and takes the same path as an uninterrupted run");
      finish(stop_requested() ? "interrupted" : "stopped after --max-steps");
      return RunOutcome::interrupted;
    }
  }
  write_checkpoint_now(true);
  finish("completed");
  return RunOutcome::completed;
}

void Solver::step() {
  {
    // Bad input (or a bad checkpoint) is named here, before NaN reaches the PPE as a residual.
    const auto& pa = state_.particles;
    if (auto bad = first_non_finite(pa.kind, pa.u, pa.v, pa.p))
      fail("non-finite velocity or pressure", static_cast<std::int64_t>(*bad));
  }
  // Land on the next output time in equal steps no shorter than half the chosen one: clipping
  // only the last step could leave a sliver of a step, and the density term scales as 1/dt².
  double dt = state_.dt;
  const double remaining = state_.next_output_time - state_.time;
  if (remaining > 0 && remaining < 2 * dt) dt = remaining / std::ceil(remaining / dt - 1e-12);
  reorder_particles_if_due();
  build_neighbours();
  update_operators();
  detect_surface();
  check_conservation();
  set_wall_velocities();
  predict(dt);
  solve_pressure(dt);
  correct(dt);
  shift_and_move(dt);
  state_.time += dt;
  ++state_.step;
  ++steps_this_run_;
  choose_next_time_step(dt);
  check_for_blow_up(dt);
  step_log_.add(state_.step, state_.time, dt, last_ppe_.iterations, last_ppe_.residual);
  conservation_.add_step_work(step_budget_);
  monitors_.record(step_log_,
                   conservation_.energy_checked() ? conservation_.energy_change() : std::nan(""),
                   conservation_.density_drift(),
                   {step_budget_, wall_corrections_, bed_contacts_, collisions_, ppe_rows_replaced_,
                    viscous_rows_limited_, reorderings_});
  timers_.end_step();
  const double elapsed = std::max(1e-9, wall_seconds() - wall_start_);
  progress_.update(state_.time, config_.time.end, state_.step, dt, last_ppe_.iterations,
                   static_cast<double>(state_.particles.size()) * steps_this_run_ / elapsed);
}

// ---- sub-steps ---------------------------------------------------------------------------

void Solver::reorder_particles_if_due() {
  const int interval = config_.particles.reorder_interval;
  if (interval <= 0 || state_.step % interval != 0) return;
  auto t = timers_.scope("neighbours");
  auto& pa = state_.particles;
  cell_order_.compute(pa.kind, pa.xi, pa.zeta, constants_.x_min, constants_.dx);
  if (cell_order_.moved() == 0) return;
  const auto order = cell_order_.order();
  for (auto* f : {&pa.xi, &pa.zeta, &pa.u, &pa.v, &pa.p, &pa.volume, &volume_, &reference_density_})
    apply_order(order, *f, reorder_real_);
  apply_order(order, pa.id, reorder_id_);
  // kind and wall_side_ need not move: fluid moves only among fluid slots, where both are the
  // same for every particle (0 and WallSide::none).
  apply_order(order, state_.free_surface, reorder_int_);
  // A kept multigrid hierarchy was built for the old row order.
  ppe_solver_.rebuild_preconditioner();
  ++reorderings_;
}

void Solver::build_neighbours() {
  auto t = timers_.scope("neighbours");
  auto& pa = state_.particles;
  try {
    neighbours_.build(pa.xi, pa.zeta);
  } catch (const std::exception& e) {
    fail(std::string("neighbour search failed: ") + e.what(), -1);
  }
}

void Solver::update_operators() {
  auto t = timers_.scope("operators");
  auto& pa = state_.particles;
  bed_.update(case_data_.bottom, pa.xi, pa.zeta, pa.kind, false);
  geometry_.update(neighbours_, volume_);
  transformed_.update(geometry_, bed_.dh, bed_.d2h);
  colour_volume(pa.kind, wall_side_, pa.xi, pa.zeta, constants_.x_min, constants_.x_max,
                constants_.dx, volume_, wet_rows_left_, wet_rows_right_, colour_volume_);
  operators::number_density(neighbours_, colour_volume_, density_);
  wall_extrapolation(neighbours_, pa.kind, wall_extrapolation_);
}

void Solver::detect_surface() {
  auto t = timers_.scope("operators");
  auto& pa = state_.particles;
  if (config_.free_surface.detection == "none") {
    // A closed domain pays nothing for detection; surface_pressure_ stays 0, unused.
    no_free_surface(pa.size(), surface_);
    state_.free_surface = surface_.flag;
    return;
  }
  detect_free_surface(neighbours_, colour_volume_, pa.kind, bed_.dh, config_.free_surface.threshold,
                      config_.free_surface.certain_threshold,
                      config_.free_surface.gradient_threshold, config_.free_surface.open_sector,
                      config_.free_surface.detection == "number_density"
                          ? std::span<const double>(density_)
                          : std::span<const double>(),
                      c0_, surface_);
  surface_depth(volume_, constants_.dx, surface_);
  const double rho = constants_.rho, g = constants_.g;
  // Dirichlet values of q = p + ρ g y: p = ρ g d below a surface facing up, less as it tilts.
  for (std::size_t i = 0; i < pa.size(); ++i) {
    double facing = std::max(0.0, surface_.normal_y[i] >= 0.5 ? 1.0 : surface_.normal_y[i]);
    // In an accelerating layer the pressure below the surface is not hydrostatic: ∇p = −ρ(a + g ŷ)
    // gives p(d) = ρ d (g n_y + a·n). Taking ρ g d there pushes on a collapsing column (energy
    // the projection then shows as pressure work, first order in dx). |a·n| ≤ g: splash noise.
    if (momentum_surface_pressure_)
      facing = std::max(0.0, facing + std::clamp((state_.accel_x[i] * surface_.normal_x[i] +
                                                  state_.accel_y[i] * surface_.normal_y[i]) /
                                                     g,
                                                 -1.0, 1.0));
    surface_pressure_[i] =
        surface_.flag[i] ? rho * g * (facing * surface_.depth[i] + bed_.y[i]) : 0;
  }
  state_.free_surface = surface_.flag;
}

void Solver::check_conservation() {
  auto t = timers_.scope("operators");
  const auto& pa = state_.particles;
  // Every sub-step's budget term is measured from here on (kinetic_change).
  kinetic_ = kinetic_energy(pa.kind, volume_, constants_.rho, pa.u, pa.v);
  step_budget_ = {};
  const double energy = conservation_.energy_checked()
                            ? kinetic_ + potential_energy(pa.kind, volume_, constants_.rho,
                                                          constants_.g, bed_.y, energy_y_ref_)
                            : 0.0;
  const auto verdict =
      conservation_.check(energy, operators::mean_interior_density_error(
                                      neighbours_, pa.kind, state_.free_surface, density_, c0_));
  for (const auto& what : verdict.warnings) {
    log_.line("warning: " + what);
    std::cerr << "bfsph-solve: warning at t = " << state_.time << " s: " << what << "\n";
  }
  if (!verdict.failure.empty()) fail(verdict.failure, -1, "conservation limit");
}

double Solver::kinetic_change(std::span<const double> u, std::span<const double> v) {
  const double k = kinetic_energy(state_.particles.kind, volume_, constants_.rho, u, v);
  const double change = k - kinetic_;
  kinetic_ = k;
  return change;
}

void Solver::set_wall_velocities() {
  auto t = timers_.scope("operators");
  auto& pa = state_.particles;
  if (constants_.nu > 0)
    wall_velocity(neighbours_, wall_extrapolation_, wall_side_, bed_.dh, constants_.no_slip, pa.u,
                  pa.v, constants_.lid_velocity);
}

void Solver::predict(double dt) {
  auto t = timers_.scope("operators");
  auto& pa = state_.particles;
  u_old_ = pa.u;
  v_old_ = pa.v;
  viscous_rows_limited_ += predict_velocity(transformed_, {pa.kind, pa.u, pa.v, constants_.nu, dt},
                                            lap_u_, lap_v_, u_star_, v_star_);
  if (bed_roughness_ > 0) {
    std::fill(scratch_a_.begin(), scratch_a_.end(), 0.0);
    std::fill(scratch_b_.begin(), scratch_b_.end(), 0.0);
    bed_friction(pa.kind, pa.zeta, bed_.dh, u_star_, v_star_, bed_roughness_, constants_.dx, dt,
                 scratch_a_, scratch_b_);
    for (std::size_t i = 0; i < pa.size(); ++i) {
      u_star_[i] += dt * scratch_a_[i];
      v_star_[i] += dt * scratch_b_[i];
    }
  }
  step_budget_.viscosity += kinetic_change(u_star_, v_star_);
  // Wall and dummy particles take the mirrored predicted velocity of their fluid neighbours, as in
  // the viscous term: with u* = 0 there, fluid sliding along the bed sees a no-slip wall, and at a
  // surge tip (wall ahead of and below the fluid, none above) the corrected gradient of that step
  // in u reads as ∂u/∂x < 0 — a spurious compression that drives the tip and ejects particles.
  wall_velocity(neighbours_, wall_extrapolation_, wall_side_, bed_.dh, constants_.no_slip, u_star_,
                v_star_, constants_.lid_velocity);
  if (adjoint_divergence_)
    operators::adjoint_divergence(transformed_, geometry_.gradient().correction(), bed_.dh, volume_,
                                  pa.kind, u_star_, v_star_, divergence_);
  else
    transformed_.divergence(u_star_, v_star_, divergence_);
}

void Solver::solve_pressure(double dt) {
  auto& pa = state_.particles;
  {
    auto t = timers_.scope("ppe_assembly");
    if (predicted_surface_level_)
      advance_surface_level(state_.free_surface, v_star_, constants_.rho * constants_.g, dt,
                            surface_pressure_);
    const PpeInputs in{pa.kind,
                       state_.free_surface,
                       surface_pressure_,
                       divergence_,
                       density_,
                       reference_density_,
                       constants_.rho,
                       config_.ppe.alpha,
                       dt,
                       relaxation_,
                       volume_};
    std::span<const double> laplacian = transformed_.laplacian_ij();
    if (morris_laplacian_) {
      morris_.compute(neighbours_, volume_);
      laplacian = morris_.weight_ij();
    }
    ppe_rows_replaced_ +=
        assemble_ppe(neighbours_, laplacian, wall_extrapolation_, in, ppe_matrix_, ppe_rhs_);
  }
  auto t = timers_.scope("ppe_solve");
  // Warm start from the last pressure, as q; the state keeps p, so a restart starts the same way.
  const double rho_g = constants_.rho * constants_.g;
  ppe_solution_.resize(static_cast<Eigen::Index>(pa.size()));
  for (std::size_t i = 0; i < pa.size(); ++i)
    ppe_solution_[static_cast<Eigen::Index>(i)] = pa.p[i] + rho_g * bed_.y[i];
  // No surface row couples to the fluid (a closed domain): q is fixed only up to a constant.
  const bool closed = std::none_of(state_.free_surface.begin(), state_.free_surface.end(),
                                   [](std::int32_t f) { return f != 0; });
  try {
    if (closed) {
      for (std::size_t i = 0; i < pa.size(); ++i) scratch_a_[i] = rho_g * bed_.y[i];
      const ClosedPpeInputs in{pa.kind,   wall_extrapolation_.has_fluid, volume_, pa.xi, pa.zeta,
                               scratch_a_};
      const auto laplacian = morris_laplacian_ ? morris_.weight_ij() : transformed_.laplacian_ij();
      last_ppe_ =
          closed_ppe_
              .solve(ppe_solver_, neighbours_, laplacian, in, ppe_matrix_, ppe_rhs_, ppe_solution_)
              .stats;
    } else {
      last_ppe_ = ppe_solver_.solve(ppe_matrix_, ppe_rhs_, ppe_solution_);
    }
  } catch (const RunError& e) {
    fail(e.what(), -1);
  }
  for (std::size_t i = 0; i < pa.size(); ++i)
    pa.p[i] = ppe_solution_[static_cast<Eigen::Index>(i)] - rho_g * bed_.y[i];
  // Fluid only: wall and dummy values are extrapolations of q, and above the water line their
  // p = q − ρgy < 0 is what keeps the hydrostatic gradient exact there (clipping them moved still
  // water at 0.37 √(gH)).
  // A closed box has no absolute pressure level (its mean is fixed at zero), so nothing to clip.
  if (config_.ppe.clip_negative_pressure && config_.free_surface.detection != "none") {
    std::size_t clipped = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
      if (pa.kind[i] == 0 && pa.p[i] < 0) {
        pa.p[i] = 0;
        ppe_solution_[static_cast<Eigen::Index>(i)] = rho_g * bed_.y[i];
        ++clipped;
      }
    // Walls follow the clipped fluid, or the corrector sees a jump the solve never had.
    if (clipped > 0) {
      const std::span<double> q(ppe_solution_.data(), pa.size());
      extrapolate_to_walls(neighbours_, pa.kind, wall_extrapolation_, q);
      for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.kind[i] != 0) pa.p[i] = q[i] - rho_g * bed_.y[i];
    }
  }
}

void Solver::correct(double dt) {
  auto t = timers_.scope("operators");
  auto& pa = state_.particles;
  const std::span<const double> q(ppe_solution_.data(), pa.size());
  const CorrectorInputs in{pa.kind,
                           geometry_.gradient().fallback(),
                           state_.free_surface,
                           q,
                           pa.p,
                           u_star_,
                           v_star_,
                           constants_.rho,
                           constants_.g,
                           dt,
                           config_.ppe.limit_extrema};
  correct_velocity(transformed_, in, dpdx_, dpdy_, scratch_a_, scratch_b_, pa.u, pa.v);
  // The move carries the new velocity's potential energy, ρVg v Δt: gravity's work cancels.
  step_budget_.pressure +=
      kinetic_change(pa.u, pa.v) +
      potential_energy_change(pa.kind, volume_, constants_.rho, constants_.g * dt, pa.v, {}, {});
  if (config_.collision.distance > 0) {
    const CollisionInputs collide{pa.kind, bed_.y, volume_,
                                  config_.collision.distance * constants_.dx,
                                  config_.collision.restitution};
    collisions_ += pair_collision(neighbours_, collide, scratch_a_, scratch_b_, pa.u, pa.v);
    step_budget_.collision += kinetic_change(pa.u, pa.v);
  }
  bed_contacts_ +=
      bed_contact(pa.kind, state_.free_surface, pa.zeta, bed_.dh, 0.5 * constants_.dx, pa.u, pa.v);
  step_budget_.bed_contact += kinetic_change(pa.u, pa.v);
}

void Solver::shift_and_move(double dt) {
  auto t = timers_.scope("shifting");
  auto& pa = state_.particles;
  if (config_.shifting.enabled) {
    const ShiftingInputs in{pa.kind,
                            colour_volume_,
                            config_.shifting.coefficient,
                            neighbours_.kernel().h,
                            state_.max_speed,
                            dt,
                            config_.shifting.max_fraction * constants_.dx,
                            config_.shifting.velocity_correction};
    particle_shifting(geometry_.gradient(), surface_, in, shift_xi_, shift_zeta_, pa.u, pa.v,
                      scratch_a_, scratch_b_, scratch_c_, scratch_d_);
  }
  step_budget_.shifting += kinetic_change(pa.u, pa.v) +
                           potential_energy_change(pa.kind, volume_, constants_.rho, constants_.g,
                                                   shift_zeta_, bed_.dh, shift_xi_);
  const auto moved = move_particles(pa.kind, bed_.dh, shift_xi_, shift_zeta_, constants_, dt, pa.xi,
                                    pa.zeta, pa.u, pa.v);
  wall_corrections_ += moved.wall_corrections;
  step_budget_.wall_clamp += kinetic_change(pa.u, pa.v);
  if (moved.escaped >= 0) fail("particle left the domain: " + moved.escape_cause, moved.escaped);
}

void Solver::choose_next_time_step(double dt) {
  auto& pa = state_.particles;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    state_.accel_x[i] = (pa.u[i] - u_old_[i]) / dt;
    state_.accel_y[i] = (pa.v[i] - v_old_[i]) / dt;
  }
  const TimeStepLimits limits{config_.time.cfl, config_.time.viscous_number,
                              config_.time.acceleration_number, config_.time.dt_max};
  const auto next = time_step_size(pa.kind, pa.u, pa.v, bed_.dh, state_.accel_x, state_.accel_y,
                                   constants_.dx, constants_.nu, limits);
  state_.max_speed = next.max_speed;
  state_.dt = next.dt;
}

void Solver::check_for_blow_up(double dt) {
  auto& pa = state_.particles;
  if (auto bad = first_non_finite(pa.kind, pa.u, pa.v, pa.p))
    fail("non-finite velocity or pressure", static_cast<std::int64_t>(*bad));
  const auto fastest =
      speed_limit_ > 0 ? fastest_fluid_particle(pa.kind, pa.u, pa.v) : std::nullopt;
  const double speed = fastest ? std::hypot(pa.u[*fastest], pa.v[*fastest]) : 0.0;
  if (speed > speed_limit_ && fastest) {
    std::ostringstream os;
    os << "a fluid particle moves at " << speed
       << " m/s, beyond guard.speed_factor = " << config_.guard.speed_factor
       << " times the free-fall speed (" << speed_limit_ / config_.guard.speed_factor
       << " m/s): a splash the scheme invented";
    fail(os.str(), static_cast<std::int64_t>(*fastest), "speed limit");
  }
  if (state_.dt < config_.time.dt_min) {
    std::ostringstream os;
    os << "time step collapsed: the next dt = " << state_.dt
       << " s is below time.dt_min = " << config_.time.dt_min << " s (last dt " << dt
       << " s, max speed " << state_.max_speed << " m/s)";
    fail(os.str(), -1);
  }
}

// ---- output ------------------------------------------------------------------------------

void Solver::write_snapshot_if_due() {
  if (state_.time + 1e-12 < state_.next_output_time) return;
  auto t = timers_.scope("output");
  write_snapshot(options_.out_dir, state_, case_data_.bottom);
  if (state_.step > 0)
    log_.line("t = " + std::to_string(state_.time) + " s: " + conservation_.line());
  ++state_.output_index;
  state_.next_output_time = next_output_after(state_.time, config_.time);
}

void Solver::remember_restart_point() {
  // Copy-assignment keeps the vectors' storage: no allocation after the first time.
  if (!ppe_solver_.keeps_between_steps() || !ppe_solver_.builds_next()) return;
  restart_point_ = state_;
  restart_point_log_ = step_log_.size();
}

std::int64_t Solver::write_checkpoint_now(bool at_end) {
  auto t = timers_.scope("output");
  // The run goes on with what its solver keeps, whatever was written: a checkpoint changes
  // nothing in the run, so its wall-clock timing cannot change the results.
  const bool current = at_end || ppe_solver_.builds_next();
  if (current)
    write_checkpoint(options_.out_dir, state_, step_log_);
  else
    write_checkpoint(options_.out_dir, restart_point_, step_log_.first(restart_point_log_));
  last_checkpoint_wall_ = wall_seconds();
  return current ? state_.step : restart_point_.step;
}

void Solver::finish(const std::string& status) {
  finished_ = true;
  progress_.finish();
  RunSummary summary;
  summary.steps = state_.step;
  summary.process_steps = steps_this_run_;
  summary.process_threads = omp_get_max_threads();
  summary.end_time = state_.time;
  summary.wall_seconds = wall_seconds() - wall_start_;
  summary.status = status;
  summary.phase_names = timers_.names();
  summary.phase_seconds = timers_.seconds();
  summary.peak_rss_bytes = peak_resident_bytes();
  summary.peak_rss_start_bytes = timers_.peak_at_start();
  summary.phase_peak_raise_bytes = timers_.peak_raises();
  // A step that failed after it was counted (the blow-up guard) closes with what it took.
  while (timers_.step_wall_seconds().size() < static_cast<std::size_t>(steps_this_run_))
    timers_.end_step();
  summary.phase_step_seconds = timers_.step_seconds();
  summary.step_wall_seconds = timers_.step_wall_seconds();
  summary.log = step_log_;
  if (processes_.empty())  // stopped before its first step
    processes_.push_back(begin_process_record(state_.step, state_.time, omp_get_max_threads()));
  processes_.back().steps = steps_this_run_;
  processes_.back().wall_seconds = summary.wall_seconds;
  summary.processes = processes_;
  finish_run_file(options_.out_dir, summary);
  std::ostringstream os;
  os << status << " at t = " << state_.time << " s after " << steps_this_run_
     << " steps in this run (" << std::fixed << std::setprecision(1) << summary.wall_seconds
     << " s wall, " << std::scientific << std::setprecision(3)
     << static_cast<double>(state_.particles.size()) * steps_this_run_ /
            std::max(1e-9, summary.wall_seconds)
     << " particle-steps/s); wall corrections " << wall_corrections_ << ", bed contacts "
     << bed_contacts_ << ", pair collisions " << collisions_
     << ", non-elliptic PPE rows given Morris weights " << ppe_rows_replaced_
     << ", viscous rows limited " << viscous_rows_limited_ << ", particle reorderings "
     << reorderings_ << "; peak memory " << std::fixed << std::setprecision(1)
     << static_cast<double>(summary.peak_rss_bytes) / (1 << 20) << " MiB (" << std::setprecision(0)
     << static_cast<double>(summary.peak_rss_bytes) /
            static_cast<double>(std::max<std::size_t>(1, state_.particles.size()))
     << " B per particle)";
  log_.line(os.str());
  log_.line(conservation_.line());
  if (!options_.quiet) {
    std::cerr << "bfsph-solve: " << os.str() << "\n"
              << "bfsph-solve: " << conservation_.line() << "\n";
    timers_.report(std::cerr);
  }
}

// What the particle saw in its last step, for the post-mortem in solve.log: its neighbours'
// offsets, kinds, pressures, q, predicted velocities and divergence, in the order the operators
// used them.
void Solver::log_neighbourhood(std::size_t i) {
  const auto& pa = state_.particles;
  if (neighbours_.particle_count() != pa.size() ||
      ppe_solution_.size() != static_cast<Eigen::Index>(pa.size()))
    return;
  const auto nb = neighbours_.neighbours();
  const auto row = [&](std::size_t j, double dxi, double dzeta) {
    std::ostringstream os;
    os << "  id " << pa.id[j] << " kind " << pa.kind[j] << " surface " << state_.free_surface[j]
       << " dxi " << dxi << " dzeta " << dzeta << " p " << pa.p[j] << " q "
       << ppe_solution_[static_cast<Eigen::Index>(j)] << " u* " << u_star_[j] << " v* "
       << v_star_[j] << " div " << divergence_[j] << " fallback "
       << int(geometry_.gradient().fallback()[j]);
    log_.line(os.str());
  };
  log_.line("neighbourhood of the failing particle (offsets x_j - x_i in the last step):");
  row(i, 0, 0);
  for (std::size_t k = neighbours_.begin(i); k < neighbours_.end(i); ++k)
    row(static_cast<std::size_t>(nb[k]), neighbours_.xi_ij(i, k), neighbours_.zeta_ij(i, k));
}

void Solver::fail(const std::string& cause, std::int64_t particle, const char* what) {
  std::ostringstream os;
  os << what << " at step " << state_.step << ", t = " << state_.time << " s: " << cause;
  if (particle >= 0) {
    const auto i = static_cast<std::size_t>(particle);
    const auto& pa = state_.particles;
    os << " (particle id " << pa.id[i] << " at xi = " << pa.xi[i] << ", zeta = " << pa.zeta[i]
       << ", u = " << pa.u[i] << ", v = " << pa.v[i] << ", p = " << pa.p[i] << ")";
  }
  if (particle >= 0) log_neighbourhood(static_cast<std::size_t>(particle));
  try {
    finish("failed: " + os.str());
  } catch (...) {
    // The cause matters more than the summary: keep going to report it.
  }
  throw RunError(os.str());
}

}  // namespace bfsph::solver
