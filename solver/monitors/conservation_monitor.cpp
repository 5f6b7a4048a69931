#include "monitors/conservation_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace bfsph::solver {

namespace {

std::string percent(double f) {
  std::ostringstream os;
  os << std::showpos << std::setprecision(3) << 100 * f << " %";
  return os.str();
}

}  // namespace

ConservationMonitor::ConservationMonitor(const GuardConfig& guard, double initial_energy,
                                         bool energy_checked)
    : guard_(guard), initial_energy_(initial_energy), energy_checked_(energy_checked) {}

ConservationMonitor::Verdict ConservationMonitor::check(double energy, double density_drift) {
  Verdict v;
  if (energy_checked_) {
    energy_change_ = (energy - initial_energy_) / initial_energy_;
    energy_change_max_ = std::max(energy_change_max_, energy_change_);
  }
  density_drift_ = density_drift;
  if (!energy_warned_ && energy_checked_ && energy_change_ > guard_.energy_warning) {
    energy_warned_ = true;
    v.warnings.push_back("kinetic + potential energy is " + percent(energy_change_) +
                         " above its initial value (guard.energy_warning); " + budget_.describe() +
                         " since this run started");
  }
  if (!density_warned_ && std::abs(density_drift_) > guard_.density_warning) {
    density_warned_ = true;
    v.warnings.push_back("the interior fluid density has drifted by " + percent(density_drift_) +
                         " (guard.density_warning)");
  }
  if (energy_checked_ && energy_change_ > guard_.energy_gain)
    v.failure =
        "energy rose " + percent(energy_change_) +
        " above its initial value, beyond guard.energy_gain = " + percent(guard_.energy_gain) +
        ": the scheme is adding energy (" + budget_.describe() + " since this run started)";
  else if (std::isfinite(density_drift_) && std::abs(density_drift_) > guard_.density_drift)
    v.failure = "the interior fluid density drifted by " + percent(density_drift_) +
                ", beyond guard.density_drift = " + percent(guard_.density_drift);
  return v;
}

std::string ConservationMonitor::line() const {
  std::ostringstream os;
  os << std::showpos << std::setprecision(3);
  if (energy_checked_)
    os << "energy " << 100 * energy_change_ << " % of E(0) (max " << 100 * energy_change_max_
       << " % in this run, E(0) = " << std::noshowpos << std::setprecision(6) << initial_energy_
       << std::showpos << std::setprecision(3) << " J/m), ";
  os << "interior density drift " << 100 * density_drift_
     << " %; energy budget of this run: " << budget_.describe();
  return os.str();
}

}  // namespace bfsph::solver
