// The per-step monitors' rows: each step's own work and counts, whatever the running totals.
#include <gtest/gtest.h>

#include "monitors/step_monitors.hpp"

namespace bfsph::solver {
namespace {

TEST(StepMonitors, RowsHoldEachStepsOwnWorkAndCounts) {
  StepLog log;
  StepMonitors m;
  m.set_initial_energy(50.0);
  MonitorTotals totals;
  totals.budget.pressure = 0.25;
  totals.collisions = 3;
  log.add(1, 0.01, 0.01, 5, 1e-9);
  m.record(log, 0.001, -0.002, totals);
  totals.budget.pressure = -0.5;  // the next step's own work
  totals.budget.shifting = 0.125;
  totals.collisions = 10;  // a running count: 7 in this step
  totals.reorderings = 1;
  log.add(2, 0.02, 0.01, 4, 1e-9);
  m.record(log, 0.002, -0.001, totals);
  ASSERT_EQ(log.monitors.size(), 2u);
  const auto& energy = log.monitors[0];
  const auto& devices = log.monitors[1];
  EXPECT_EQ(energy.name, "energy");
  EXPECT_EQ(devices.name, "devices");
  const auto column = [](const MonitorSeries& s, const std::string& name) {
    for (std::size_t k = 0; k < s.columns.size(); ++k)
      if (s.columns[k] == name) return s.values[k];
    ADD_FAILURE() << "no column " << name;
    return std::vector<double>{};
  };
  EXPECT_EQ(column(energy, "relative_change"), (std::vector<double>{0.001, 0.002}));
  EXPECT_EQ(column(energy, "pressure_work"), (std::vector<double>{0.25, -0.5}));
  EXPECT_EQ(column(energy, "shifting_work"), (std::vector<double>{0.0, 0.125}));
  EXPECT_EQ(column(devices, "collisions"), (std::vector<double>{3, 7}));
  EXPECT_EQ(column(devices, "reorderings"), (std::vector<double>{0, 1}));
  ASSERT_EQ(energy.attributes.size(), 1u);
  EXPECT_EQ(energy.attributes[0].first, "initial_energy");
  EXPECT_EQ(energy.attributes[0].second, 50.0);
  // The checkpoint's first n steps keep n rows of every series.
  const auto head = log.first(1);
  EXPECT_EQ(head.monitors[0].size(), 1u);
  EXPECT_EQ(head.monitors[1].size(), 1u);
}

}  // namespace
}  // namespace bfsph::solver
