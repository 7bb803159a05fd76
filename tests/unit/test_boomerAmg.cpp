// The linear solver boomerAMG (libfvp/linear/BoomerAmg.hpp): conjugate gradient preconditioned
// by hypre's BoomerAMG. It exists only in a build with hypre (OPENFVP_WITH_HYPRE and hypre +
// MPI found); without it every test here is skipped. The properties every registered solver
// must have (empty system, b = 0, malformed calls, ...) are tested for it as for the others by
// tests/fvp/test_linearSolvers.cpp; here what is particular to an algebraic multigrid:
//   - it reaches the tolerance on a 2D Poisson matrix and on a PPE-like matrix (a jittered
//     particle cloud with kernel-weighted pairs, Neumann walls and a Dirichlet free surface)
//     and agrees with a direct solve (Eigen's sparse Cholesky);
//   - its iterations hardly grow with the grid (32^2 against 128^2), where ICCG's grow
//     ~ sqrt(cond) ~ N^(1/2);
//   - too few iterations are reported as non-convergence, and the FVP step turns that into a
//     NumericalError naming the pressure solver;
//   - a warm start from the solution returns in 0 iterations;
//   - bad parameters are InputErrors naming them;
//   - x is bitwise the same for 1 and 2 OpenMP threads and for every parameter choice it
//     converges (each coarsening and smoother).
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"
#include "libfvp/registerFvpModels.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include "PressureSolver.hpp"
#include "TestMatrices.hpp"

#include <Eigen/SparseCholesky>
#include <fmt/format.h>
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using namespace fvp;
using test::bitwiseEqual;
using test::knownSolution;
using test::poisson;
using test::trueResidual;

