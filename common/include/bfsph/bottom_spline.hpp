// The bed y = h(x) as a C² cubic spline with analytic h' and h''. One implementation, used by the
// preprocessor (which builds it), the solver (h', h'' at particles) and the postprocessor
// (mapping).
#pragma once

#include <span>
#include <vector>

namespace bfsph {

struct BedPoint {
  double h, dh, d2h;
};

// Interpolating cubic spline with not-a-knot end conditions, so cubics are reproduced exactly and
// smooth data converges at fourth order. Stored as knots, values and second-derivative moments.
class CubicSpline {
 public:
  CubicSpline() = default;
  // Interpolates (x_k, y_k); x strictly increasing, at least two points.
  CubicSpline(std::vector<double> x, std::vector<double> y);
  // Rebuilds a spline from stored knots, values and moments (as written to case.h5).
  static CubicSpline from_moments(std::vector<double> x, std::vector<double> y,
                                  std::vector<double> m);

  BedPoint operator()(double x) const;  // extrapolates with the end cubics outside the knots
  double value(double x) const { return (*this)(x).h; }

  const std::vector<double>& knots() const { return x_; }
  const std::vector<double>& values() const { return y_; }
  const std::vector<double>& moments() const { return m_; }
  double x_begin() const { return x_.front(); }
  double x_end() const { return x_.back(); }

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, y_, m_;
  bool uniform_ = false;
  double inv_spacing_ = 0;
};

}  // namespace bfsph
