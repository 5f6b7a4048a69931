#include "density_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "operators/kernels.hpp"

namespace bfsph::post {

namespace {

// Uniform bins of the support radius over the points' bounding box: neighbours of a point lie in
// its own and the eight surrounding bins.
class BinGrid {
 public:
  BinGrid(const std::vector<double>& xi, const std::vector<double>& zeta, double cell)
      : cell_(cell) {
    x0_ = *std::min_element(xi.begin(), xi.end());
    z0_ = *std::min_element(zeta.begin(), zeta.end());
    nx_ = static_cast<long>((*std::max_element(xi.begin(), xi.end()) - x0_) / cell) + 1;
    nz_ = static_cast<long>((*std::max_element(zeta.begin(), zeta.end()) - z0_) / cell) + 1;
    bins_.resize(static_cast<std::size_t>(nx_ * nz_));
    for (std::size_t i = 0; i < xi.size(); ++i) bins_[bin(xi[i], zeta[i])].push_back(i);
  }

  template <class F>
  void for_each_near(double xi, double zeta, F&& f) const {
    const long bx = static_cast<long>((xi - x0_) / cell_),
               bz = static_cast<long>((zeta - z0_) / cell_);
    for (long ix = std::max(0L, bx - 1); ix <= std::min(nx_ - 1, bx + 1); ++ix)
      for (long iz = std::max(0L, bz - 1); iz <= std::min(nz_ - 1, bz + 1); ++iz)
        for (const auto j : bins_[static_cast<std::size_t>(ix * nz_ + iz)]) f(j);
  }

 private:
  std::size_t bin(double xi, double zeta) const {
    const long ix = std::clamp(static_cast<long>((xi - x0_) / cell_), 0L, nx_ - 1);
    const long iz = std::clamp(static_cast<long>((zeta - z0_) / cell_), 0L, nz_ - 1);
    return static_cast<std::size_t>(ix * nz_ + iz);
  }
  double cell_, x0_ = 0, z0_ = 0;
  long nx_ = 1, nz_ = 1;
  std::vector<std::vector<std::size_t>> bins_;
};

}  // namespace

double mean_density_error(const PointSet& fluid, std::span<const std::int32_t> free_surface,
                          const PointSet& fixed, const std::string& kernel_name, double h_over_dx,
                          double dx) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (fluid.xi.empty()) return nan;
  const auto kernel = operators::Kernel::named(kernel_name, dx, h_over_dx);
  const double radius = kernel.support_radius();

  // C0: the same sum on an infinite square lattice of spacing dx, volume dx² each.
  const auto reach = static_cast<long>(std::ceil(radius / dx));
  double c0 = 0;
  for (long a = -reach; a <= reach; ++a)
    for (long b = -reach; b <= reach; ++b)
      c0 += dx * dx * kernel.value(dx * std::hypot(static_cast<double>(a), static_cast<double>(b)));

  std::vector<double> xi(fluid.xi.begin(), fluid.xi.end()),
      zeta(fluid.zeta.begin(), fluid.zeta.end());
  std::vector<double> volume(fluid.volume.begin(), fluid.volume.end());
  std::vector<bool> surface(xi.size(), false);
  for (std::size_t i = 0; i < free_surface.size(); ++i) surface[i] = free_surface[i] != 0;
  xi.insert(xi.end(), fixed.xi.begin(), fixed.xi.end());
  zeta.insert(zeta.end(), fixed.zeta.begin(), fixed.zeta.end());
  volume.insert(volume.end(), fixed.volume.begin(), fixed.volume.end());
  surface.resize(xi.size(), false);
  const BinGrid grid(xi, zeta, radius);

  double sum = 0;
  std::size_t interior = 0;
  for (std::size_t i = 0; i < fluid.xi.size(); ++i) {
    double c = 0;
    bool near_surface = false;
    grid.for_each_near(xi[i], zeta[i], [&](std::size_t j) {
      const double r = std::hypot(xi[j] - xi[i], zeta[j] - zeta[i]);
      if (r >= radius) return;
      c += volume[j] * kernel.value(r);
      near_surface = near_surface || surface[j];
    });
    if (near_surface) continue;
    sum += c / c0 - 1;
    ++interior;
  }
  return interior ? sum / static_cast<double>(interior) : nan;
}

}  // namespace bfsph::post
