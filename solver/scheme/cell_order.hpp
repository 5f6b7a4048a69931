// π: fluid particles sorted by (⌊(ξ − ξ0)/Δx⌋, ζ), lattice columns along ξ, each bottom to top.
// Index sort of particles by cell for memory locality (Ihmsen et al., CGF 30(1), 2011, §4).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace bfsph::solver {

// The seeding's own order, which a cloud the flow has mixed gets back: a particle's neighbours are
// then a few columns away in memory (a randomly ordered cloud of 2.5·10⁵ fluid particles takes 3.1
// times as long per step as the same cloud in seeding order; docs/decisions.md). Used every
// particles.reorder_interval steps.
class CellOrder {
 public:
  // order()[k] is the index whose particle moves to slot k. Only fluid particles move, and only
  // among the fluid slots: walls and dummies keep their indices, which the wall classification
  // and the wall rows are built on. Columns [ξ0 + kΔx, ξ0 + (k+1)Δx) hold one lattice column each;
  // within one, particles go by ζ (ties by index), so the order the fluid ends up in depends only
  // on the positions, not on the order it came in. Buffers are kept between calls.
  void compute(std::span<const std::int32_t> kind, std::span<const double> xi,
               std::span<const double> zeta, double xi0, double dx);
  std::span<const std::size_t> order() const { return order_; }
  // Fluid particles whose slot changes (0 for a sorted cloud, nearly all for a random one).
  std::size_t moved() const { return moved_; }
  std::size_t fluid() const { return fluid_.size(); }

 private:
  std::vector<std::size_t> order_, fluid_, sorted_;
  std::vector<std::int64_t> column_;
  std::size_t moved_ = 0;
};

// field_k ← field_order[k], through a scratch buffer of the same type (kept between calls).
template <class T>
void apply_order(std::span<const std::size_t> order, std::vector<T>& field,
                 std::vector<T>& scratch) {
  scratch.resize(field.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = field[order[k]];
  field.swap(scratch);
}

}  // namespace bfsph::solver
