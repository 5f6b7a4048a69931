#include "seeding.hpp"

#include <cmath>

namespace bfsph {

SeedResult seed_particles(const WaterRegions& water, const CubicSpline& bed,
                          const Lattice& lattice) {
  const double dx = lattice.dx;
  const auto nx = static_cast<long>(std::llround((lattice.x_max - lattice.x_min) / dx));
  std::vector<double> columns(static_cast<std::size_t>(nx));
  for (long i = 0; i < nx; ++i)
    columns[static_cast<std::size_t>(i)] = lattice.x_min + (static_cast<double>(i) + 0.5) * dx;
  const auto crossings = column_crossings(water, columns);

  const double lid_zeta = std::ceil(lattice.height / dx - 1e-9) * dx;
  SeedResult out;
  Particles& pa = out.particles;
  std::int64_t next_id = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const double xi = columns[c];
    const double h = bed.value(xi);
    const auto& ys = crossings[c];
    for (std::size_t k = 0; k + 1 < ys.size(); k += 2) {
      const double zeta_lo = std::max(0.0, ys[k] - h);
      if (ys[k + 1] - h > out.water_top) {
        out.water_top = ys[k + 1] - h;
        out.water_top_xi = xi;
      }
      // Water above a lid would sit inside its wall layers: the lid clips it like the bed does.
      const double zeta_hi = lattice.lid ? std::min(ys[k + 1] - h, lid_zeta) : ys[k + 1] - h;
      out.max_depth = std::max(out.max_depth, zeta_hi);
      if (lattice.fit_surface) {
        // The interval holds round(L/dx) particles spaced L/N apart: the top cell then ends on
        // the water surface instead of up to dx/2 away from it, at the price of volumes dx·L/N.
        const double length = zeta_hi - zeta_lo;
        const auto count = static_cast<long>(std::llround(length / dx));
        const double spacing = count > 0 ? length / static_cast<double>(count) : 0;
        for (long j = 0; j < count; ++j)
          pa.add(next_id++, ParticleKind::fluid, xi,
                 zeta_lo + (static_cast<double>(j) + 0.5) * spacing, dx * spacing);
        continue;
      }
      // Rows with zeta_lo < (j + 1/2) dx < zeta_hi, and never below the bed.
      const long j0 = std::max(0L, static_cast<long>(std::floor(zeta_lo / dx - 0.5)) + 1);
      for (long j = j0;; ++j) {
        const double zeta = (static_cast<double>(j) + 0.5) * dx;
        if (zeta >= zeta_hi) break;
        if (zeta <= zeta_lo) continue;
        pa.add(next_id++, ParticleKind::fluid, xi, zeta, dx * dx);
      }
    }
  }

  out.height = lattice.height > 0 ? lattice.height : 2 * out.max_depth;
  out.height = std::ceil(out.height / dx - 1e-9) * dx;
  const long layers = lattice.layers;
  const auto rows = static_cast<long>(std::llround(out.height / dx));
  // Bed layers span the side walls' feet too, so corner particles see a full support.
  for (long i = -layers; i < nx + layers; ++i) {
    const double xi = lattice.x_min + (static_cast<double>(i) + 0.5) * dx;
    const bool inside = i >= 0 && i < nx;
    for (long k = 0; k < layers; ++k) {
      const auto kind = inside && k == 0 ? ParticleKind::wall : ParticleKind::dummy;
      pa.add(next_id++, kind, xi, -(static_cast<double>(k) + 0.5) * dx, dx * dx);
    }
  }
  // The lid mirrors the bed layers at ζ = height, across the side walls' tops as well, so the
  // upper corner particles see a full support just as the lower ones do.
  if (lattice.lid)
    for (long i = -layers; i < nx + layers; ++i) {
      const double xi = lattice.x_min + (static_cast<double>(i) + 0.5) * dx;
      const bool inside = i >= 0 && i < nx;
      for (long k = 0; k < layers; ++k) {
        const auto kind = inside && k == 0 ? ParticleKind::wall : ParticleKind::dummy;
        pa.add(next_id++, kind, xi, out.height + (static_cast<double>(k) + 0.5) * dx, dx * dx);
      }
    }
  for (long j = 0; j < rows; ++j) {
    const double zeta = (static_cast<double>(j) + 0.5) * dx;
    for (long m = 0; m < layers; ++m) {
      const auto kind = m == 0 ? ParticleKind::wall : ParticleKind::dummy;
      const double offset = (static_cast<double>(m) + 0.5) * dx;
      pa.add(next_id++, kind, lattice.x_min - offset, zeta, dx * dx);
      pa.add(next_id++, kind, lattice.x_max + offset, zeta, dx * dx);
    }
  }
  return out;
}

}  // namespace bfsph
