#include "monitors/step_monitors.hpp"

namespace bfsph::solver {

std::vector<MonitorSeries> StepMonitors::layout() {
  return {
      {"energy",
       {"relative_change", "interior_density_drift", "pressure_work", "shifting_work",
        "viscous_work", "collision_work", "bed_contact_work", "wall_clamp_work"},
       {"1", "1", "J/m", "J/m", "J/m", "J/m", "J/m", "J/m"},
       std::vector<std::vector<double>>(8),
       {}},
      {"devices",
       {"wall_corrections", "bed_contacts", "collisions", "ppe_rows_replaced",
        "viscous_rows_limited", "reorderings"},
       {"count", "count", "count", "count", "count", "count"},
       std::vector<std::vector<double>>(6),
       {}},
  };
}

void StepMonitors::record(StepLog& log, double energy_change, double density_drift,
                          const MonitorTotals& totals) {
  if (log.monitors.empty()) log.monitors = layout();
  // Once (a restart reads the series back without it), not a vector built every step.
  if (log.monitors[0].attributes.empty())
    log.monitors[0].attributes = {{"initial_energy", initial_energy_}};
  const auto& b = totals.budget;
  const auto count = [](std::size_t now, std::size_t before) {
    return static_cast<double>(now - before);
  };
  const double energy[] = {energy_change, density_drift, b.pressure,    b.shifting,
                           b.viscosity,   b.collision,   b.bed_contact, b.wall_clamp};
  const double devices[] = {count(totals.wall_corrections, last_.wall_corrections),
                            count(totals.bed_contacts, last_.bed_contacts),
                            count(totals.collisions, last_.collisions),
                            count(totals.ppe_rows_replaced, last_.ppe_rows_replaced),
                            count(totals.viscous_rows_limited, last_.viscous_rows_limited),
                            count(totals.reorderings, last_.reorderings)};
  for (std::size_t k = 0; k < std::size(energy); ++k)
    log.monitors[0].values[k].push_back(energy[k]);
  for (std::size_t k = 0; k < std::size(devices); ++k)
    log.monitors[1].values[k].push_back(devices[k]);
  last_ = totals;
}

}  // namespace bfsph::solver
