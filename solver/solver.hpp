// bfsph-solve: the stabilized ISPH time loop in the bottom-fitted plane (docs/method.md).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <vector>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/run_folder.hpp"
#include "bfsph/solver_state.hpp"
#include "io/phase_timers.hpp"
#include "io/progress.hpp"
#include "io/solve_log.hpp"
#include "monitors/conservation_monitor.hpp"
#include "monitors/step_monitors.hpp"
#include "operators/morris_laplacian.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"
#include "scheme/assemble_ppe.hpp"
#include "scheme/cell_order.hpp"
#include "scheme/closed_domain_ppe.hpp"
#include "scheme/free_surface.hpp"
#include "scheme/mechanical_energy.hpp"
#include "scheme/scheme_context.hpp"
#include "scheme/solve_ppe.hpp"
#include "scheme/wall_boundary.hpp"

namespace bfsph::solver {

struct SolveOptions {
  std::filesystem::path out_dir;
  int threads = 0;              // 0: OpenMP's default
  bool restart = false;         // continue from OUT/checkpoint.h5
  std::int64_t max_steps = -1;  // stop (with a checkpoint) after this many steps of this run
  bool quiet = false;           // no progress line
};

enum class RunOutcome { completed, interrupted };

class Solver {
 public:
  Solver(const CaseConfig& config, CaseData case_data, SolveOptions options);
  // Throws RunError (blow-up, solver failure, an output that cannot be written) after writing the
  // failure into run.h5 / solve.log, as far as they still take it.
  RunOutcome run();
  const SolverState& state() const { return state_; }

 private:
  // One time step, sub-step by sub-step.
  void reorder_particles_if_due();
  void build_neighbours();
  void update_operators();
  void detect_surface();
  void check_conservation();
  void set_wall_velocities();
  void predict(double dt);
  void solve_pressure(double dt);
  void correct(double dt);
  void shift_and_move(double dt);
  void choose_next_time_step(double dt);
  void check_for_blow_up(double dt);
  void step();
  RunOutcome time_loop();

  void write_snapshot_if_due();
  void remember_restart_point();
  // Returns the step the checkpoint holds: with a kept multigrid hierarchy an earlier one.
  std::int64_t write_checkpoint_now(bool at_end = false);
  void finish(const std::string& status);
  bool finished_ = false;  // finish() was called: run.h5 holds this run's status
  // `what` heads the message: a blow-up, or a conservation limit the run was held to.
  [[noreturn]] void fail(const std::string& cause, std::int64_t particle,
                         const char* what = "blow-up");
  void log_neighbourhood(std::size_t i);

  const CaseConfig config_;
  const CaseData case_data_;
  const SolveOptions options_;
  Constants constants_;
  SolverState state_;
  // ppe.amg_reuse_steps > 1: the state before the last step whose PPE solve built its
  // preconditioner afresh, and the step-log length then. A restart can take the uninterrupted
  // run's path only from such a state, so checkpoints hold it (hierarchies are not saved).
  SolverState restart_point_;
  std::size_t restart_point_log_ = 0;

  operators::NeighbourList neighbours_;
  operators::Sph2Geometry geometry_;
  operators::TransformedOperators transformed_;
  operators::MorrisLaplacian morris_;
  BedAtParticles bed_;
  std::vector<WallSide> wall_side_;
  FreeSurface surface_;
  WallExtrapolation wall_extrapolation_;
  PpeSolver ppe_solver_;
  Relaxation relaxation_ = Relaxation::compression;  // ppe.relaxation, parsed once
  bool adjoint_divergence_ = false;                  // ppe.divergence = "adjoint"
  bool morris_laplacian_ = false;                    // ppe.laplacian = "morris"
  bool momentum_surface_pressure_ = false;           // free_surface.pressure = "momentum"
  bool predicted_surface_level_ = true;              // free_surface.level = "predicted"
  ClosedDomainPpe closed_ppe_;
  SparseMatrix ppe_matrix_;
  Eigen::VectorXd ppe_rhs_, ppe_solution_;
  double c0_ = 1;
  std::vector<double> reference_density_;
  double bed_roughness_ = 0;

  // Conservation (guard.*): the potential energy's reference height, and the check itself.
  double energy_y_ref_ = 0;
  double speed_limit_ = 0;  // guard.speed_factor × free-fall speed; 0 = not checked
  ConservationMonitor conservation_{GuardConfig{}, 0, false};
  EnergyBudget step_budget_;  // this step's work by sub-step (the energy monitor's row)
  // The fluid's kinetic energy as the last sub-step left it (set at the start of each step, in
  // check_conservation); kinetic_change measures (u, v) against it and moves it on, so each
  // velocity field is summed once per step.
  double kinetic_ = 0;
  double kinetic_change(std::span<const double> u, std::span<const double> v);

  // Work arrays, sized once.
  std::vector<std::uint8_t> wet_rows_left_, wet_rows_right_;
  std::vector<double> volume_, colour_volume_, u_star_, v_star_, lap_u_, lap_v_, divergence_,
      density_, surface_pressure_, dpdx_, dpdy_, u_old_, v_old_, shift_xi_, shift_zeta_, scratch_a_,
      scratch_b_, scratch_c_, scratch_d_;
  PpeSolveStats last_ppe_;
  std::size_t wall_corrections_ = 0;
  std::size_t bed_contacts_ = 0;
  std::size_t collisions_ = 0;
  std::size_t ppe_rows_replaced_ = 0;
  std::size_t viscous_rows_limited_ = 0;  // predict_velocity's stability limit, summed

  // particles.reorder_interval: the permutation and one scratch buffer per element type.
  CellOrder cell_order_;
  std::vector<double> reorder_real_;
  std::vector<std::int64_t> reorder_id_;
  std::vector<std::int32_t> reorder_int_;
  std::size_t reorderings_ = 0;

  PhaseTimers timers_;
  Progress progress_;
  SolveLog log_;
  StepLog step_log_;
  StepMonitors monitors_;
  std::vector<ProcessRecord> processes_;  // of this run: earlier processes, then this one
  double wall_start_ = 0, last_checkpoint_wall_ = 0;
  std::int64_t steps_this_run_ = 0;
};

}  // namespace bfsph::solver
