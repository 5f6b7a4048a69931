// A point probe: the fluid's velocity and pressure at a point, interpolated from one snapshot's
// fluid particles with the solver's kernel in the computational plane (ξ = x, ζ = y − h(x)), with
// Shepard's normalisation: f(r) = Σ_j V_j f_j W(r − r_j) / Σ_j V_j W(r − r_j), which a uniform
// field reads exactly, against a wall or the surface too. Where the particles fill less than half
// of the kernel's support (Σ_j V_j W < 1/2; 1 inside the water) the probe is dry: NaN.
#pragma once

#include <span>
#include <string>

namespace bfsph::post {

struct ProbeReading {
  double u, v, p;
};

struct FluidParticles {
  std::span<const double> xi, zeta, volume, u, v, p;
};

ProbeReading probe_reading(const FluidParticles& fluid, double xi, double zeta,
                           const std::string& kernel, double h_over_dx, double dx);

}  // namespace bfsph::post
