// The PPE matrix on a small lattice with walls: unit diagonals, fluid rows that annihilate
// constants, identity rows with the Dirichlet value on the surface, sorted columns and the
// neighbour pattern plus the diagonal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "operators/morris_laplacian.hpp"
#include "operators/neighbour_list.hpp"
#include "operators/sph2_geometry.hpp"
#include "operators/transformed_operators.hpp"
#include "scheme/assemble_ppe.hpp"
#include "scheme/wall_boundary.hpp"
#include "scheme_layout.hpp"

namespace bfsph::solver {
namespace {

struct Assembled {
  test::SchemeLayout s;
  operators::NeighbourList nl;
  operators::Sph2Geometry geometry;
  operators::TransformedOperators ops;
  WallExtrapolation walls;
  std::vector<std::int32_t> surface;
  std::vector<double> surface_q, divergence, density, reference;
  SparseMatrix a;
  Eigen::VectorXd rhs;
  double rho = 1000, alpha = 0.05, dt = 1e-3;

  Assembled(double slope, double compression)
      : s(test::make_scheme_layout(0.05, 12, 6, 12)), nl(operators::Kernel::from_spacing(0.05)) {
    const auto n = s.size();
    nl.build(s.xi, s.zeta);
    geometry.update(nl, s.volume);
    const std::vector<double> dh(n, slope), d2h(n, 0.5 * slope);
    ops.update(geometry, dh, d2h);
    wall_extrapolation(nl, s.kind, walls);
    surface.assign(n, 0);
    surface_q.assign(n, 0.0);
    divergence.assign(n, 0.0);
    density.assign(n, 1.0);
    reference.assign(n, 1.0);
    for (std::size_t a = 0; a < s.nx; ++a) {
      const auto i = s.fluid(a, s.nz - 1);
      surface[i] = 1;
      surface_q[i] = 1234.5 + static_cast<double>(a);
    }
    for (std::size_t i = 0; i < n; ++i) {
      divergence[i] = 0.01 * std::sin(7.0 * s.xi[i] + 3.0 * s.zeta[i]);
      if (s.kind[i] == 0 && i % 3 == 0) density[i] = 1 + compression;  // compressed
      if (s.kind[i] == 0 && i % 3 == 1) density[i] = 1 - compression;  // expanded
    }
    const PpeInputs in{s.kind, surface, surface_q, divergence, density, reference, rho, alpha, dt};
    assemble_ppe(nl, ops.laplacian_ij(), walls, in, a, rhs);
  }

