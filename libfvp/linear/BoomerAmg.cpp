#include "libfvp/linear/BoomerAmg.hpp"

#include "libcore/error/Error.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_ls.h> // the hierarchy's levels and operators (levels(), complexity)
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <numeric>
#include <type_traits>
#include <utility>

// LeakSanitizer builds (./Alltest --sanitize): see LeakCheckOff below.
#if defined(__SANITIZE_ADDRESS__)
#define OPENFVP_LEAK_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer)
#define OPENFVP_LEAK_SANITIZER 1
#endif
#endif
#ifdef OPENFVP_LEAK_SANITIZER
#include <sanitizer/lsan_interface.h>
#endif

namespace fvp::linearSolvers {

namespace {

// -- MPI and hypre, once per process
// ----------------------------------------------------------------
//
// Debian's hypre is built against MPI, which must be initialised before the first hypre call
// and finalised (once, after the last) before exit. The first solver initialises both; the
// handler registered with std::atexit finalises them when no solver is alive any more, or
// else the last solver destroyed after it does (a solver held by a static object outlives the
// handler). Plain globals (constant-initialised, nothing to destroy) so that they are valid
// during static destruction.
std::mutex runtimeMutex;
bool runtimeStarted = false;   ///< MPI (if needed) and HYPRE_Init done
bool runtimeFinalised = false; ///< HYPRE_Finalize (and our MPI_Finalize) done
bool runtimeAtExit = false;    ///< the atexit handler has run
bool ownMpi = false;           ///< MPI was initialised here (and is finalised here)
long liveSolvers = 0;

/// OpenMPI 4.1 drops some of what MPI_Init and MPI_Finalize allocate (~120 kB in ~3000 blocks),
/// much of it in the components it loads and unloads again (dlclose): LeakSanitizer shows those
/// frames as "<unknown module>", which no suppression file can match. Not our leaks: in a
/// sanitizer build what this thread allocates inside this scope is not reported.
class LeakCheckOff {
public:
#ifdef OPENFVP_LEAK_SANITIZER
    LeakCheckOff() {
        __lsan_disable();
    }
    ~LeakCheckOff() {
        __lsan_enable();
    }
#else
    LeakCheckOff() = default;
#endif
    LeakCheckOff(const LeakCheckOff&) = delete;
    LeakCheckOff& operator=(const LeakCheckOff&) = delete;
};

void finaliseRuntime() { // with runtimeMutex held
    if (!runtimeStarted || runtimeFinalised)
        return;
    runtimeFinalised = true;
    [[maybe_unused]] const LeakCheckOff off;
    HYPRE_Finalize();
#ifndef HYPRE_SEQUENTIAL
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (ownMpi && !finalised)
        MPI_Finalize();
#endif
}

extern "C" void finaliseRuntimeAtExit() {
    const std::lock_guard<std::mutex> lock(runtimeMutex);
    runtimeAtExit = true;
    if (liveSolvers == 0)
        finaliseRuntime();
}

void acquireRuntime(const std::string& solver) {
    const std::lock_guard<std::mutex> lock(runtimeMutex);
    FVP_CHECK(!runtimeFinalised,
              InternalError(fmt::format("linear solver '{}' created after hypre and MPI were "
                                        "finalised at exit",
                                        solver),
                            "fvpLinearSolver", "create the solvers before the program exits"));
    if (!runtimeStarted) {
#ifndef HYPRE_SEQUENTIAL
        int initialised = 0, finalised = 0;
        MPI_Initialized(&initialised);
        MPI_Finalized(&finalised);
        FVP_CHECK(!finalised,
                  InternalError(fmt::format("linear solver '{}' needs MPI, which the program "
                                            "has already finalised",
                                            solver),
                                "fvpLinearSolver",
                                "create the boomerAMG solvers before MPI_Finalize"));
        if (!initialised) {
            // Singleton MPI: one rank, no mpirun. SERIALIZED: the solvers may be called from
            // any thread, one at a time (the FVP step is sequential around its OpenMP loops).
            int provided = 0;
            [[maybe_unused]] const LeakCheckOff off;
            FVP_CHECK(
                MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) == MPI_SUCCESS,
                InternalError("MPI_Init_thread failed", fmt::format("linear solver '{}'", solver),
                              "hypre needs MPI (OpenMPI on Debian); run `ompi_info` to "
                              "check the installation, or use another pressure solver"));
            ownMpi = true;
        }
#endif
        FVP_CHECK(HYPRE_Init() == 0,
                  InternalError("HYPRE_Init failed", fmt::format("linear solver '{}'", solver)));
        runtimeStarted = true;
        std::atexit(&finaliseRuntimeAtExit);
    }
    ++liveSolvers;
}

void releaseRuntime() {
    const std::lock_guard<std::mutex> lock(runtimeMutex);
    if (--liveSolvers == 0 && runtimeAtExit)
        finaliseRuntime();
}

// -- parameters
// ---------------------------------------------------------------------------------

// Coarsening: hypre's coarsen_type.
constexpr std::array<std::pair<const char*, int>, 3> coarseningTypes{
    {{"hmis", 10}, {"pmis", 8}, {"falgout", 6}}};

// Interpolation: hypre's interp_type (each truncated to hypre's default of 4 entries per row).
constexpr std::array<std::pair<const char*, int>, 4> interpolationTypes{
    {{"direct", 3}, {"classical", 0}, {"extendedI", 6}, {"standard", 8}}};

// Smoothers: hypre's relax_type on the down and up cycle (forward before, backward after the
// coarse correction, so that the V-cycle is a symmetric preconditioner).
struct Smoother {
    const char* name;
    int down, up;
};
constexpr std::array<Smoother, 5> smoothers{{{"hybridGaussSeidel", 3, 4},
                                             {"l1GaussSeidel", 13, 14},
                                             {"symmetricGaussSeidel", 6, 6},
                                             {"l1Jacobi", 18, 18},
                                             {"chebyshev", 16, 16}}};

constexpr double defaultStrongThreshold = 0.25;
constexpr const char* defaultCoarsening = "hmis";
constexpr const char* defaultInterpolation = "direct";
constexpr const char* defaultRelaxation = "hybridGaussSeidel";
constexpr int defaultAggressiveLevels = 0;
constexpr int defaultMaxLevels = 25;
constexpr int mostLevels = 50;

/// hypre's own text for an error code.
std::string describe(HYPRE_Int code) {
    std::array<char, 1024> text{};
    HYPRE_DescribeError(code, text.data());
    return std::string(text.data());
}

} // namespace

