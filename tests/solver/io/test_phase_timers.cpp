#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include "io/phase_timers.hpp"

namespace bfsph::solver {
namespace {

TEST(PhaseTimers, ScopesAccumulate) {
  PhaseTimers timers;
  for (int k = 0; k < 3; ++k) {
    auto t = timers.scope("ppe_solve");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double after_three = timers.seconds("ppe_solve");
  { auto t = timers.scope("neighbours"); }
  {
    auto t = timers.scope("ppe_solve");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_GE(timers.seconds("neighbours"), 0.0);
  EXPECT_GT(after_three, 0.0);
  EXPECT_GE(timers.seconds("ppe_solve"), after_three);
  // sleep_for waits at least as long as asked, so 3 × 5 ms of sleeping outweighs an empty scope.
  EXPECT_GE(after_three, timers.seconds("neighbours"));
  EXPECT_EQ(timers.seconds("output"), 0.0);
  EXPECT_DOUBLE_EQ(timers.total_seconds(),
                   timers.seconds("ppe_solve") + timers.seconds("neighbours"));
}

TEST(PhaseTimers, EndStepRecordsWhatEachPhaseTookInThatStep) {
  PhaseTimers timers;
  timers.add("operators", 2.0);
  timers.start_steps();  // what came before is in the totals, in no step
  timers.add("operators", 2.0);
  timers.add("output", 0.5);
  timers.end_step();
  {
    auto t = timers.scope("operators");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    t.stop();
    timers.add("operators", 3.0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // in no phase, in the step's wall
  timers.end_step();
  timers.add("ppe_solve", 1.0);  // after the last step: in the totals, in no step
  const auto& steps = timers.step_seconds();
  ASSERT_EQ(steps.size(), PhaseTimers::phase_names.size());
  for (const auto& series : steps) ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(steps[1][0], 2.0);  // operators
  EXPECT_GE(steps[1][1], 3.005);
  EXPECT_LT(steps[1][1], 4.0);
  EXPECT_EQ(steps[5], (std::vector<double>{0.5, 0.0}));  // output
  EXPECT_EQ(steps[3], (std::vector<double>{0.0, 0.0}));  // ppe_solve
  EXPECT_EQ(timers.seconds("ppe_solve"), 1.0);
  EXPECT_DOUBLE_EQ(timers.seconds("operators"), 4.0 + steps[1][1]);
  // The wall time of a step is the clock's, not the phases' (add() takes no time).
  const auto& wall = timers.step_wall_seconds();
  ASSERT_EQ(wall.size(), 2u);
  EXPECT_GE(wall[0], 0.0);
  EXPECT_LT(wall[0], 0.5);
  EXPECT_GE(wall[1], 0.010);
  EXPECT_GE(wall[1], steps[1][1] - 3.0 + 0.005);
}

TEST(PhaseTimers, StopEndsAScopeOnce) {
  PhaseTimers timers;
  auto t = timers.scope("shifting");
  t.stop();
  const double once = timers.seconds("shifting");
  t.stop();
  EXPECT_EQ(timers.seconds("shifting"), once);
  auto moved = timers.scope("output");
  auto other = std::move(moved);
  other.stop();
  moved.stop();  // a moved-from guard adds nothing
  EXPECT_GE(timers.seconds("output"), 0.0);
}

TEST(PhaseTimers, NamesSecondsAndReport) {
  PhaseTimers timers;
  timers.add("operators", 3.0);
  timers.add("other", 1.0);
  const auto names = timers.names();
  const auto seconds = timers.seconds();
  ASSERT_EQ(names.size(), 7u);
  ASSERT_EQ(seconds.size(), names.size());
  EXPECT_EQ(names.front(), "neighbours");
  EXPECT_EQ(names.back(), "other");
  EXPECT_EQ(seconds[1], 3.0);
  std::ostringstream os;
  timers.report(os);
  EXPECT_NE(os.str().find("operators"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("75.0%"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("total"), std::string::npos) << os.str();
  EXPECT_THROW((void)timers.scope("ppe-solve"), std::invalid_argument);
}

// A fake peak the test raises by hand: each rise belongs to the scope it happens in, a rise
// between scopes to "other", and nested scopes do not count one rise twice.
std::int64_t fake_peak_bytes = 0;
std::int64_t fake_peak() {
  return fake_peak_bytes;
}

TEST(PhaseTimers, PeakRaisesGoToThePhaseThatCausedThem) {
  fake_peak_bytes = 1000;
  PhaseTimers timers;
  timers.track_peak(fake_peak);
  EXPECT_EQ(timers.peak_at_start(), 1000);
  {
    auto t = timers.scope("neighbours");
    fake_peak_bytes += 200;
  }
  fake_peak_bytes += 30;  // outside every scope
  {
    auto t = timers.scope("ppe_solve");
    fake_peak_bytes += 500;
    {
      auto inner = timers.scope("output");
      fake_peak_bytes += 7;
    }
    fake_peak_bytes += 11;  // back in ppe_solve
  }
  { auto t = timers.scope("neighbours"); }  // no rise: nothing added
  const auto raises = timers.peak_raises();
  ASSERT_EQ(raises.size(), timers.names().size());
  EXPECT_EQ(raises[0], 200);  // neighbours
  EXPECT_EQ(raises[3], 511);  // ppe_solve
  EXPECT_EQ(raises[5], 7);    // output, inside ppe_solve
  EXPECT_EQ(raises[6], 30);   // other
  EXPECT_EQ(raises[1] + raises[2] + raises[4], 0);
  std::ostringstream os;
  timers.report(os);
  EXPECT_NE(os.str().find("peak raise [MiB]"), std::string::npos) << os.str();
}

TEST(PhaseTimers, ScopesStoppedOutOfOrderLeaveTheRightPhaseOpen) {
  fake_peak_bytes = 0;
  PhaseTimers timers;
  timers.track_peak(fake_peak);
  auto outer = timers.scope("operators");
  auto inner = timers.scope("ppe_solve");
  outer.stop();  // before the inner one: ppe_solve is still open
  fake_peak_bytes += 5;
  inner.stop();
  fake_peak_bytes += 3;  // nothing open any more
  { auto t = timers.scope("shifting"); }
  const auto raises = timers.peak_raises();
  EXPECT_EQ(raises[3], 5);  // ppe_solve
  EXPECT_EQ(raises[6], 3);  // other, not operators (already stopped)
  EXPECT_EQ(raises[1], 0);
  // Deeper than the room kept for open scopes.
  std::vector<ScopedPhase> deep;
  for (int k = 0; k < 20; ++k) deep.push_back(timers.scope("output"));
  fake_peak_bytes += 2;
  deep.clear();
  EXPECT_EQ(timers.peak_raises()[5], 2);
}

TEST(PhaseTimers, NoPeakColumnUnlessTracked) {
  PhaseTimers timers;
  { auto t = timers.scope("operators"); }
  std::ostringstream os;
  timers.report(os);
  EXPECT_EQ(os.str().find("peak"), std::string::npos) << os.str();
  for (const auto r : timers.peak_raises()) EXPECT_EQ(r, 0);
}

}  // namespace
}  // namespace bfsph::solver
