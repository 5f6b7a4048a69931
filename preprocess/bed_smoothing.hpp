// The input bed (a polyline, possibly kinked) → the C² spline h(x) all stages use.
// Kinks are removed by convolving the polyline with a compact triweight kernel of radius
// `smoothing_length`, evaluated exactly segment by segment, then interpolated on a fine grid.
#pragma once

#include "bed_profile.hpp"
#include "bfsph/bottom_spline.hpp"

namespace bfsph {

// The input polyline at x, extended linearly beyond its ends.
double profile_value(const BedProfile& profile, double x);

// The least-squares line through the profile's points within s of its left or right end (at
// least two), as its value at the end point and its slope.
struct EndTrend {
  double value, slope;
};
EndTrend end_trend(const BedProfile& profile, double s, bool right);

// Triweight K(u) = 35/32 (1 - u²)³ on |u| < 1, scaled to radius s: C², unit mass, and exact on
// linear pieces, so straight stretches of the bed are left where they are. Beyond its ends the
// profile continues along end_trend.
double smoothed_profile_value(const BedProfile& profile, double x, double s);

// Spline over [a, b]. With s = 0, interpolates the input points (plus linear extensions to reach
// a and b); with s > 0, interpolates the smoothed profile at spacing ds.
CubicSpline fit_bed(const BedProfile& profile, double s, double a, double b, double ds);

}  // namespace bfsph