// -- the solver
// ---------------------------------------------------------------------------------

struct BoomerAmg::Impl {
    // Parameters (hypre's codes).
    double strongThreshold = defaultStrongThreshold;
    int coarsenType = 10;
    int interpType = 3;
    int relaxDown = 3, relaxUp = 4;
    int aggressiveLevels = defaultAggressiveLevels;
    int maxLevels = defaultMaxLevels;

    HYPRE_IJMatrix ijA = nullptr;
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_IJVector ijB = nullptr, ijX = nullptr;
    HYPRE_ParVector parB = nullptr, parX = nullptr;
    HYPRE_Solver pcg = nullptr, amg = nullptr;
    HYPRE_BigInt vectorSize = -1;

    std::vector<HYPRE_Int> ncols, offd;
    std::vector<HYPRE_BigInt> index, cols;
    std::vector<double> r;
    std::vector<double> diagonal; ///< of the last matrix (checked > 0)
    int levels = 0;
    double complexity = 0.0;

    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        destroySolvers();
        destroyMatrix();
        destroyVectors();
    }

    void destroySolvers() {
        if (pcg)
            HYPRE_ParCSRPCGDestroy(pcg);
        if (amg)
            HYPRE_BoomerAMGDestroy(amg);
        pcg = amg = nullptr;
        levels = 0;
        complexity = 0.0;
    }
    void destroyMatrix() {
        if (ijA)
            HYPRE_IJMatrixDestroy(ijA);
        ijA = nullptr;
        parA = nullptr;
    }
    void destroyVectors() {
        for (HYPRE_IJVector* v : {&ijB, &ijX})
            if (*v)
                HYPRE_IJVectorDestroy(*v);
        ijB = ijX = nullptr;
        parB = parX = nullptr;
        vectorSize = -1;
    }
};

