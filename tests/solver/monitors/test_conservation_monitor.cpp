// The conservation check's decisions on given energies and drifts, where the answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "monitors/conservation_monitor.hpp"

namespace bfsph::solver {
namespace {

GuardConfig guard() {
  GuardConfig g;
  g.energy_warning = 0.01;
  g.energy_gain = 0.05;
  g.density_warning = 0.01;
  g.density_drift = 0.1;
  return g;
}

TEST(ConservationMonitor, WarnsOnceAndStopsPastTheLimitNamingTheBudget) {
  ConservationMonitor m(guard(), 100.0, true);
  EXPECT_TRUE(m.check(100.5, 0.0).warnings.empty());
  EXPECT_DOUBLE_EQ(m.energy_change(), 0.005);
  EnergyBudget work;
  work.pressure = 1.5;
  m.add_step_work(work);
  const auto first = m.check(102.0, 0.0);
  ASSERT_EQ(first.warnings.size(), 1u);
  EXPECT_NE(first.warnings[0].find("+2 % above its initial value (guard.energy_warning)"),
            std::string::npos)
      << first.warnings[0];
  EXPECT_TRUE(first.failure.empty());
  EXPECT_TRUE(m.check(103.0, 0.0).warnings.empty()) << "noted once";
  const auto stop = m.check(106.0, 0.0);
  EXPECT_NE(stop.failure.find("energy rose +6 % above its initial value, beyond "
                              "guard.energy_gain = +5 %: the scheme is adding energy (pressure"),
            std::string::npos)
      << stop.failure;
  EXPECT_NE(m.line().find("energy +6 % of E(0) (max +6 % in this run, E(0) = 100 J/m)"),
            std::string::npos)
      << m.line();
}

TEST(ConservationMonitor, WithoutAnEnergyCheckOnlyTheDensityCounts) {
  // A moving lid: E is not conserved, however much it rises.
  ConservationMonitor m(guard(), 100.0, false);
  EXPECT_TRUE(m.check(1e6, 0.0).failure.empty());
  EXPECT_EQ(m.line().find("energy +"), std::string::npos) << m.line();
  EXPECT_EQ(m.check(0.0, -0.02).warnings.size(), 1u);
  EXPECT_NE(m.check(0.0, -0.2).failure.find("the interior fluid density drifted by -20 %"),
            std::string::npos);
  // No interior yet (NaN): nothing to say.
  ConservationMonitor n(guard(), 100.0, false);
  const auto v = n.check(0.0, std::nan(""));
  EXPECT_TRUE(v.warnings.empty());
  EXPECT_TRUE(v.failure.empty());
}

}  // namespace
}  // namespace bfsph::solver
