#include <gtest/gtest.h>

#include <cmath>

#include "bed_smoothing.hpp"

namespace bfsph {
namespace {

BedProfile profile(std::vector<double> x, std::vector<double> z) {
  BedProfile p;
  p.x = std::move(x);
  p.z = std::move(z);
  p.origin.assign(p.x.size(), "test");
  return p;
}

TEST(BedSmoothing, LeavesStraightStretchesWhereTheyAre) {
  const auto p = profile({0, 1, 2}, {0.1, 0.3, 0.5});  // one straight line
  for (double x = -0.5; x < 2.5; x += 0.05)
    EXPECT_NEAR(smoothed_profile_value(p, x, 0.3), 0.1 + 0.2 * x, 1e-13);
}

TEST(BedSmoothing, NoisyEndsContinueAlongTheirTrend) {
  // A survey of the line z = 0.1 − 0.01 x every 2 mm with ±5 mm alternating noise: the last
  // segment slopes by ±5, but the least-squares line through the last window does not, so the
  // smoothed bed at and past the ends stays on the line to well within the noise.
  std::vector<double> x, z;
  for (int k = 0; k <= 1000; ++k) {
    x.push_back(0.002 * k);
    z.push_back(0.1 - 0.01 * x.back() + (k % 2 ? 0.005 : -0.005));
  }
  const auto p = profile(x, z);
  EXPECT_NEAR(end_trend(p, 0.1, false).slope, -0.01, 0.05);
  EXPECT_NEAR(end_trend(p, 0.1, true).slope, -0.01, 0.05);
  EXPECT_NEAR(end_trend(p, 0.1, false).value, 0.1, 1e-3);
  EXPECT_NEAR(end_trend(p, 0.1, true).value, 0.08, 1e-3);
  for (double at : {-0.1, 0.0, 0.05, 1.95, 2.0, 2.1})
    EXPECT_NEAR(smoothed_profile_value(p, at, 0.1), 0.1 - 0.01 * at, 1e-3) << at;
  const auto spline = fit_bed(p, 0.1, -0.12, 2.12, 0.1 / 8);
  for (double at = -0.12; at <= 2.12; at += 0.01) EXPECT_LT(std::abs(spline(at).dh), 0.1) << at;
}

TEST(BedSmoothing, KinkDeviationStaysWithinTheBound) {
  // A crest with slopes +m and -m: the smoothed crest drops by exactly (2m/2) s E|u|, with
  // E|u| = 35/128 for the triweight; nowhere is the deviation larger.
  const double m = 0.4 / 3, s = 0.3;
  const auto p = profile({0, 3, 6}, {0, 0.4, 0});
  const double bound = m * s * 35.0 / 128.0;
  const auto spline = fit_bed(p, s, -0.2, 6.2, s / 8);
  double worst = 0, worst_x = 0;
  for (double x = 0; x <= 6; x += 0.001) {
    const double d = std::abs(spline.value(x) - profile_value(p, x));
    if (d > worst) {
      worst = d;
      worst_x = x;
    }
  }
  EXPECT_NEAR(worst, bound, 1e-4 * bound);
  EXPECT_NEAR(worst_x, 3.0, 0.002);
  // Away from the kink (farther than s), the bed is untouched.
  EXPECT_NEAR(spline.value(2.0), profile_value(p, 2.0), 1e-9);
  EXPECT_NEAR(spline(2.0).dh, m, 1e-8);
}

TEST(BedSmoothing, SmoothedBedIsCurvedOnlyNearTheKink) {
  const double s = 0.2;
  const auto spline = fit_bed(profile({0, 1, 2}, {0, 0, 0.5}), s, -0.1, 2.1, s / 16);
  // h'' integrates to the slope jump and equals the kernel shape: peak 35/32 * 0.5 / s.
  EXPECT_NEAR(spline(1.0).d2h, 35.0 / 32.0 * 0.5 / s, 5e-3 * 0.5 / s);
  EXPECT_NEAR(spline(0.7).d2h, 0.0, 1e-6);
  EXPECT_NEAR(spline(1.3).d2h, 0.0, 1e-6);
}

TEST(BedSmoothing, WithoutSmoothingTheSplineInterpolatesTheInput) {
  const auto p = profile({0, 0.5, 1.2, 2}, {0, 0.2, 0.1, 0.3});
  const auto spline = fit_bed(p, 0.0, -0.1, 2.1, 0.01);
  for (std::size_t k = 0; k < p.x.size(); ++k) EXPECT_NEAR(spline.value(p.x[k]), p.z[k], 1e-13);
}

}  // namespace
}  // namespace bfsph
