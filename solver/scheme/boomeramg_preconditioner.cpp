#include "scheme/boomeramg_preconditioner.hpp"

// The C API only: the C++ bindings OpenMPI's mpi.h would pull in need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>

namespace bfsph::solver {

namespace {

double* local_data(void* ij_vector) {
  HYPRE_ParVector par = nullptr;
  HYPRE_IJVectorGetObject(static_cast<HYPRE_IJVector>(ij_vector), reinterpret_cast<void**>(&par));
  return hypre_VectorData(hypre_ParVectorLocalVector(par));
}

void* new_vector(int n) {
  HYPRE_IJVector v = nullptr;
  HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &v);
  HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(v);
  HYPRE_IJVectorAssemble(v);
  return v;
}

// Open MPI's session directory of this process, when we chose it (removed at exit).
std::string session_base;

// Isolated singletons all name their session directory jf.0 under one base
// (/tmp/ompi.<host>.<uid>): a run that finishes removes it while another, starting, creates its own
// inside it, and that one's MPI_Init fails (seen once in ctest -j2 with a batch running). A base of
// its own per process keeps them apart.
void use_own_session_directory() {
  if (std::getenv("OMPI_MCA_orte_tmpdir_base")) return;
  const char* tmp = std::getenv("TMPDIR");
  std::string name = std::string(tmp && *tmp ? tmp : "/tmp") + "/bfsph-mpi-XXXXXX";
  if (!::mkdtemp(name.data())) return;  // Open MPI's default then, as before
  session_base = name;
  setenv("OMPI_MCA_orte_tmpdir_base", session_base.c_str(), 1);
}

}  // namespace

// Runs with another solver never pay the start-up (about 0.5 s for a singleton rank here).
void start_multigrid_runtime() {
  static const bool started = [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      // One rank, no mpirun: without these Open MPI forks a helper daemon and keeps its state in
      // shared-memory files, which fail under a file-size limit or a full /dev/shm before the run
      // has started. A user's own settings win (overwrite = 0).
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      setenv("PMIX_MCA_gds", "hash", 0);
      use_own_session_directory();
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      std::atexit([] {
        HYPRE_Finalize();
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
        std::error_code ec;
        if (!session_base.empty()) std::filesystem::remove_all(session_base, ec);
      });
    }
    HYPRE_Init();
    return true;
  }();
  (void)started;
}

BoomerAmgPreconditioner::~BoomerAmgPreconditioner() {
  release();
}

void BoomerAmgPreconditioner::release_hierarchy() {
  if (amg_) HYPRE_BoomerAMGDestroy(static_cast<HYPRE_Solver>(amg_));
  if (matrix_) HYPRE_IJMatrixDestroy(static_cast<HYPRE_IJMatrix>(matrix_));
  amg_ = matrix_ = nullptr;
}

void BoomerAmgPreconditioner::release() {
  release_hierarchy();
  if (rhs_) HYPRE_IJVectorDestroy(static_cast<HYPRE_IJVector>(rhs_));
  if (solution_) HYPRE_IJVectorDestroy(static_cast<HYPRE_IJVector>(solution_));
  rhs_ = solution_ = nullptr;
}

BoomerAmgPreconditioner& BoomerAmgPreconditioner::setup(int n, const int* outer, const int* inner,
                                                        const double* values) {
  start_multigrid_runtime();
  release_hierarchy();
  if (n != n_ || !rhs_) {
    release();
    rhs_ = new_vector(n);
    solution_ = new_vector(n);
    row_index_.resize(static_cast<std::size_t>(n));
    std::iota(row_index_.begin(), row_index_.end(), 0);
    row_sizes_.resize(static_cast<std::size_t>(n));
  }
  n_ = n;
  info_ = Eigen::NumericalIssue;
  for (int i = 0; i < n; ++i) row_sizes_[static_cast<std::size_t>(i)] = outer[i + 1] - outer[i];

  HYPRE_IJMatrix ij = nullptr;
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ij);
  matrix_ = ij;
  HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
  // Sizing the rows up front avoids hypre's regrowth.
  HYPRE_IJMatrixSetRowSizes(ij, row_sizes_.data());
  HYPRE_IJMatrixInitialize(ij);
  HYPRE_IJMatrixSetValues(ij, n, row_sizes_.data(), row_index_.data(), inner, values);
  if (HYPRE_IJMatrixAssemble(ij) != 0) return *this;
  HYPRE_ParCSRMatrix a = nullptr;
  HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&a));

  HYPRE_Solver amg = nullptr;
  HYPRE_BoomerAMGCreate(&amg);
  amg_ = amg;
  HYPRE_BoomerAMGSetPrintLevel(amg, 0);
  HYPRE_BoomerAMGSetMaxIter(amg, 1);  // one V-cycle per application: a preconditioner
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
  HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
  HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
  HYPRE_BoomerAMGSetRelaxType(amg, 3);  // hybrid Gauss–Seidel, forward
  HYPRE_ParVector b = nullptr, x = nullptr;
  HYPRE_IJVectorGetObject(static_cast<HYPRE_IJVector>(rhs_), reinterpret_cast<void**>(&b));
  HYPRE_IJVectorGetObject(static_cast<HYPRE_IJVector>(solution_), reinterpret_cast<void**>(&x));
  if (HYPRE_BoomerAMGSetup(amg, a, b, x) != 0) {
    HYPRE_ClearAllErrors();
    return *this;
  }
  info_ = Eigen::Success;
  return *this;
}

void BoomerAmgPreconditioner::apply(const double* b, double* x) const {
  double* hb = local_data(rhs_);
  double* hx = local_data(solution_);
  std::copy(b, b + n_, hb);
  std::fill(hx, hx + n_, 0.0);
  HYPRE_ParCSRMatrix a = nullptr;
  HYPRE_IJMatrixGetObject(static_cast<HYPRE_IJMatrix>(matrix_), reinterpret_cast<void**>(&a));
  HYPRE_ParVector pb = nullptr, px = nullptr;
  HYPRE_IJVectorGetObject(static_cast<HYPRE_IJVector>(rhs_), reinterpret_cast<void**>(&pb));
  HYPRE_IJVectorGetObject(static_cast<HYPRE_IJVector>(solution_), reinterpret_cast<void**>(&px));
  HYPRE_BoomerAMGSolve(static_cast<HYPRE_Solver>(amg_), a, pb, px);
  HYPRE_ClearAllErrors();  // "did not reach the tolerance" after its one cycle is the intent
  std::copy(hx, hx + n_, x);
}

int BoomerAmgPreconditioner::levels() const {
  if (!amg_) return 0;
  // hypre 2.26 has no public accessor for it.
  return hypre_ParAMGDataNumLevels(static_cast<hypre_ParAMGData*>(amg_));
}

}  // namespace bfsph::solver