std::vector<std::string> BoomerAmg::coarseningNames() {
    std::vector<std::string> names;
    for (const auto& c : coarseningTypes)
        names.emplace_back(c.first);
    return names;
}

std::vector<std::string> BoomerAmg::interpolationNames() {
    std::vector<std::string> names;
    for (const auto& c : interpolationTypes)
        names.emplace_back(c.first);
    return names;
}

std::vector<std::string> BoomerAmg::relaxationNames() {
    std::vector<std::string> names;
    for (const auto& s : smoothers)
        names.emplace_back(s.name);
    return names;
}

ParameterSchema BoomerAmg::schema() {
    ParameterSchema s = linear::SolverControls::schema(
        "algebraic-multigrid-preconditioned conjugate gradient (hypre BoomerAMG)", true);
    s.real("strongThreshold")
        .defaultValue(defaultStrongThreshold)
        .min(0.0, false)
        .max(1.0, false)
        .doc("strength of connection theta: j strongly influences i if -a_ij >= theta "
             "max_k(-a_ik) (0.25 for 2D Laplacians, 0.5 for 3D)");
    s.word("coarsening")
        .options(coarseningNames())
        .defaultValue(defaultCoarsening)
        .doc("choice of the coarse points: hmis (Ruge-Stueben then PMIS), pmis, falgout "
             "(Ruge-Stueben then CLJP)");
    s.word("interpolation")
        .options(interpolationNames())
        .defaultValue(defaultInterpolation)
        .doc("interpolation from the coarse points, at most 4 entries per row: direct (from "
             "the strong coarse neighbours), classical (modified Ruge-Stueben), extendedI "
             "(also through the strong fine neighbours, hypre's default; needed by pmis), "
             "standard");
    s.word("relaxation")
        .options(relaxationNames())
        .defaultValue(defaultRelaxation)
        .doc("smoother of the V-cycle, one sweep down (forward) and one up (backward): "
             "hybridGaussSeidel (Gauss-Seidel on one rank), l1GaussSeidel, "
             "symmetricGaussSeidel, l1Jacobi, chebyshev");
    s.integer("aggressiveLevels")
        .defaultValue(defaultAggressiveLevels)
        .min(0.0)
        .max(static_cast<double>(mostLevels))
        .doc("levels, from the finest, coarsened aggressively (fewer levels and a cheaper "
             "setup, more iterations)");
    s.integer("maxLevels")
        .defaultValue(defaultMaxLevels)
        .min(2.0)
        .max(static_cast<double>(mostLevels))
        .doc("most levels of the multigrid hierarchy (its coarsest is solved directly when it "
             "has at most 9 rows, else smoothed)");
    s.boolean("reuseHierarchy")
        .defaultValue(true)
        .doc("keep the hierarchy of a step's first PISO corrector for its other correctors when "
             "the unknowns are the same (CG on each corrector's matrix with the kept V-cycle); "
             "false rebuilds it at every corrector");
    return s;
}

std::string BoomerAmg::description() {
    return "conjugate gradient preconditioned by one V-cycle of the algebraic multigrid "
           "BoomerAMG (hypre)";
}

