// Particles as structure-of-arrays. Positions are computational (ξ, ζ); velocities are physical
// Cartesian (u, v) (docs/method.md, "The transform"). Volumes never change (the map's Jacobian
// is 1).
#pragma once

#include <cstdint>
#include <vector>

namespace bfsph {

enum class ParticleKind : std::int32_t { fluid = 0, wall = 1, dummy = 2 };

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> kind;
  std::vector<double> xi, zeta, u, v, p, volume;

  std::size_t size() const { return xi.size(); }
  void add(std::int64_t id_, ParticleKind kind_, double xi_, double zeta_, double volume_) {
    id.push_back(id_);
    kind.push_back(static_cast<std::int32_t>(kind_));
    xi.push_back(xi_);
    zeta.push_back(zeta_);
    u.push_back(0);
    v.push_back(0);
    p.push_back(0);
    volume.push_back(volume_);
  }
  std::size_t count(ParticleKind k) const {
    std::size_t n = 0;
    for (auto x : kind) n += x == static_cast<std::int32_t>(k);
    return n;
  }
};

}  // namespace bfsph
