#include <gtest/gtest.h>

#include <cmath>

#include "bed_smoothing.hpp"
#include "bfsph/case_config.hpp"
#include "bfsph/error.hpp"
#include "seeding.hpp"
#include "temp_dir.hpp"
#include "water_regions.hpp"

namespace bfsph {
namespace {

struct Sill {
  CaseConfig config;
  CubicSpline bed;
};

// A 0.3 m sill over [1, 3] in a 4 m flume, smoothed, with the given water.
Sill sill_case(const std::string& fluid, double dx) {
  testing::TempDir dir;
  dir.write("bed.csv", "0,0\n1,0\n2,0.3\n3,0\n4,0\n");
  auto file = dir.write("case.toml",
                        "[geometry]\nbottom = \"bed.csv\"\nx_min = 0.0\nx_max = 4.0\n"
                        "smoothing_length = 0.2\n[particles]\ndx = " +
                            std::to_string(dx) + "\n" + fluid);
  Sill s{read_case(file), {}};
  BedProfile p;
  p.x = {0, 1, 2, 3, 4};
  p.z = {0, 0, 0.3, 0, 0};
  p.origin.assign(5, "t");
  s.bed = fit_bed(p, 0.2, -0.5, 4.5, 0.005);
  return s;
}

TEST(WaterRegions, LevelOverASillFillsBelowTheLevelAndAboveTheBed) {
  const auto s = sill_case("[[fluid]]\ntype = \"level\"\nlevel = 0.2\nx0 = 0.0\nx1 = 4.0\n", 0.02);
  const auto water = build_water_regions(s.config, s.bed, 0.005);
  // Exact area: 0.2 * 4 minus the bed below the level (integrated numerically here).
  double expected = 0;
  for (double x = 0.0005; x < 4; x += 0.001)
    expected += std::max(0.0, 0.2 - s.bed.value(x)) * 0.001;
  EXPECT_NEAR(water.area, expected, 1e-4);
  EXPECT_GE(water.rings.size(), 2u);  // the sill crest splits the water in two
  const auto seeded = seed_particles(water, s.bed, {0, 4, 0.02, 3, 0});
  const auto& pa = seeded.particles;
  const double dx = 0.02;
  const auto n_fluid = static_cast<double>(pa.count(ParticleKind::fluid));
  EXPECT_NEAR(n_fluid, water.area / (dx * dx), 4.0 / dx);  // within one lattice row
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] != 0) continue;
    const double y = pa.zeta[i] + s.bed.value(pa.xi[i]);
    EXPECT_GT(pa.zeta[i], 0.0);
    EXPECT_LT(y, 0.2 + 1e-12);
    EXPECT_GT(y, s.bed.value(pa.xi[i]));
  }
}

TEST(Seeding, ALidClipsTheWaterAndAddsLayersAboveTheTopLikeTheBed) {
  // Water up to 0.5 m under a lid at ζ = 0.3 m: the fluid stops at the lid, which gets as many
  // layers (wall first, then dummy) as the bed, across the side walls' tops as well.
  const auto s = sill_case("[[fluid]]\ntype = \"level\"\nlevel = 0.5\nx0 = 0.0\nx1 = 4.0\n", 0.02);
  const auto water = build_water_regions(s.config, s.bed, 0.005);
  const int layers = 3;
  Lattice lattice{0, 4, 0.02, layers, 0.3, true, true};
  const auto seeded = seed_particles(water, s.bed, lattice);
  lattice.lid = false;
  const auto open = seed_particles(water, s.bed, lattice);
  const auto& pa = seeded.particles;
  std::size_t above = 0, above_wall = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.kind[i] == 0) {
      EXPECT_LT(pa.zeta[i], 0.3) << i;
    }
    if (pa.kind[i] != 0 && pa.zeta[i] > 0.3) {
      ++above;
      above_wall += pa.kind[i] == 1;
      EXPECT_GE(pa.xi[i], -layers * 0.02);
      EXPECT_LE(pa.xi[i], 4 + layers * 0.02);
    }
  }
  const std::size_t columns = 200;
  EXPECT_EQ(above, (columns + 2 * layers) * layers);
  EXPECT_EQ(above_wall, columns);
  // Without the lid the water keeps its level (more fluid) and nothing sits above ζ = 0.3 but it.
  EXPECT_GT(open.particles.count(ParticleKind::fluid), pa.count(ParticleKind::fluid));
}