BoomerAmg::BoomerAmg(const ModelChoice& choice)
    : LinearSolver(choice), controls_(linear::SolverControls::read(choice, true)),
      impl_(std::make_unique<Impl>()) {
    if (choice.coeffs) {
        const ParameterValues& p = *choice.coeffs;
        impl_->strongThreshold = p.real("strongThreshold");
        for (const auto& c : coarseningTypes)
            if (p.word("coarsening") == c.first)
                impl_->coarsenType = c.second;
        for (const auto& c : interpolationTypes)
            if (p.word("interpolation") == c.first)
                impl_->interpType = c.second;
        for (const auto& sm : smoothers)
            if (p.word("relaxation") == sm.name) {
                impl_->relaxDown = sm.down;
                impl_->relaxUp = sm.up;
            }
        impl_->aggressiveLevels = static_cast<int>(p.integer("aggressiveLevels"));
        impl_->maxLevels = static_cast<int>(p.integer("maxLevels"));
        reuseHierarchy_ = p.boolean("reuseHierarchy");
    }
    acquireRuntime(name());
}

BoomerAmg::~BoomerAmg() {
    impl_.reset(); // every hypre object before the runtime may be finalised
    releaseRuntime();
}

int BoomerAmg::levels() const {
    return impl_->levels;
}

double BoomerAmg::operatorComplexity() const {
    return impl_->complexity;
}

namespace {

/// An iteration count for hypre (maxIterations has no upper bound; HYPRE_Int is 32 bits).
HYPRE_Int hypreIterations(long n) {
    return static_cast<HYPRE_Int>(
        std::min<long>(n, static_cast<long>(std::numeric_limits<HYPRE_Int>::max())));
}

/// InternalError for a failed hypre call (hypre's error flag is cleared).
void check(HYPRE_Int code, const char* call, const std::string& solver) {
    if (code == 0)
        return;
    HYPRE_ClearAllErrors();
    throw InternalError(
        fmt::format("hypre's {} failed: {} (hypre error {})", call, describe(code), code),
        fmt::format("linear solver '{}'", solver),
        "out of memory, or a hypre library other than the one OpenFVP was "
        "configured with (cmake/FindHYPRE.cmake)");
}

} // namespace