  bool interior_fluid(std::size_t i) const { return s.kind[i] == 0 && !surface[i]; }
};

double coefficient(const SparseMatrix& a, Eigen::Index r, Eigen::Index c) {
  for (SparseMatrix::InnerIterator it(a, r); it; ++it)
    if (it.col() == c) return it.value();
  return 0.0;
}

class AssemblePpe : public ::testing::TestWithParam<double> {};

TEST_P(AssemblePpe, PatternIsTheNeighbourListPlusTheDiagonal) {
  const Assembled p(GetParam(), 0.0);
  const auto n = static_cast<Eigen::Index>(p.s.size());
  ASSERT_EQ(p.a.rows(), n);
  ASSERT_EQ(p.a.cols(), n);
  ASSERT_EQ(p.rhs.size(), n);
  EXPECT_TRUE(p.a.isCompressed());
  EXPECT_EQ(static_cast<std::size_t>(p.a.nonZeros()), p.nl.pair_count() + p.s.size());
  const auto nb = p.nl.neighbours();
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto i = static_cast<std::size_t>(r);
    std::vector<int> expected(nb.begin() + static_cast<std::ptrdiff_t>(p.nl.begin(i)),
                              nb.begin() + static_cast<std::ptrdiff_t>(p.nl.end(i)));
    expected.push_back(static_cast<int>(r));
    std::sort(expected.begin(), expected.end());
    std::vector<int> cols;
    for (SparseMatrix::InnerIterator it(p.a, r); it; ++it)
      cols.push_back(static_cast<int>(it.col()));
    EXPECT_EQ(cols, expected) << "row " << r;  // sorted, no duplicates, neighbours + diagonal
    EXPECT_TRUE(std::is_sorted(cols.begin(), cols.end())) << "row " << r;
    EXPECT_TRUE(std::adjacent_find(cols.begin(), cols.end()) == cols.end()) << "row " << r;
  }
}

TEST(AssemblePpeStorage, ReassemblyWithAFewMoreEntriesKeepsTheMatrixStorage) {
  // As the pair buffers: a pair count creeping up must not reallocate the matrix every step.
  Assembled p(0.0, 0.0);
  const double* values = p.a.valuePtr();
  const auto allocated = p.a.data().allocatedSize();
  EXPECT_GE(allocated, p.a.nonZeros() + p.a.nonZeros() / 8);
  for (auto& z : p.s.zeta) z *= 0.98;  // more pairs, within the headroom
  p.nl.build(p.s.xi, p.s.zeta);
  p.geometry.update(p.nl, p.s.volume);
  const std::vector<double> zero(p.s.size(), 0.0);
  p.ops.update(p.geometry, zero, zero);
  wall_extrapolation(p.nl, p.s.kind, p.walls);
  const PpeInputs in{p.s.kind,    p.surface, p.surface_q, p.divergence, p.density,
                     p.reference, p.rho,     p.alpha,     p.dt};
  assemble_ppe(p.nl, p.ops.laplacian_ij(), p.walls, in, p.a, p.rhs);
  EXPECT_GT(static_cast<std::size_t>(p.a.nonZeros()), static_cast<std::size_t>(allocated) * 8 / 9);
  EXPECT_EQ(static_cast<std::size_t>(p.a.nonZeros()), p.nl.pair_count() + p.s.size());
  EXPECT_EQ(p.a.valuePtr(), values);
}

TEST_P(AssemblePpe, EveryRowHasAUnitDiagonal) {
  const Assembled p(GetParam(), 0.0);
  for (Eigen::Index r = 0; r < p.a.rows(); ++r)
    EXPECT_NEAR(coefficient(p.a, r, r), 1.0, 1e-14) << "row " << r;
}

TEST_P(AssemblePpe, FluidRowsAnnihilateConstants) {
  const Assembled p(GetParam(), 0.0);
  std::size_t rows = 0;
  for (Eigen::Index r = 0; r < p.a.rows(); ++r) {
    if (!p.interior_fluid(static_cast<std::size_t>(r))) continue;
    ++rows;
    double sum = 0, largest = 0;
    for (SparseMatrix::InnerIterator it(p.a, r); it; ++it) {
      sum += it.value();
      largest = std::max(largest, std::abs(it.value()));
    }
    EXPECT_NEAR(sum, 0.0, 1e-12 * largest) << "row " << r;
  }
  EXPECT_EQ(rows, p.s.nx * (p.s.nz - 1));
}

TEST_P(AssemblePpe, FluidRowsScaleTheLaplacianAndItsSource) {
  const Assembled p(GetParam(), 0.0);
  const auto lap = p.ops.laplacian_ij();
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    if (!p.interior_fluid(i)) continue;
    double diagonal = 0;
    for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k) diagonal -= lap[k];
    ASSERT_NE(diagonal, 0.0);
    const auto r = static_cast<Eigen::Index>(i);
    for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k)
      EXPECT_NEAR(coefficient(p.a, r, p.nl.neighbours()[k]), lap[k] / diagonal,
                  1e-13 * std::abs(lap[k] / diagonal) + 1e-300)
          << i;
    EXPECT_NEAR(p.rhs[r], p.rho / p.dt * p.divergence[i] / diagonal,
                1e-12 * std::abs(p.rho / p.dt * p.divergence[i] / diagonal))
        << i;
  }
}