namespace {

constexpr const char* amg = "boomerAMG";

bool haveBoomerAmg() {
    registerFvpModels();
    return LinearSolverFactory::instance().has(amg);
}

#define SKIP_WITHOUT_HYPRE()                                                                       \
    if (!haveBoomerAmg())                                                                          \
    GTEST_SKIP() << "built without hypre: no boomerAMG solver"

using test::readPressure;

/// The solver `type` with the coefficients `coeffs` (a YAML flow map's content).
std::unique_ptr<LinearSolver> makeSolver(const std::string& type, const std::string& coeffs = "") {
    return test::pressureSolver(type, coeffs);
}

/// A PPE-like matrix (METHOD §4.1): nx x ny particles on a unit lattice jittered by 0.2, every
/// pair closer than re = 2.1 coupled with the MPS weight w = re/r - 1 (A_ij = -w_ij, A_ii =
/// sum_j w_ij). The walls (left, right, bottom) are Neumann (no term); above the top row lie
/// two rows of Dirichlet particles (p = 0, the free surface) whose weights only add to the
/// diagonal. SPD only through the free surface, like the dam-break PPE.
SparseMatrix ppeLike(int nx, int ny, std::uint64_t seed = 3) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    const double re = 2.1;
    std::vector<double> x, y;
    for (int iy = 0; iy < ny + 2; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            x.push_back(ix + u(rng));
            y.push_back(iy + u(rng));
        }
    const int n = nx * ny; // particles 0..n-1 are unknowns, the rows above are Dirichlet
    std::vector<Eigen::Triplet<double>> t;
    std::vector<double> diag(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
        const int ix = i % nx, iy = i / nx;
        // The jitter moves each coordinate by at most 0.2: every pair closer than re is
        // within 3 lattice steps.
        for (int jy = std::max(0, iy - 3); jy <= std::min(ny + 1, iy + 3); ++jy)
            for (int jx = std::max(0, ix - 3); jx <= std::min(nx - 1, ix + 3); ++jx) {
                const int j = jx + nx * jy;
                if (j == i)
                    continue;
                const double dx = x[static_cast<std::size_t>(j)] - x[static_cast<std::size_t>(i)];
                const double dy = y[static_cast<std::size_t>(j)] - y[static_cast<std::size_t>(i)];
                const double r = std::hypot(dx, dy);
                if (r >= re)
                    continue;
                const double w = re / r - 1.0;
                diag[static_cast<std::size_t>(i)] += w;
                if (j < n)
                    t.emplace_back(i, j, -w);
            }
    }
    for (int i = 0; i < n; ++i)
        t.emplace_back(i, i, diag[static_cast<std::size_t>(i)]);
    SparseMatrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

/// Iterations of `solver` on A x = A x* from zero.
long iterationsOn(const std::string& type, const SparseMatrix& A) {
    const auto s = makeSolver(type, "tolerance: 1e-9");
    s->setMatrix(A);
    const DenseVector b = A * knownSolution(A.rows());
    DenseVector x;
    const LinearSolveReport r = s->solve(b, x);
    EXPECT_TRUE(r.converged) << type << " on " << A.rows() << " rows";
    return r.iterations;
}

// -- accuracy
// ------------------------------------------------------------------------------------

TEST(BoomerAmg, SolvesPoissonAndPpeLikeMatricesLikeADirectSolve) {
    SKIP_WITHOUT_HYPRE();
    for (const SparseMatrix& A : {poisson(60, 40), ppeLike(50, 40)}) {
        const DenseVector b = A * knownSolution(A.rows());
        Eigen::SimplicialLLT<SparseMatrix> direct(A);
        ASSERT_EQ(direct.info(), Eigen::Success);
        const DenseVector xDirect = direct.solve(b);
        for (const double tolerance : {1e-6, 1e-10}) {
            const auto s = makeSolver(amg, fmt::format("tolerance: {}", tolerance));
            s->setMatrix(A);
            DenseVector x;
            const LinearSolveReport r = s->solve(b, x);
            EXPECT_TRUE(r.converged);
            EXPECT_LE(r.residual, tolerance);
            EXPECT_GE(r.iterations, 1);
            EXPECT_LE(r.iterations, 40) << "an AMG-preconditioned CG of a few thousand rows";
            // The report is the true residual ||b - A x|| / ||b||.
            const double res = trueResidual(A, b, x);
            EXPECT_NEAR(r.residual, res, 1e-6 * res + 1e-16);
            // ||x - x_direct|| / ||x_direct|| <= cond(A) * residual (cond ~ 1e3 here).
            EXPECT_LT((x - xDirect).norm() / xDirect.norm(), 1e4 * tolerance)
                << A.rows() << " rows, tolerance " << tolerance;
        }
    }
}

TEST(BoomerAmg, EveryCoarseningInterpolationAndSmootherConverges) {
    SKIP_WITHOUT_HYPRE();
    const SparseMatrix A = ppeLike(40, 30);
    const DenseVector b = A * knownSolution(A.rows());
    for (const char* coarsening : {"hmis", "pmis", "falgout"})
        for (const char* interpolation : {"direct", "classical", "extendedI", "standard"})
            for (const char* relaxation : {"hybridGaussSeidel", "l1GaussSeidel",
                                           "symmetricGaussSeidel", "l1Jacobi", "chebyshev"})
                for (const int aggressive : {0, 1}) {
                    const std::string coeffs = fmt::format(
                        "coarsening: {}, interpolation: {}, relaxation: {}, aggressiveLevels: {}",
                        coarsening, interpolation, relaxation, aggressive);
                    const auto s = makeSolver(amg, coeffs);
                    s->setMatrix(A);
                    DenseVector x;
                    const LinearSolveReport r = s->solve(b, x);
                    EXPECT_TRUE(r.converged) << coeffs;
                    EXPECT_LE(trueResidual(A, b, x), 1e-9 * (1.0 + 1e-6)) << coeffs;
                    EXPECT_LE(r.iterations, 80) << coeffs;
                }
}

TEST(BoomerAmg, StrongThresholdAndMaxLevelsAreUsed) {
    SKIP_WITHOUT_HYPRE();
    // Two levels: the coarse grid (too large for hypre's Gaussian elimination) is smoothed
    // with symmetric Gauss-Seidel, and CG still converges, in more iterations than with the
    // full hierarchy. A stronger threshold changes the hierarchy of the irregular PPE-like
    // matrix (its pair weights differ, the 5-point Laplacian's do not), hence the iterations.
    const SparseMatrix A = ppeLike(64, 48);
    const DenseVector b = A * knownSolution(A.rows());
    std::vector<long> iterations;
    for (const char* coeffs :
         {"", "maxLevels: 2", "maxLevels: 2, relaxation: l1GaussSeidel", "strongThreshold: 0.6"}) {
        const auto s = makeSolver(amg, coeffs);
        s->setMatrix(A);
        DenseVector x;
        const LinearSolveReport r = s->solve(b, x);
        EXPECT_TRUE(r.converged) << coeffs;
        EXPECT_LE(r.iterations, 200) << coeffs;
        iterations.push_back(r.iterations);
    }
    EXPECT_GT(iterations[1], iterations[0]);
    EXPECT_GT(iterations[2], iterations[0]);
    EXPECT_NE(iterations[3], iterations[0]);
}

// -- what AMG is for
// -----------------------------------------------------------------------------

TEST(BoomerAmg, IterationsHardlyGrowWithTheGrid) {
    SKIP_WITHOUT_HYPRE();
    // 16 times the unknowns: ICCG needs ~ 4 times the iterations (sqrt(cond) ~ h^-1), BoomerAMG
    // a few more at most.
    const long amgSmall = iterationsOn(amg, poisson(32, 32));
    const long amgLarge = iterationsOn(amg, poisson(128, 128));
    const long iccgSmall = iterationsOn("iccg", poisson(32, 32));
    const long iccgLarge = iterationsOn("iccg", poisson(128, 128));
    EXPECT_LE(amgLarge, amgSmall + amgSmall / 2 + 2)
        << "boomerAMG " << amgSmall << " -> " << amgLarge;
    EXPECT_GE(iccgLarge, 3 * iccgSmall) << "iccg " << iccgSmall << " -> " << iccgLarge;
    EXPECT_LT(3 * amgLarge, iccgLarge);
    // The PPE-like matrix, 12.5 times the unknowns.
    const long ppeSmall = iterationsOn(amg, ppeLike(40, 25));
    const long ppeLarge = iterationsOn(amg, ppeLike(160, 80));
    EXPECT_LE(ppeLarge, ppeSmall + ppeSmall / 2 + 2)
        << "boomerAMG on the PPE-like matrix " << ppeSmall << " -> " << ppeLarge;
}

// -- non-convergence, warm start
// ------------------------------------------------------------------

TEST(BoomerAmg, TooFewIterationsAreReportedAsNonConvergence) {
    SKIP_WITHOUT_HYPRE();
    const SparseMatrix A = ppeLike(40, 30);
    const DenseVector b = A * knownSolution(A.rows());
    for (const long maxIterations : {1L, 2L}) {
        const auto s =
            makeSolver(amg, fmt::format("tolerance: 1e-14, maxIterations: {}", maxIterations));
        s->setMatrix(A);
        DenseVector x;
        LinearSolveReport r;
        EXPECT_NO_THROW(r = s->solve(b, x)); // the caller, which knows the step, throws
        EXPECT_FALSE(r.converged);
        EXPECT_EQ(r.iterations, maxIterations);
        EXPECT_GT(r.residual, 1e-14);
        EXPECT_LT(r.residual, 1.0);
        EXPECT_NEAR(r.residual, trueResidual(A, b, x), 1e-12);
    }
}

// The tiny scene of tests/fvp/test_fvpSystem.cpp without its plate: a 10 x 10 water block
// (dl = 1 mm) in a tank, as particleGen writes it.
FluidState tinyFluid() {
    registerCoreModels();
    registerFvpModels();
    ParameterSchema schema("particleGenDict");
    schema.modelMap("generators", "particleGenerator");
    const ParameterValues p = schema.read(Dictionary::fromString(
        "generators:\n"
        "  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.01, 0.01] } }\n"
        "  tank: { type: tank, tank: { min: [0, 0], max: [0.02, 0.012] } }\n",
        "particleGenDict.yaml"));
    Scene scene;
    scene.spacing = 1.0e-3;
    scene.domain.min = Vector(-0.004, -0.004);
    scene.domain.max = Vector(0.024, 0.03);
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    StateWriter w;
    writeInitialParticles(scene, w);
    const auto file = std::filesystem::temp_directory_path() /
                      fmt::format("boomerAmg_{}_{}.fvp", ::getpid(),
                                  ::testing::UnitTest::GetInstance()->random_seed());
    w.write(file);
    const StateReader r = StateReader::read(file);
    std::filesystem::remove(file);
    return readFluidState(r);
}

FvpSettings settingsWith(const std::string& solution) {
    return FvpSettings::fromValues(
        FvpSettings::propertiesSchema().read(
            Dictionary::fromString("{}", "constant/fvpProperties.yaml")),
        FvpSettings::schemesSchema().read(Dictionary::fromString("{}", "system/fvpSchemes.yaml")),
        FvpSettings::solutionSchema().read(
            Dictionary::fromString(solution, "system/fvpSolution.yaml")));
}

TEST(BoomerAmg, NonConvergenceInAStepIsANumericalErrorNamingTheSolver) {
    SKIP_WITHOUT_HYPRE();
    FvpSystem ok(settingsWith("pressure: { type: boomerAMG }\n"), tinyFluid(), 1.0e-4);
    EXPECT_NO_THROW(ok.advance(0.0, ok.maxDeltaT(0.0), 1));
    FvpSystem s(settingsWith("pressure: { type: boomerAMG, boomerAMG: { tolerance: 1.0e-14, "
                             "maxIterations: 1 } }\n"),
                tinyFluid(), 1.0e-4);
    try {
        s.advance(0.0, s.maxDeltaT(0.0), 1);
        ADD_FAILURE() << "no NumericalError for 1 iteration to 1e-14";
    } catch (const NumericalError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("the pressure system did not converge"), std::string::npos) << m;
        EXPECT_NE(m.find("after 1 iterations"), std::string::npos) << m;
        EXPECT_NE(m.find("pressure solver 'boomerAMG'"), std::string::npos) << m;
        EXPECT_NE(m.find("raise maxIterations"), std::string::npos) << m;
    }
}

