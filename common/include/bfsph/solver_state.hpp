// The solver's whole state between steps: everything a checkpoint must hold for a restart to
// continue bit-identically (with one thread).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bfsph/particles.hpp"

namespace bfsph {

struct SolverState {
  // All particles: fluid (kind 0) move; wall (1) and dummy (2) are fixed in (xi, zeta) but carry
  // the velocity and pressure the boundary conditions gave them last step.
  Particles particles;
  std::vector<std::int32_t> free_surface;  // 1 where a fluid particle was on the surface last step
  double time = 0;
  std::int64_t step = 0;
  double dt = 0;                  // the step size the next step will try first
  double max_speed = 0;           // of the last step, for the shifting coefficient
  double next_output_time = 0;    // simulated time of the next snapshot
  std::int64_t output_index = 0;  // number of the next snapshot file
  // Velocity change of the last step over its Δt, physical plane (free_surface.pressure =
  // "momentum" reads it); zero at the start and in checkpoints written before it was kept.
  std::vector<double> accel_x, accel_y;
  // run_identity() of the case the run solves (bfsph/case_file.hpp), carried into the checkpoint
  // and every snapshot.
  std::string run_identity;
};

}  // namespace bfsph
