#include <gtest/gtest.h>

#include <vector>

#include "bfsph/error.hpp"
#include "scheme/boomeramg_preconditioner.hpp"
#include "scheme/ilu0_preconditioner.hpp"
#include "scheme/solve_ppe.hpp"

namespace bfsph::solver {
namespace {

// A 1-D Poisson matrix with one Dirichlet row: tridiagonal, so ILU(0) has no fill to drop and is
// the exact LU factorisation.
SparseMatrix poisson_1d(int n) {
  std::vector<Eigen::Triplet<double>> t;
  t.emplace_back(0, 0, 1.0);
  for (int i = 1; i < n; ++i) {
    t.emplace_back(i, i - 1, -1.0);
    t.emplace_back(i, i, i + 1 < n ? 2.0 : 1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// A 2-D five-point Poisson matrix on an m x m grid with a Dirichlet first row: ILU(0) drops fill.
SparseMatrix poisson_2d(int m) {
  std::vector<Eigen::Triplet<double>> t;
  const int n = m * m;
  for (int i = 0; i < n; ++i) {
    if (i < m) {
      t.emplace_back(i, i, 1.0);
      continue;
    }
    const int x = i % m;
    double diagonal = 0;
    for (int j : {i - m, i + m, x > 0 ? i - 1 : -1, x + 1 < m ? i + 1 : -1}) {
      if (j < 0 || j >= n) continue;
      t.emplace_back(i, j, -1.0);
      diagonal += 1;
    }
    t.emplace_back(i, i, diagonal);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

TEST(Ilu0Preconditioner, IsTheExactInverseOfATridiagonalMatrix) {
  const auto a = poisson_1d(50);
  Ilu0Preconditioner ilu;
  ilu.compute(a);
  ASSERT_EQ(ilu.info(), Eigen::Success);
  const Eigen::VectorXd x_true = Eigen::VectorXd::LinSpaced(50, 1.0, 3.0);
  const Eigen::VectorXd b = a * x_true;
  const Eigen::VectorXd x = ilu.solve(b);
  EXPECT_LT((x - x_true).norm() / x_true.norm(), 1e-12);
}

TEST(Ilu0Preconditioner, ReportsAZeroPivot) {
  SparseMatrix a(2, 2);
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1.0}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}};
  a.setFromTriplets(t.begin(), t.end());
  Ilu0Preconditioner ilu;
  ilu.compute(a);
  EXPECT_EQ(ilu.info(), Eigen::NumericalIssue);
}

// Every solver by name reaches the tolerance on the same 2-D problem, and ILU(0) needs fewer
// iterations than the diagonal preconditioner (it is the reason to have it).
TEST(PpeSolver, EverySolverSolvesTheTwoDimensionalPoissonProblem) {
  const auto a = poisson_2d(30);
  const Eigen::VectorXd x_true = Eigen::VectorXd::Random(a.rows());
  const Eigen::VectorXd b = a * x_true;
  int iterations_ilu0 = 0, iterations_diagonal = 0;
  for (const char* name :
       {"bicgstab_ilu0", "bicgstab_amg", "bicgstab_ilut", "bicgstab_diagonal", "umfpack"}) {
    PpeConfig config;
    config.solver = name;
    config.tolerance = 1e-10;
    PpeSolver solver(config);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
    const auto stats = solver.solve(a, b, x);
    EXPECT_LT((a * x - b).norm() / b.norm(), 1e-9) << name;
    EXPECT_LT((x - x_true).norm() / x_true.norm(), 1e-6) << name;
    if (std::string(name) == "bicgstab_ilu0") iterations_ilu0 = stats.iterations;
    if (std::string(name) == "bicgstab_diagonal") iterations_diagonal = stats.iterations;
  }
  EXPECT_LT(2 * iterations_ilu0, iterations_diagonal);
}

int iterations(const char* name, const SparseMatrix& a) {
  PpeConfig config;
  config.solver = name;
  config.tolerance = 1e-8;
  PpeSolver solver(config);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  return solver.solve(a, b, x).iterations;
}

// The reason for multigrid: on a grid 16 times larger ILU(0)'s iterations grow about fourfold
// (they scale with the grid's width), the V-cycle's hardly at all.
TEST(PpeSolver, MultigridIterationsDoNotGrowWithTheProblemSize) {
  const auto small = poisson_2d(25), large = poisson_2d(100);
  const int amg_small = iterations("bicgstab_amg", small);
  const int amg_large = iterations("bicgstab_amg", large);
  const int ilu_small = iterations("bicgstab_ilu0", small);
  const int ilu_large = iterations("bicgstab_ilu0", large);
  EXPECT_GT(ilu_large, 2 * ilu_small);
  EXPECT_LE(amg_large, amg_small + 3);
  EXPECT_LT(amg_large, ilu_large / 2);
}

TEST(BoomerAmgPreconditioner, BuildsAHierarchyAndReappliesToANewMatrix) {
  BoomerAmgPreconditioner amg;
  const auto a = poisson_2d(60);
  amg.compute(a);
  ASSERT_EQ(amg.info(), Eigen::Success);
  EXPECT_GT(amg.levels(), 2);
  // As a stationary iteration x ← x + M⁻¹(b − A x) the V-cycle converges: five cycles take the
  // residual down by more than three orders.
  const Eigen::VectorXd b = a * Eigen::VectorXd::Random(a.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  for (int cycle = 0; cycle < 5; ++cycle) x += amg.solve(Eigen::VectorXd(b - a * x));
  EXPECT_LT((a * x - b).norm(), 1e-3 * b.norm());
  // A second compute() on another size replaces the hierarchy (the PPE changes every step); in
  // 1-D the aggressive coarsening makes a cycle weaker (about 0.4 per cycle), hence 8.
  const auto c = poisson_1d(40);
  amg.compute(c);
  ASSERT_EQ(amg.info(), Eigen::Success);
  EXPECT_EQ(amg.rows(), 40);
  const Eigen::VectorXd d = c * Eigen::VectorXd::LinSpaced(40, 1.0, 2.0);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(40);
  for (int cycle = 0; cycle < 8; ++cycle) y += amg.solve(Eigen::VectorXd(d - c * y));
  EXPECT_LT((c * y - d).norm(), 1e-3 * d.norm());
}

// ppe.amg_reuse_steps: a hierarchy serves the next, slightly different matrices (each solve
// still meets the tolerance, by another path than a fresh one), and after
// rebuild_preconditioner() — what a checkpoint calls — the solve is bit for bit a fresh solver's,
// which is what lets a restart from that checkpoint follow the same path.
TEST(PpeSolver, AnAmgHierarchyServesSeveralStepsAndIsRebuiltOnRequest) {
  const auto base = poisson_2d(40);
  auto step_matrix = [&](int k) {
    SparseMatrix a = base;
    for (int i = 40; i < a.rows(); ++i) a.coeffRef(i, i) += 0.02 * k;
    return a;
  };
  PpeConfig config;
  config.solver = "bicgstab_amg";
  config.tolerance = 1e-10;
  config.amg_reuse_steps = 3;
  PpeSolver reusing(config);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(base.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(base.rows());
  for (int k = 0; k < 3; ++k) {
    const auto a = step_matrix(k);
    Eigen::VectorXd start = x;
    reusing.solve(a, b, x);
    EXPECT_LT((a * x - b).norm() / b.norm(), 1e-9) << "step " << k;
    if (k > 0) {  // a fresh hierarchy would have given other bits
      PpeSolver fresh(config);
      fresh.solve(a, b, start);
      EXPECT_NE((start - x).norm(), 0.0) << "step " << k;
    }
  }
  reusing.rebuild_preconditioner();
  const auto a = step_matrix(3);
  Eigen::VectorXd y = x;
  reusing.solve(a, b, x);
  PpeSolver fresh(config);
  fresh.solve(a, b, y);
  EXPECT_EQ((x - y).norm(), 0.0);
}

TEST(PpeSolver, StopsWithAClearErrorWhenTheIterationLimitIsTooLow) {
  const auto a = poisson_2d(30);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  PpeConfig config;
  config.solver = "bicgstab_diagonal";
  config.max_iterations = 2;
  PpeSolver solver(config);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  try {
    solver.solve(a, b, x);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

TEST(PpeSolver, RefusesAnUnknownSolverName) {
  PpeConfig config;
  config.solver = "gauss_seidel";
  EXPECT_THROW(PpeSolver{config}, InputError);
}

}  // namespace
}  // namespace bfsph::solver
