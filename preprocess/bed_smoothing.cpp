#include "bed_smoothing.hpp"

#include <algorithm>
#include <cmath>

namespace bfsph {

namespace {

// Antiderivatives of K(u) and u K(u), K = 35/32 (1 - u²)³.
double kernel_mass(double u) {
  const double u2 = u * u;
  return 35.0 / 32.0 * u * (1 - u2 + 0.6 * u2 * u2 - u2 * u2 * u2 / 7);
}
double kernel_moment(double u) {
  const double u2 = u * u;
  return 35.0 / 32.0 * u2 * (0.5 - 0.75 * u2 + 0.5 * u2 * u2 - u2 * u2 * u2 / 8);
}

}  // namespace

double profile_value(const BedProfile& p, double x) {
  const auto& xs = p.x;
  std::size_t k = 0;
  if (x >= xs.back())
    k = xs.size() - 2;
  else if (x > xs.front())
    k = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin()) - 1;
  const double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
  return p.z[k] + t * (p.z[k + 1] - p.z[k]);
}

EndTrend end_trend(const BedProfile& p, double s, bool right) {
  // Least-squares line through the points within s of the end (at least the last two): the last
  // segment alone of a noisy survey (2 mm apart, 5 mm noise) can slope by 3 and, extended over
  // the smoothing window, tilt the smoothed bed at the wall.
  const auto& xs = p.x;
  const std::size_t n = xs.size();
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  std::size_t m = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = right ? n - 1 - j : j;
    if (m >= 2 && std::abs(xs[k] - (right ? xs[n - 1] : xs[0])) > s) break;
    sx += xs[k], sz += p.z[k], sxx += xs[k] * xs[k], sxz += xs[k] * p.z[k];
    ++m;
  }
  const double mm = static_cast<double>(m);
  const double slope = (mm * sxz - sx * sz) / (mm * sxx - sx * sx);
  const double x_end = right ? xs[n - 1] : xs[0];
  return {(sz + slope * (mm * x_end - sx)) / mm, slope};
}

double smoothed_profile_value(const BedProfile& p, double x, double s) {
  const auto& xs = p.x;
  const std::size_t n = xs.size();
  double total = 0;
  // ∫ K over [t0, t1] of the line z0 + slope (t − x0), in u = (t − x)/s.
  const auto piece = [&](double t0, double t1, double x0, double z0, double slope) {
    const double ua = std::max(-1.0, (t0 - x) / s), ub = std::min(1.0, (t1 - x) / s);
    if (ub <= ua) return;
    const double c0 = z0 + slope * (x - x0), c1 = slope * s;
    total +=
        c0 * (kernel_mass(ub) - kernel_mass(ua)) + c1 * (kernel_moment(ub) - kernel_moment(ua));
  };
  // Beyond its ends the profile goes on straight, along the trend of its last stretch.
  if (x - s < xs[0]) {
    const auto t = end_trend(p, s, false);
    piece(x - s, xs[0], xs[0], t.value, t.slope);
  }
  if (x + s > xs[n - 1]) {
    const auto t = end_trend(p, s, true);
    piece(xs[n - 1], x + s, xs[n - 1], t.value, t.slope);
  }
  auto first = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(std::upper_bound(xs.begin(), xs.end(), x - s) - xs.begin() - 1, 0,
                                 static_cast<std::ptrdiff_t>(n) - 2));
  for (std::size_t k = first; k + 1 < n && xs[k] < x + s; ++k)
    piece(xs[k], xs[k + 1], xs[k], p.z[k], (p.z[k + 1] - p.z[k]) / (xs[k + 1] - xs[k]));
  return total;
}

CubicSpline fit_bed(const BedProfile& p, double s, double a, double b, double ds) {
  if (s <= 0) {
    std::vector<double> x, z;
    if (a < p.x.front()) {
      x.push_back(a);
      z.push_back(profile_value(p, a));
    }
    x.insert(x.end(), p.x.begin(), p.x.end());
    z.insert(z.end(), p.z.begin(), p.z.end());
    if (b > p.x.back()) {
      x.push_back(b);
      z.push_back(profile_value(p, b));
    }
    return CubicSpline(std::move(x), std::move(z));
  }
  const auto n = static_cast<std::size_t>(std::ceil((b - a) / ds));
  std::vector<double> x(n + 1), z(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    x[k] = a + (b - a) * static_cast<double>(k) / static_cast<double>(n);
    z[k] = smoothed_profile_value(p, x[k], s);
  }
  return CubicSpline(std::move(x), std::move(z));
}

}  // namespace bfsph
