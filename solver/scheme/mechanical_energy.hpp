// E = Σ_i ρ V_i (|u_i|²/2 + g (y_i − y_ref)) over the fluid, per metre of width, and where each
// sub-step changes it: the conservation check of the hard cases (issue #7) and its diagnosis.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace bfsph::solver {

// Σ_fluid ρ V |u|²/2 [J/m].
double kinetic_energy(std::span<const std::int32_t> kind, std::span<const double> volume,
                      double rho, std::span<const double> u, std::span<const double> v);

// Σ_fluid ρ V g (y − y_ref) [J/m]; y physical (ζ + h).
double potential_energy(std::span<const std::int32_t> kind, std::span<const double> volume,
                        double rho, double g, std::span<const double> y, double y_ref);

// Σ_fluid ρ V g (a_i + b_i c_i): the potential energy a vertical displacement a + b c carries
// (a shift δζ + h′ δξ, or an advection Δt v with b = 0).
double potential_energy_change(std::span<const std::int32_t> kind, std::span<const double> volume,
                               double rho, double g, std::span<const double> a,
                               std::span<const double> b, std::span<const double> c);

// Changes of E by sub-step, accumulated over the steps of this run [J/m]. The pressure term is
// the corrector's change of kinetic energy plus the potential energy its velocity carries in the
// move (ρVg v Δt): gravity's work cancels in it, so what remains is the work of the pressure, zero
// for an exact projection and negative for a dissipative one.
struct EnergyBudget {
  double viscosity = 0;    // predictor: viscous term and bed friction
  double pressure = 0;     // corrector + advection of potential energy
  double bed_contact = 0;  // surface particles losing their velocity into the bed
  double collision = 0;    // close fluid pairs losing their approach speed
  double shifting = 0;     // velocity correction and the displacement's potential energy
  double wall_clamp = 0;   // particles put back inside, their velocity into the wall removed
  double total() const {
    return viscosity + pressure + bed_contact + collision + shifting + wall_clamp;
  }
  void add(const EnergyBudget& o) {
    viscosity += o.viscosity;
    pressure += o.pressure;
    bed_contact += o.bed_contact;
    collision += o.collision;
    shifting += o.shifting;
    wall_clamp += o.wall_clamp;
  }
  std::string describe() const;  // one line: "pressure +1.2, shifting ..."
};

}  // namespace bfsph::solver
