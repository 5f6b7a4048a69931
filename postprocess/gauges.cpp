#include "gauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bfsph::post {

double gauge_depth_vol(std::span<const double> x, std::span<const double> volume, double x_gauge,
                       double dx) {
  double area = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= x_gauge - dx && x[i] < x_gauge + dx) area += volume[i];
  return area / (2 * dx);
}

double gauge_depth_top(std::span<const double> x, std::span<const double> y, double x_gauge,
                       double dx, double bed_at_gauge) {
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i] - x_gauge) < dx) highest = std::max(highest, y[i]);
  // Not clamped at 0: a reading below the bed would show a fault, not a dry gauge.
  return std::isfinite(highest) ? highest + 0.5 * dx - bed_at_gauge : 0.0;
}

double front_position(std::span<const double> x, std::span<const double> zeta, double dx) {
  std::vector<double> near_bed;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (zeta[i] < 2 * dx) near_bed.push_back(x[i]);
  if (near_bed.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(near_bed.begin(), near_bed.end());
  std::size_t front = 0;
  while (front + 1 < near_bed.size() && near_bed[front + 1] - near_bed[front] <= 2 * dx) ++front;
  return near_bed[front] + 0.5 * dx;
}

}  // namespace bfsph::post
