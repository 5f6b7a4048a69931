// The lid-driven cavity's scores (geometry.lid = true): u along the vertical centreline and v
// along the horizontal one, sampled from a snapshot by a Shepard-normalised kernel sum of the
// fluid particles, f(r) = Σ_j V_j W(r − r_j) f_j / Σ_j V_j W(r − r_j) (the solver's kernel and
// h), and compared with Ghia, Ghia & Shin (1982) Tables I and II (u/U over y/L at x = L/2, v/U over
// x/L at y = H/2). The RMSE is over the table's interior points: its end points are the wall and
// lid velocities themselves, boundary conditions rather than results.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bfsph/case_config.hpp"
#include "bfsph/case_file.hpp"
#include "bfsph/run_folder.hpp"
#include "reference_data.hpp"

namespace bfsph::post {

struct CavityProfile {
  std::vector<double> s, sim;  // dimensionless coordinate, simulated u/U or v/U
};

struct CavityResult {
  double re = 0;          // U L / ν
  double resolution = 0;  // L / dx
  double dx = 0, time = 0;
  CavityProfile u, v;  // 101 samples each along the centrelines
  std::optional<CavityTable> u_ref, v_ref;
  std::optional<double> u_rmse, v_rmse;  // over the references' interior points, / U
  std::size_t u_points = 0, v_points = 0;
  // Σ V |u|²/2 (per unit density and depth) at the last snapshot, and its relative change over
  // the last tenth of the simulated time (steadiness).
  std::optional<double> kinetic_energy, kinetic_energy_change;
};

// Everything from the last snapshot; `kinetic_energy` is per snapshot at `times`. The references
// are the [[reference]] entries with quantity cavity_u / cavity_v (a missing column: no score).
CavityResult analyse_cavity(const CaseConfig& config, const CaseData& case_data,
                            const Snapshot& last, const std::vector<double>& volume,
                            const std::vector<double>& times,
                            const std::vector<double>& kinetic_energy);

// Σ_j V_j (u_j² + v_j²)/2 over the snapshot's particles.
double kinetic_energy(const Snapshot& s, const std::vector<double>& volume);

// OUT/cavity_energy.csv: t_s, kinetic energy per unit density and depth [m^4/s^2].
void write_cavity_energy_csv(const std::filesystem::path& file, const std::vector<double>& times,
                             const std::vector<double>& kinetic_energy);

// plots/cavity_centrelines.png: u/U over y/L and v/U over x/L, with Ghia's points.
void plot_cavity(const std::filesystem::path& dir, const CavityResult& r);

}  // namespace bfsph::post