void BoomerAmg::doSetMatrix(const SparseMatrixView& A) {
    A_.reset();
    reused_ = false;
    Impl& m = *impl_;
    m.destroySolvers();
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    const Eigen::Index n = A.rows();
    const double* v = A.valuePtr();
    const auto* outer = A.outerIndexPtr();
    const auto* inner = A.innerIndexPtr();
    // The smoothers divide by the diagonal: a_ii <= 0 is not SPD, and would be a NaN later.
    linear::positiveDiagonal(A, name(), m.diagonal);
    if (n == 0) {
        countSetup();
        A_.emplace(A);
        return;
    }
    FVP_CHECK(n <= static_cast<Eigen::Index>(std::numeric_limits<HYPRE_Int>::max()),
              InternalError(fmt::format("a system of {} rows is too large for hypre's "
                                        "HYPRE_Int",
                                        n),
                            fmt::format("linear solver '{}'", name())));
    const auto hn = static_cast<HYPRE_BigInt>(n);
    const MPI_Comm comm = MPI_COMM_SELF;

    // Vectors of size n (kept while the size stays), with the indices 0..n-1.
    if (m.vectorSize != hn) {
        m.destroyVectors();
        m.index.resize(static_cast<std::size_t>(n));
        std::iota(m.index.begin(), m.index.end(), HYPRE_BigInt{0});
        for (auto [ij, par] : {std::pair{&m.ijB, &m.parB}, std::pair{&m.ijX, &m.parX}}) {
            check(HYPRE_IJVectorCreate(comm, 0, hn - 1, ij), "HYPRE_IJVectorCreate", name());
            check(HYPRE_IJVectorSetObjectType(*ij, HYPRE_PARCSR), "HYPRE_IJVectorSetObjectType",
                  name());
            check(HYPRE_IJVectorInitialize(*ij), "HYPRE_IJVectorInitialize", name());
            check(HYPRE_IJVectorAssemble(*ij), "HYPRE_IJVectorAssemble", name());
            void* object = nullptr;
            check(HYPRE_IJVectorGetObject(*ij, &object), "HYPRE_IJVectorGetObject", name());
            *par = static_cast<HYPRE_ParVector>(object);
        }
        m.vectorSize = hn;
    }

    // The matrix: row i of hypre's matrix is column i of A (A is symmetric), all rows at once.
    m.destroyMatrix();
    m.ncols.resize(static_cast<std::size_t>(n));
    m.offd.assign(static_cast<std::size_t>(n), 0);
    for (Eigen::Index j = 0; j < n; ++j)
        m.ncols[static_cast<std::size_t>(j)] = static_cast<HYPRE_Int>(outer[j + 1] - outer[j]);
    const HYPRE_BigInt* cols = nullptr;
    if constexpr (std::is_same_v<HYPRE_BigInt, SparseMatrix::StorageIndex>) {
        cols = inner;
    } else {
        m.cols.assign(inner, inner + A.nonZeros());
        cols = m.cols.data();
    }
    check(HYPRE_IJMatrixCreate(comm, 0, hn - 1, 0, hn - 1, &m.ijA), "HYPRE_IJMatrixCreate", name());
    check(HYPRE_IJMatrixSetObjectType(m.ijA, HYPRE_PARCSR), "HYPRE_IJMatrixSetObjectType", name());
    check(HYPRE_IJMatrixSetDiagOffdSizes(m.ijA, m.ncols.data(), m.offd.data()),
          "HYPRE_IJMatrixSetDiagOffdSizes", name());
    check(HYPRE_IJMatrixInitialize(m.ijA), "HYPRE_IJMatrixInitialize", name());
    check(HYPRE_IJMatrixSetValues(m.ijA, static_cast<HYPRE_Int>(n), m.ncols.data(), m.index.data(),
                                  cols, v),
          "HYPRE_IJMatrixSetValues", name());
    check(HYPRE_IJMatrixAssemble(m.ijA), "HYPRE_IJMatrixAssemble", name());
    void* object = nullptr;
    check(HYPRE_IJMatrixGetObject(m.ijA, &object), "HYPRE_IJMatrixGetObject", name());
    m.parA = static_cast<HYPRE_ParCSRMatrix>(object);

    // BoomerAMG as a preconditioner: one V-cycle from zero, no convergence test of its own.
    check(HYPRE_BoomerAMGCreate(&m.amg), "HYPRE_BoomerAMGCreate", name());
    HYPRE_BoomerAMGSetPrintLevel(m.amg, 0);
    HYPRE_BoomerAMGSetTol(m.amg, 0.0);
    HYPRE_BoomerAMGSetMaxIter(m.amg, 1);
    HYPRE_BoomerAMGSetStrongThreshold(m.amg, m.strongThreshold);
    HYPRE_BoomerAMGSetCoarsenType(m.amg, m.coarsenType);
    HYPRE_BoomerAMGSetInterpType(m.amg, m.interpType);
    HYPRE_BoomerAMGSetPMaxElmts(m.amg, 4);
    HYPRE_BoomerAMGSetAggNumLevels(m.amg, m.aggressiveLevels);
    HYPRE_BoomerAMGSetMaxLevels(m.amg, m.maxLevels);
    HYPRE_BoomerAMGSetRelaxType(m.amg, m.relaxDown);
    HYPRE_BoomerAMGSetCycleRelaxType(m.amg, m.relaxDown, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(m.amg, m.relaxUp, 2);
    HYPRE_BoomerAMGSetCycleRelaxType(m.amg, 9, 3); // Gaussian elimination on the coarsest
    HYPRE_BoomerAMGSetNumSweeps(m.amg, 1);

    check(HYPRE_ParCSRPCGCreate(comm, &m.pcg), "HYPRE_ParCSRPCGCreate", name());
    HYPRE_PCGSetTol(m.pcg, controls_.tolerance);
    HYPRE_PCGSetAbsoluteTol(m.pcg, 0.0);
    HYPRE_PCGSetMaxIter(m.pcg, hypreIterations(controls_.maxIterations));
    HYPRE_PCGSetTwoNorm(m.pcg, 1);           // ||r||_2 / ||b||_2, as the other solvers
    HYPRE_PCGSetRecomputeResidual(m.pcg, 1); // accept convergence on b - A x only
    HYPRE_PCGSetPrintLevel(m.pcg, 0);
    HYPRE_PCGSetLogging(m.pcg, 0);
    check(HYPRE_PCGSetPrecond(m.pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                              reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), m.amg),
          "HYPRE_PCGSetPrecond", name());

    // Setup = BoomerAMG's hierarchy (b and x only give the sizes). An error flag here that is
    // not a memory error (e.g. a singular coarsest matrix of an indefinite A) is left to the
    // solve, which then reports non-convergence.
    HYPRE_ClearAllErrors();
    const HYPRE_Int code = HYPRE_ParCSRPCGSetup(m.pcg, m.parA, m.parB, m.parX);
    if (code & HYPRE_ERROR_MEMORY)
        check(code, "HYPRE_ParCSRPCGSetup", name());
    HYPRE_ClearAllErrors();

    // A coarsest level larger than hypre's limit for Gaussian elimination (9 rows; reached
    // when maxLevels cuts the hierarchy short) gets the down smoother instead: one forward
    // sweep, which would make M unsymmetric and stall CG. Symmetric Gauss-Seidel there keeps
    // M symmetric (Jacobi and Chebyshev are symmetric already).
    HYPRE_Int coarsest = 9;
    HYPRE_BoomerAMGGetCycleRelaxType(m.amg, &coarsest, 3);
    if (coarsest != 9 && m.relaxDown != m.relaxUp)
        HYPRE_BoomerAMGSetCycleRelaxType(m.amg, 6, 3);

    const auto* amg = reinterpret_cast<hypre_ParAMGData*>(m.amg);
    m.levels = static_cast<int>(hypre_ParAMGDataNumLevels(amg));
    double nnz = 0.0;
    hypre_ParCSRMatrix** levelA = hypre_ParAMGDataAArray(amg);
    for (int l = 0; levelA != nullptr && l < m.levels; ++l)
        if (levelA[l] != nullptr)
            nnz +=
                static_cast<double>(hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixDiag(levelA[l])) +
                                    hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixOffd(levelA[l])));
    m.complexity = A.nonZeros() > 0 ? nnz / static_cast<double>(A.nonZeros()) : 0.0;
    countSetup();
    A_.emplace(A);
}