TEST(BoomerAmg, WarmStartFromTheSolutionNeedsNoIteration) {
    SKIP_WITHOUT_HYPRE();
    const SparseMatrix A = ppeLike(40, 30);
    const DenseVector b = A * knownSolution(A.rows());
    const auto s = makeSolver(amg);
    s->setMatrix(A);
    DenseVector x;
    const LinearSolveReport first = s->solve(b, x);
    ASSERT_TRUE(first.converged);
    const DenseVector solution = x;
    const LinearSolveReport again = s->solve(b, x); // x holds the solution
    EXPECT_TRUE(again.converged);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_TRUE(bitwiseEqual(x, solution));
    // A guess near the solution (the previous step's pressure) needs fewer iterations.
    DenseVector near = solution + 1e-6 * knownSolution(A.rows(), 5);
    const LinearSolveReport warm = s->solve(b, near);
    EXPECT_TRUE(warm.converged);
    EXPECT_LT(warm.iterations, first.iterations);
}

// -- parameters
// ----------------------------------------------------------------------------------

TEST(BoomerAmg, DefaultsAreDocumented) {
    SKIP_WITHOUT_HYPRE();
    const ParameterSchema& s = *LinearSolverFactory::instance().entry(amg).schema;
    const ParameterValues p = s.read(Dictionary());
    EXPECT_EQ(p.real("tolerance"), 1e-9);
    EXPECT_EQ(p.integer("maxIterations"), 2000);
    EXPECT_EQ(p.real("strongThreshold"), 0.25);
    EXPECT_EQ(p.word("coarsening"), "hmis");
    EXPECT_EQ(p.word("interpolation"), "direct");
    EXPECT_EQ(p.word("relaxation"), "hybridGaussSeidel");
    EXPECT_EQ(p.integer("aggressiveLevels"), 0);
    EXPECT_EQ(p.integer("maxLevels"), 25);
    EXPECT_EQ(makeSolver(amg)->tolerance(), 1e-9);
    // A ModelChoice without coefficients (built by hand) takes the same defaults.
    ModelChoice bare;
    bare.type = amg;
    bare.family = "fvpLinearSolver";
    const auto solver = LinearSolverFactory::instance().create(bare);
    const SparseMatrix A = poisson(30, 30);
    solver->setMatrix(A);
    DenseVector x;
    EXPECT_TRUE(solver->solve(A * knownSolution(A.rows()), x).converged);
}