TEST_P(AssemblePpe, SurfaceRowsAreIdentityWithTheDirichletValue) {
  const Assembled p(GetParam(), 0.0);
  std::size_t rows = 0;
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    if (p.s.kind[i] != 0 || !p.surface[i]) continue;
    ++rows;
    const auto r = static_cast<Eigen::Index>(i);
    for (SparseMatrix::InnerIterator it(p.a, r); it; ++it)
      EXPECT_EQ(it.value(), it.col() == r ? 1.0 : 0.0) << "row " << r << " col " << it.col();
    EXPECT_EQ(p.rhs[r], p.surface_q[i]);
  }
  EXPECT_EQ(rows, p.s.nx);
}

TEST_P(AssemblePpe, WallRowsExtrapolateFromTheFluid) {
  const Assembled p(GetParam(), 0.0);
  std::size_t extrapolated = 0, isolated = 0;
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    if (p.s.kind[i] == 0) continue;
    const auto r = static_cast<Eigen::Index>(i);
    EXPECT_EQ(p.rhs[r], 0.0) << i;
    double sum = 0;
    for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k) {
      const double c = coefficient(p.a, r, p.nl.neighbours()[k]);
      EXPECT_EQ(c, -p.walls.weight_ij(i, k)) << i;
      sum += c;
    }
    if (p.walls.has_fluid[i]) {
      EXPECT_NEAR(sum, -1.0, 1e-14) << i;  // q_w − Σ w q_f: a constant q passes through
      ++extrapolated;
    } else {
      EXPECT_EQ(sum, 0.0) << i;  // q = 0
      ++isolated;
    }
  }
  EXPECT_GT(extrapolated, 0u);
  EXPECT_GT(isolated, 0u);
}

TEST_P(AssemblePpe, OnlyCompressionIsRelaxed) {
  const double compression = 0.02;
  const Assembled p(GetParam(), compression), q(GetParam(), 0.0);
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    if (!p.interior_fluid(i)) continue;
    const auto r = static_cast<Eigen::Index>(i);
    double diagonal = 0;
    for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k) diagonal -= p.ops.laplacian_ij()[k];
    const double relax =
        p.density[i] > p.reference[i]
            ? p.alpha * p.rho * (1 - p.density[i] / p.reference[i]) / (p.dt * p.dt) / diagonal
            : 0.0;
    EXPECT_NEAR(p.rhs[r] - q.rhs[r], relax, 1e-9 * std::abs(q.rhs[r]) + 1e-12 * std::abs(relax))
        << i << " density " << p.density[i];
  }
}

INSTANTIATE_TEST_SUITE_P(Beds, AssemblePpe, ::testing::Values(0.0, 0.3),
                         [](const auto& info) { return info.param == 0 ? "flat" : "sloping"; });

}  // namespace
}  // namespace bfsph::solver