void BoomerAmg::doUpdateMatrix(const SparseMatrixView& A) {
    const Impl& m = *impl_;
    if (!reuseHierarchy_ || !A_ || m.amg == nullptr ||
        static_cast<HYPRE_BigInt>(A.rows()) != m.vectorSize) {
        doSetMatrix(A);
        return;
    }
    A_.reset();
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    linear::positiveDiagonal(A, name(), impl_->diagonal);
    A_.emplace(A);
    reused_ = true;
}

namespace {
/// M^-1 r = one V-cycle of a built BoomerAMG hierarchy from z = 0 (the PCG preconditioner of
/// setMatrix's solves), through the hierarchy's own vectors.
class VCycle final : public linear::Preconditioner {
public:
    VCycle(HYPRE_Solver amg, HYPRE_ParCSRMatrix A, HYPRE_IJVector ijR, HYPRE_ParVector r,
           HYPRE_IJVector ijZ, HYPRE_ParVector z, const std::vector<HYPRE_BigInt>& index,
           const std::string& solver)
        : amg_(amg), A_(A), ijR_(ijR), r_(r), ijZ_(ijZ), z_(z), index_(index), solver_(solver) {}
    void apply(const VectorView& r, MutableVectorView z) const override {
        const auto n = static_cast<HYPRE_Int>(r.size());
        z.setZero();
        check(HYPRE_IJVectorSetValues(ijR_, n, index_.data(), r.data()), "HYPRE_IJVectorSetValues",
              solver_);
        check(HYPRE_IJVectorSetValues(ijZ_, n, index_.data(), z.data()), "HYPRE_IJVectorSetValues",
              solver_);
        HYPRE_ClearAllErrors();
        const HYPRE_Int code = HYPRE_BoomerAMGSolve(amg_, A_, r_, z_);
        HYPRE_ClearAllErrors(); // one cycle with tolerance 0 "does not converge": expected
        if (code & HYPRE_ERROR_MEMORY)
            check(code, "HYPRE_BoomerAMGSolve", solver_);
        check(HYPRE_IJVectorGetValues(ijZ_, n, index_.data(), z.data()), "HYPRE_IJVectorGetValues",
              solver_);
    }

private:
    HYPRE_Solver amg_;
    HYPRE_ParCSRMatrix A_;
    HYPRE_IJVector ijR_;
    HYPRE_ParVector r_;
    HYPRE_IJVector ijZ_;
    HYPRE_ParVector z_;
    const std::vector<HYPRE_BigInt>& index_;
    const std::string& solver_;
};
} // namespace

