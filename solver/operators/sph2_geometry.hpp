// Per step: L_i, g_ij = V_j L_i ∇w_ij and M_i⁻¹ (SPH(2)), computed once, shared by all.
// The precomputation behind Fujioka, Tsuji, Mitsume & Asai eqs. (10)–(17) (docs/method.md).
#pragma once

#include <cstddef>
#include <span>

#include "operators/corrected_gradient.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/sph2_second_derivatives.hpp"

namespace bfsph::operators {

struct Sph2GeometryParameters {
  CorrectedGradientParameters gradient;
  Sph2Parameters second_derivatives;
};

// Particles whose operator fell back to lower order this step, for the run log.
struct FallbackCounts {
  std::size_t gradient = 0;            // L_i ill-conditioned → uncorrected gradient
  std::size_t second_derivatives = 0;  // M_i ill-conditioned → isotropic Morris split
};

class Sph2Geometry {
 public:
  Sph2Geometry() = default;
  // A copy's SPH(2) part reads the copy's own corrected-gradient weights.
  Sph2Geometry(const Sph2Geometry& other) : gradient_(other.gradient_), second_(other.second_) {
    second_.rebind(gradient_);
  }
  Sph2Geometry& operator=(const Sph2Geometry& other) {
    gradient_ = other.gradient_;
    second_ = other.second_;
    second_.rebind(gradient_);
    return *this;
  }

  // Recomputes everything for the current list and volumes, reusing buffers. nl must outlive
  // this object (it is referenced, not copied; copying a geometry is safe).
  void update(const NeighbourList& nl, std::span<const double> volume,
              const Sph2GeometryParameters& parameters = {});

  const NeighbourList& neighbour_list() const { return gradient_.neighbour_list(); }
  const CorrectedGradient& gradient() const { return gradient_; }
  const Sph2SecondDerivatives& second_derivatives() const { return second_; }
  FallbackCounts fallback_counts() const {
    return {gradient_.fallback_count(), second_.fallback_count()};
  }

 private:
  CorrectedGradient gradient_;
  Sph2SecondDerivatives second_;
};

}  // namespace bfsph::operators
