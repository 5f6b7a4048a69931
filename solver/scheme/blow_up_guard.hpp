// A run in trouble stops with a clear cause: NaN/Inf in a fluid particle's velocity or pressure,
// a particle leaving the domain (from move_particles), a fluid particle far faster than free fall,
// or Δt collapsing below its floor.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace bfsph::solver {

// Index of the first fluid particle with a non-finite u, v or p, if any.
std::optional<std::size_t> first_non_finite(std::span<const std::int32_t> kind,
                                            std::span<const double> u, std::span<const double> v,
                                            std::span<const double> p);

// Index of the fastest fluid particle (physical speed |(u, v)|), if there is a fluid particle.
std::optional<std::size_t> fastest_fluid_particle(std::span<const std::int32_t> kind,
                                                  std::span<const double> u,
                                                  std::span<const double> v);

}  // namespace bfsph::solver