namespace bfsph::solver {
namespace {

// A row whose stencil is not a Laplacian (here: one interior row's weights negated, so its
// diagonal is positive) takes the Morris weights when volumes are given, and only that row.
TEST(AssemblePpeFallback, NonEllipticRowTakesTheMorrisWeights) {
  const Assembled p(0.2, 0.0);
  const auto i = p.s.fluid(5, 2);
  std::vector<double> lap(p.ops.laplacian_ij().begin(), p.ops.laplacian_ij().end());
  for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k) lap[k] = -lap[k];
  const PpeInputs plain{p.s.kind,    p.surface, p.surface_q, p.divergence, p.density,
                        p.reference, p.rho,     p.alpha,     p.dt};
  PpeInputs with_volume = plain;
  with_volume.volume = p.s.volume;
  SparseMatrix a;
  Eigen::VectorXd rhs;
  EXPECT_EQ(assemble_ppe(p.nl, lap, p.walls, plain, a, rhs), 0u);
  EXPECT_EQ(assemble_ppe(p.nl, p.ops.laplacian_ij(), p.walls, with_volume, a, rhs), 0u);
  ASSERT_EQ(assemble_ppe(p.nl, lap, p.walls, with_volume, a, rhs), 1u);
  double diagonal = 0;
  std::vector<double> morris;
  for (std::size_t k = p.nl.begin(i); k < p.nl.end(i); ++k) {
    morris.push_back(operators::morris_weight_ij(p.s.volume[p.nl.neighbours()[k]], p.nl.xi_ij(i, k),
                                                 p.nl.zeta_ij(i, k), p.nl.distance_ij(i, k),
                                                 p.nl.dw_xi_ij()[k], p.nl.dw_zeta_ij()[k]));
    EXPECT_GT(morris.back(), 0.0);
    diagonal -= morris.back();
  }
  const auto r = static_cast<Eigen::Index>(i);
  for (std::size_t k = p.nl.begin(i), m = 0; k < p.nl.end(i); ++k, ++m)
    EXPECT_NEAR(coefficient(a, r, p.nl.neighbours()[k]), morris[m] / diagonal, 1e-14) << k;
  EXPECT_NEAR(coefficient(a, r, r), 1.0, 1e-14);
  EXPECT_NEAR(rhs[r], p.rho / p.dt * p.divergence[i] / diagonal,
              1e-12 * std::abs(p.rho / p.dt * p.divergence[i] / diagonal));
}

// Rows are sorted by column whatever order the neighbours come in, and every value stays with its
// column: a disordered cloud (the rows of a mixed flow) with a clump whose rows are longer than
// the branch-free sort takes (256), and weights that name their pair.
TEST(AssemblePpeSort, EveryValueFollowsItsColumnOnADisorderedCloud) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> xi, zeta;
  for (int k = 0; k < 600; ++k) {
    xi.push_back(unit(rng));
    zeta.push_back(unit(rng));
  }
  for (int k = 0; k < 300; ++k) {  // every one a neighbour of the 299 others
    xi.push_back(0.5 + 0.01 * unit(rng));
    zeta.push_back(0.5 + 0.01 * unit(rng));
  }
  std::vector<std::size_t> order(xi.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<double> x(xi.size()), z(xi.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    x[k] = xi[order[k]];
    z[k] = zeta[order[k]];
  }
  const auto n = x.size();
  operators::NeighbourList nl(operators::Kernel::from_spacing(0.05));
  nl.build(x, z);
  const std::vector<std::int32_t> kind(n, 0), surface(n, 0);
  WallExtrapolation walls;
  wall_extrapolation(nl, kind, walls);
  const auto weight = [](std::size_t i, std::int32_t j) {
    return 1.0 + 1e-3 * static_cast<double>(j) + 1e-6 * static_cast<double>(i);
  };
  std::vector<double> lap(nl.pair_count());
  std::size_t long_rows = 0, short_rows = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) lap[k] = weight(i, nl.neighbours()[k]);
    (nl.end(i) - nl.begin(i) + 1 > 256 ? long_rows : short_rows) += 1;
  }
  ASSERT_GE(long_rows, 1u);
  ASSERT_GE(short_rows, 1u);
  const std::vector<double> zero(n, 0.0), one(n, 1.0);
  const PpeInputs in{kind, surface, zero, zero, one, one, 1000.0, 0.0, 1e-3};
  SparseMatrix a;
  Eigen::VectorXd rhs;
  assemble_ppe(nl, lap, walls, in, a, rhs);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    double diagonal = 0;
    std::vector<int> expected{static_cast<int>(i)};
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      diagonal -= lap[k];
      expected.push_back(nl.neighbours()[k]);
    }
    std::sort(expected.begin(), expected.end());
    std::vector<int> cols;
    for (SparseMatrix::InnerIterator it(a, r); it; ++it) {
      cols.push_back(static_cast<int>(it.col()));
      const double want =
          it.col() == r ? 1.0 : weight(i, static_cast<std::int32_t>(it.col())) / diagonal;
      ASSERT_NEAR(it.value(), want, 1e-15 * std::abs(want))
          << "row " << i << " column " << it.col();
    }
    ASSERT_EQ(cols, expected) << "row " << i;
  }
}

}  // namespace
}  // namespace bfsph::solver