TEST(Seeding, ParticleCountMatchesAreaWithinOneRowAcrossSpacings) {
  for (double dx : {0.05, 0.025, 0.0125}) {
    const auto s = sill_case("[[fluid]]\ntype = \"level\"\nlevel = 0.5\nx0 = 0.0\nx1 = 3.5\n", dx);
    const auto water = build_water_regions(s.config, s.bed, dx / 4);
    const auto seeded = seed_particles(water, s.bed, {0, 4, dx, 3, 0});
    const auto n = static_cast<double>(seeded.particles.count(ParticleKind::fluid));
    EXPECT_NEAR(n, water.area / (dx * dx), 3.5 / dx) << dx;
  }
}

TEST(Seeding, WallLayersFillTheSupport) {
  const auto s = sill_case("[[fluid]]\ntype = \"level\"\nlevel = 0.5\nx0 = 0.0\nx1 = 1.0\n", 0.05);
  const auto water = build_water_regions(s.config, s.bed, 0.01);
  const auto seeded = seed_particles(water, s.bed, {0, 4, 0.05, 3, 0});
  const auto& pa = seeded.particles;
  double lowest = 0, leftmost = 1e9, rightmost = -1e9;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    lowest = std::min(lowest, pa.zeta[i]);
    leftmost = std::min(leftmost, pa.xi[i]);
    rightmost = std::max(rightmost, pa.xi[i]);
  }
  EXPECT_NEAR(lowest, -2.5 * 0.05, 1e-12);
  EXPECT_NEAR(leftmost, -2.5 * 0.05, 1e-12);
  EXPECT_NEAR(rightmost, 4 + 2.5 * 0.05, 1e-12);
  EXPECT_NEAR(seeded.height, 1.0, 1e-12);  // twice the deepest water
  // One wall layer under the fluid domain (80 columns) and on each side wall (20 rows each).
  EXPECT_EQ(pa.count(ParticleKind::wall), 80u + 2 * 20u);
}

TEST(WaterRegions, PolygonIsClippedByTheBed) {
  const auto s = sill_case(
      "[[fluid]]\ntype = \"polygon\"\npoints = [[1.5, -1.0], [2.5, -1.0], [2.5, 0.4], [1.5, "
      "0.4]]\n",
      0.02);
  const auto water = build_water_regions(s.config, s.bed, 0.005);
  double expected = 0;
  for (double x = 1.5005; x < 2.5; x += 0.001) expected += (0.4 - s.bed.value(x)) * 0.001;
  EXPECT_NEAR(water.area, expected, 1e-4);
}

TEST(WaterRegions, OverlappingRegionsAreNotSeededTwice) {
  const auto s = sill_case(
      "[[fluid]]\ntype = \"level\"\nlevel = 0.5\nx0 = 0.0\nx1 = 0.75\n"
      "[[fluid]]\ntype = \"level\"\nlevel = 0.5\nx0 = 0.25\nx1 = 0.75\n",
      0.05);
  const auto water = build_water_regions(s.config, s.bed, 0.01);
  EXPECT_NEAR(water.area, 0.375, 1e-9);
  const auto seeded = seed_particles(water, s.bed, {0, 4, 0.05, 3, 0});
  EXPECT_EQ(seeded.particles.count(ParticleKind::fluid), 150u);
}

TEST(WaterRegions, RegionBelowTheBedIsAnError) {
  const auto s = sill_case("[[fluid]]\ntype = \"level\"\nlevel = -0.1\nx0 = 0.0\nx1 = 1.0\n", 0.05);
  try {
    build_water_regions(s.config, s.bed, 0.01);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fluid[0]: the water region is empty"), std::string::npos)
        << e.what();
  }
}

TEST(WaterRegions, SelfIntersectingPolygonIsAnError) {
  const auto s = sill_case(
      "[[fluid]]\ntype = \"polygon\"\npoints = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]\n",
      0.05);
  EXPECT_THROW(build_water_regions(s.config, s.bed, 0.01), InputError);
}

}  // namespace
}  // namespace bfsph
