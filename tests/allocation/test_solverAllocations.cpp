// The linear solvers in the time step (issue 8): a step gives its solvers systems whose size
// changes from corrector to corrector and from step to step (the PPE unknowns follow the free
// surface). Once a solver has seen a system as large, iccg and jacobiCG allocate nothing in
// setMatrix, updateMatrix and solve. cholmod and boomerAMG allocate inside their libraries
// (CHOLMOD's factorisation and solve, hypre's matrix, hierarchy and PCG; their headers say so):
// their counts are printed.
#include "AllocationCounter.hpp"
#include "PressureSolver.hpp"
#include "TestMatrices.hpp"

#include "libfvp/linear/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

namespace fvp::test {
namespace {

struct SolverCounts {
    AllocationCounts setup; ///< setMatrix and updateMatrix
    AllocationCounts solve;
};

void add(AllocationCounts& sum, const AllocationCounts& c) {
    sum.operatorNew += c.operatorNew;
    sum.malloc += c.malloc;
    sum.deallocations += c.deallocations;
}

/// A sequence like a step's: a system, the next corrector's (same unknowns, other values), and a
/// smaller one (another step's unknowns); each set up and solved from a zero guess into
/// std::vector storage, as FvpSystem does.
SolverCounts runSequence(LinearSolver& solver, const SparseMatrix& A, const SparseMatrix& B,
                         const SparseMatrix& C, bool count) {
    SolverCounts counts;
    std::vector<double> b, x;
    b.reserve(static_cast<std::size_t>(A.rows()));
    x.reserve(static_cast<std::size_t>(A.rows()));
    const auto solveWith = [&](const SparseMatrix& M) {
        b.assign(static_cast<std::size_t>(M.rows()), 1.0);
        x.assign(static_cast<std::size_t>(M.rows()), 0.0);
        AllocationCounts c;
        {
            const AllocationScope scope;
            const LinearSolveReport r = solver.solve(
                Eigen::Map<const DenseVector>(b.data(), static_cast<Eigen::Index>(b.size())),
                Eigen::Map<DenseVector>(x.data(), static_cast<Eigen::Index>(x.size())));
            c = scope.counts();
            EXPECT_TRUE(r.converged) << solver.name();
        }
        if (count)
            add(counts.solve, c);
    };
    const auto setUp = [&](const SparseMatrix& M, bool update) {
        AllocationCounts c;
        {
            const AllocationScope scope;
            if (update)
                solver.updateMatrix(linear::view(M));
            else
                solver.setMatrix(linear::view(M));
            c = scope.counts();
        }
        if (count)
            add(counts.setup, c);
    };
    setUp(A, false);
    solveWith(A);
    setUp(B, true);
    solveWith(B);
    setUp(C, false);
    solveWith(C);
    return counts;
}

TEST(SolverAllocations, IterativeSolversAllocateNothingOnceWarm) {
    if (!AllocationScope::available())
        GTEST_SKIP() << "allocation counting is off in sanitizer builds";
    const SparseMatrix A = poisson(30, 30);
    const SparseMatrix B = perturbedSymmetric(A, 0.05, 3);
    const SparseMatrix C = poisson(28, 30);
    registerFvpModels();
    for (const std::string& name : LinearSolverFactory::instance().names()) {
        auto solver = pressureSolver(name);
        runSequence(*solver, A, B, C, false); // warm-up: workspaces reach their sizes
        const SolverCounts c = runSequence(*solver, A, B, C, true);
        std::cout << name << ": setMatrix/updateMatrix " << c.setup << "; solve " << c.solve
                  << "\n";
        if (name == "iccg" || name == "jacobiCG") {
            EXPECT_EQ(c.setup.total(), 0) << name << ": " << c.setup;
            EXPECT_EQ(c.solve.total(), 0) << name << ": " << c.solve;
        } else {
            // cholmod: CHOLMOD allocates in every factorisation (about a thousand blocks for
            // these 900 unknowns) and a few blocks in every solve; boomerAMG: hypre builds its
            // matrix and hierarchy in every setMatrix and allocates in its solves. Counted and
            // printed, not pinned (another library version may allocate otherwise); that they
            // allocate is what their headers say.
            EXPECT_GT(c.setup.total(), 0) << name;
        }
    }
}

} // namespace
} // namespace fvp::test