LinearSolveReport BoomerAmg::doSolve(const VectorView& b, MutableVectorView x) {
    linear::prepareSolve(A_, b, x, name());
    LinearSolveReport report;
    double bNorm = 0.0;
    if (linear::trivialSolve(b, x, report, bNorm))
        return report;
    const Eigen::Index n = b.size();
    Impl& m = *impl_;
    if (reused_) {
        // The kept hierarchy (of the matrix of the last setMatrix) preconditions CG on A_.
        const VCycle cycle(m.amg, m.parA, m.ijB, m.parB, m.ijX, m.parX, m.index, name());
        return linear::preconditionedCg(*A_, b, x, cycle, controls_.tolerance,
                                        controls_.maxIterations, work_);
    }
    const auto hn = static_cast<HYPRE_Int>(n);
    auto r = linear::mapResized(m.r, static_cast<std::size_t>(n));
    double residual = linear::residual(*A_, b, x, r) / bNorm;
    long iterations = 0;
    // Warm start: a guess that meets the tolerance is the answer (0 iterations). Then hypre's
    // PCG; once more from its x if our true residual misses the tolerance its test accepted.
    while (std::isfinite(residual) && residual > controls_.tolerance &&
           iterations < controls_.maxIterations) {
        check(HYPRE_IJVectorSetValues(m.ijB, hn, m.index.data(), b.data()),
              "HYPRE_IJVectorSetValues", name());
        check(HYPRE_IJVectorSetValues(m.ijX, hn, m.index.data(), x.data()),
              "HYPRE_IJVectorSetValues", name());
        HYPRE_PCGSetMaxIter(m.pcg, hypreIterations(controls_.maxIterations - iterations));
        HYPRE_ClearAllErrors();
        const HYPRE_Int code = HYPRE_ParCSRPCGSolve(m.pcg, m.parA, m.parB, m.parX);
        HYPRE_ClearAllErrors(); // HYPRE_ERROR_CONV and breakdowns: reported as not converged
        if (code & HYPRE_ERROR_MEMORY)
            check(code, "HYPRE_ParCSRPCGSolve", name());
        HYPRE_Int done = 0, converged = 0;
        HYPRE_PCGGetNumIterations(m.pcg, &done);
        HYPRE_PCGGetConverged(m.pcg, &converged);
        check(HYPRE_IJVectorGetValues(m.ijX, hn, m.index.data(), x.data()),
              "HYPRE_IJVectorGetValues", name());
        iterations += done;
        residual = linear::residual(*A_, b, x, r) / bNorm;
        if (!converged || done == 0)
            break; // iteration limit, breakdown (A or M not positive definite) or NaN
    }
    report.iterations = iterations;
    report.residual = residual;
    report.converged = residual <= controls_.tolerance; // false for NaN
    return report;
}

} // namespace fvp::linearSolvers
