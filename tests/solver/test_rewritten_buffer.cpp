// resize_for_overwrite: growth past the capacity reserves headroom and drops the contents;
// anything within the capacity (a creeping or a shrinking count) allocates nothing.
#include <gtest/gtest.h>

#include <vector>

#include "operators/rewritten_buffer.hpp"

namespace bfsph::operators {
namespace {

TEST(ResizeForOverwrite, GrowsWithHeadroomAndThenReuses) {
  std::vector<double> v;
  EXPECT_TRUE(resize_for_overwrite(v, 800));
  EXPECT_EQ(v.size(), 800u);
  EXPECT_GE(v.capacity(), 900u);  // 800 + 800 / 8
  const double* data = v.data();
  // A pair count that creeps up by less than the headroom, or falls, keeps the buffer.
  for (std::size_t n : {850u, 899u, 10u, 900u}) {
    EXPECT_FALSE(resize_for_overwrite(v, n)) << n;
    EXPECT_EQ(v.size(), n);
    EXPECT_EQ(v.data(), data);
  }
  EXPECT_TRUE(resize_for_overwrite(v, 2000));
  EXPECT_EQ(v.size(), 2000u);
  EXPECT_GE(v.capacity(), 2250u);
}

}  // namespace
}  // namespace bfsph::operators
