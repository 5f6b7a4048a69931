// The conservation check of every step (guard.*): the mechanical energy against E(0) and the
// interior density drift, each noted once past its warning level and stopping the run past its
// limit, with this process's energy budget (the steps' work by sub-step) to say where the energy
// came from. The solver measures; this decides and words it.
#pragma once

#include <string>
#include <vector>

#include "bfsph/case_config.hpp"
#include "scheme/mechanical_energy.hpp"

namespace bfsph::solver {

class ConservationMonitor {
 public:
  // energy_checked: false where E is not conserved by the physics (a moving lid does work) or
  // E(0) = 0; then only the density is checked.
  ConservationMonitor(const GuardConfig& guard, double initial_energy, bool energy_checked);

  struct Verdict {
    std::vector<std::string> warnings;  // each noted once per process
    std::string failure;                // empty: the run goes on
  };
  // At the start of a step: E (ignored when not checked) and the interior density drift.
  Verdict check(double energy, double density_drift);
  void add_step_work(const EnergyBudget& step) { budget_.add(step); }

  bool energy_checked() const { return energy_checked_; }
  double initial_energy() const { return initial_energy_; }
  double energy_change() const { return energy_change_; }  // (E − E(0))/E(0) at the last check
  double density_drift() const { return density_drift_; }
  // "energy +0.12 % of E(0) (max ...), interior density drift ...; energy budget of this run: ..."
  std::string line() const;

 private:
  GuardConfig guard_;
  double initial_energy_;
  bool energy_checked_;
  double energy_change_ = 0, energy_change_max_ = 0, density_drift_ = 0;
  bool energy_warned_ = false, density_warned_ = false;
  EnergyBudget budget_;
};

}  // namespace bfsph::solver
