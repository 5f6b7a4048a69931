// Sizing of the per-pair and per-particle buffers that a step rewrites in full (neighbour lists,
// operator weights): what to do when a step needs more than the last one.
#pragma once

#include <cstddef>
#include <vector>

namespace bfsph::operators {

// Makes v hold n elements the caller will overwrite. Within the capacity this is v.resize(n).
// Past it the old contents are dropped, not copied, and 1/8 headroom is reserved: the pair count
// creeps up over the first steps, and std::vector's growth (an exact first allocation, then
// doubling) copied every pair on the second step, holding two copies at the peak; at 10⁶
// particles that step's neighbour build took 1.9 s instead of 0.35 s. Returns true if it
// allocated.
template <class T>
bool resize_for_overwrite(std::vector<T>& v, std::size_t n) {
  if (n <= v.capacity()) {
    v.resize(n);
    return false;
  }
  std::vector<T>().swap(v);
  v.reserve(n + n / 8);
  v.resize(n);
  return true;
}

}  // namespace bfsph::operators