TEST(BoomerAmg, BadParametersAreInputErrorsNamingThem) {
    SKIP_WITHOUT_HYPRE();
    struct Bad {
        const char* coeffs;
        const char* key;
    };
    for (const Bad& bad :
         {Bad{"strongThreshold: 0", "strongThreshold"},
          Bad{"strongThreshold: 1.5", "strongThreshold"}, Bad{"coarsening: hmiss", "coarsening"},
          Bad{"relaxation: gaussSeidel", "relaxation"},
          Bad{"interpolation: extended", "interpolation"},
          Bad{"aggressiveLevels: -1", "aggressiveLevels"}, Bad{"maxLevels: 1", "maxLevels"},
          Bad{"maxLevels: 1000", "maxLevels"}, Bad{"maxIterations: 0", "maxIterations"},
          Bad{"tolerance: 2", "tolerance"}, Bad{"smoother: jacobi", "smoother"}}) {
        try {
            makeSolver(amg, bad.coeffs);
            ADD_FAILURE() << "no InputError for " << bad.coeffs;
        } catch (const InputError& e) {
            const std::string m = e.paragraph();
            EXPECT_NE(m.find(bad.key), std::string::npos) << bad.coeffs << ": " << m;
        }
    }
    // A misspelt word lists the valid ones.
    try {
        makeSolver(amg, "coarsening: hmiss");
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        for (const char* w : {"hmis", "pmis", "falgout"})
            EXPECT_NE(m.find(w), std::string::npos) << m;
    }
}

