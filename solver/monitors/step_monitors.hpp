// The monitors the time loop records at every step into run.h5 /monitors (and the checkpoint):
//   energy     E's relative change since E(0) and the interior density drift, as the guards check
//              them at the step's start (after the steps before it), and the work of each sub-step
//              during the step (the energy audit); attribute initial_energy = E(0) [J/m];
//   devices    how often the scheme's devices acted during the step (wall corrections, bed
//              contacts, pair collisions, PPE rows given Morris weights, viscous rows limited,
//              particle reorderings).
// A row holds the step's own work and counts, not this process's running totals, so a restarted
// run continues each series bit for bit as if it had not stopped; a cumulative sum gives the
// budget.
#pragma once

#include <cstddef>
#include <vector>

#include "bfsph/run_folder.hpp"
#include "scheme/mechanical_energy.hpp"

namespace bfsph::solver {

// The step's work by sub-step, and the devices' counts since this process started.
struct MonitorTotals {
  EnergyBudget budget;  // of this step alone
  std::size_t wall_corrections = 0, bed_contacts = 0, collisions = 0, ppe_rows_replaced = 0,
              viscous_rows_limited = 0, reorderings = 0;
};

class StepMonitors {
 public:
  // The series, empty: their names, columns and units.
  static std::vector<MonitorSeries> layout();

  // E(0) of the seeding [J/m], kept as the energy monitor's attribute initial_energy, so that its
  // relative change and works convert to each other.
  void set_initial_energy(double e0) { initial_energy_ = e0; }

  // Appends one row to each of log's monitors (log.monitors gets the layout if it has none).
  void record(StepLog& log, double energy_change, double density_drift,
              const MonitorTotals& totals);

 private:
  MonitorTotals last_;
  double initial_energy_ = 0;
};

}  // namespace bfsph::solver