// -- determinism
// ---------------------------------------------------------------------------------

TEST(BoomerAmg, DoesNotDependOnTheThreadCountNorOnRepetition) {
    SKIP_WITHOUT_HYPRE();
    const SparseMatrix A = ppeLike(120, 60);
    const DenseVector b = A * knownSolution(A.rows());
    std::vector<DenseVector> x;
    std::vector<long> iterations;
#ifdef _OPENMP
    const int saved = omp_get_max_threads();
    for (const int t : {1, 2, 1, 2}) {
        omp_set_num_threads(t);
#else
    for (int t = 0; t < 2; ++t) {
#endif
        const auto s = makeSolver(amg);
        s->setMatrix(A);
        x.emplace_back();
        iterations.push_back(s->solve(b, x.back()).iterations);
        x.emplace_back(); // the same solver again
        iterations.push_back(s->solve(b, x.back()).iterations);
    }
#ifdef _OPENMP
    omp_set_num_threads(saved);
#endif
    for (std::size_t k = 1; k < x.size(); ++k) {
        EXPECT_TRUE(bitwiseEqual(x[0], x[k])) << "run " << k;
        EXPECT_EQ(iterations[0], iterations[k]) << "run " << k;
    }
}

TEST(BoomerAmg, ReuseHierarchyKeepsTheSetupOverUpdatesOfTheSameSize) {
    SKIP_WITHOUT_HYPRE();
    // A corrector's matrix: the PPE-like pattern with the values a few per cent off.
    const SparseMatrix A = ppeLike(80, 40);
    const SparseMatrix B = test::perturbedSymmetric(A, 0.02, 3);
    const DenseVector b = B * knownSolution(B.rows());
    const auto fresh = makeSolver(amg, "reuseHierarchy: false");
    const auto kept = makeSolver(amg);
    fresh->setMatrix(A);
    fresh->updateMatrix(B);
    EXPECT_EQ(fresh->setups(), 2);
    kept->setMatrix(A);
    kept->updateMatrix(B);
    EXPECT_EQ(kept->setups(), 1);
    DenseVector xFresh, xKept;
    const LinearSolveReport rFresh = fresh->solve(b, xFresh);
    const LinearSolveReport rKept = kept->solve(b, xKept);
    ASSERT_TRUE(rFresh.converged);
    ASSERT_TRUE(rKept.converged);
    EXPECT_LE(trueResidual(B, b, xKept), 1e-9 * (1.0 + 1e-6)) << "CG solves B, not A";
    EXPECT_LE(rKept.iterations, rFresh.iterations + 3)
        << "A's hierarchy preconditions B nearly as well as B's own";
    // Repeated and threaded: the kept path is deterministic too.
    DenseVector again;
    kept->solve(b, again);
    EXPECT_TRUE(bitwiseEqual(xKept, again));
    // Another size always builds a new hierarchy.
    const SparseMatrix C = ppeLike(40, 25);
    kept->updateMatrix(C);
    EXPECT_EQ(kept->setups(), 2);
    DenseVector xC;
    const DenseVector bC = C * knownSolution(C.rows());
    EXPECT_TRUE(kept->solve(bC, xC).converged);
}

TEST(BoomerAmg, SeveralSolversAndMatricesOfOtherSizesCoexist) {
    SKIP_WITHOUT_HYPRE();
    // One process, one MPI and hypre initialisation: solvers of different sizes, a matrix
    // replaced by one of another size, a solver destroyed while another lives.
    const auto first = makeSolver(amg);
    const SparseMatrix small = poisson(10, 10), large = ppeLike(60, 40);
    first->setMatrix(small);
    {
        const auto second = makeSolver(amg);
        second->setMatrix(large);
        DenseVector x;
        EXPECT_TRUE(second->solve(large * knownSolution(large.rows()), x).converged);
    }
    DenseVector x;
    EXPECT_TRUE(first->solve(small * knownSolution(small.rows()), x).converged);
    first->setMatrix(large);
    x.resize(0);
    EXPECT_TRUE(first->solve(large * knownSolution(large.rows()), x).converged);
    first->setMatrix(small);
    x.resize(0);
    EXPECT_TRUE(first->solve(small * knownSolution(small.rows()), x).converged);
}

} // namespace
