// cholmod: direct sparse Cholesky factorisation A = P^T L L^T P by SuiteSparse CHOLMOD
// (supernodal, fill-reducing ordering chosen by CHOLMOD), for the pressure Poisson equation
// (METHOD §4.1) and the implicit viscous system (METHOD §4.3). Registered only when OpenFVP is
// built with OPENFVP_WITH_SUITESPARSE=ON (libfvp defines OPENFVP_HAVE_CHOLMOD then).
//
// Algorithm
//   setMatrix(A): symbolic analysis (ordering, elimination tree, supernodes) of the lower
//   triangle of A, then the numeric factorisation (Eigen::CholmodSupernodalLLT). The analysis is
//   kept while the sparsity pattern of A stays the same (only the numeric factorisation is
//   redone). A factorisation that breaks down (A not positive definite) is a NumericalError
//   naming the row of A where it did.
//   solve(b, x): the two triangular solves (cholmod_solve2, with workspace kept between solves);
//   the initial content of x is ignored. The report has 0 iterations and the true relative
//   residual ||b - A x||_2 / ||b||_2; converged = residual <= tolerance (a direct solve of a
//   very ill-conditioned matrix can miss it).
//
//   Allocation: CHOLMOD allocates inside every setMatrix (the supernodal factorisation: about a
//   thousand blocks for 900 unknowns; the symbolic analysis too when the pattern changes) and a
//   few blocks in every solve (cholmod_solve2, although X, Y and E are kept); the wrapper's own
//   arrays keep their capacity. A step with cholmod therefore allocates in its factorisations
//   and solves (docs/performance.md, "Allocations in the step"; counted by
//   tests/allocation/test_solverAllocations.cpp).
//
//   Cost: fill-in of L ~ O(N log N) in 2D with nested dissection; the factorisation is
//   O(N^1.5) in 2D. Worth it when several right-hand sides share one matrix (the viscous solve
//   has d of them) or when CG converges slowly.
//
// Usage (system/fvpSolution.yaml)
//     pressure:
//       type: cholmod
//       cholmod: { tolerance: 1e-9 }
//
// Parameters
//     tolerance  -  default 1e-9, in (0, 1)  relative residual at which the solve counts as
//                                           converged
//
// References
//   Y. Chen, T. A. Davis, W. W. Hager, S. Rajamanickam, ACM Trans. Math. Softw. 35 (2008) 22
//   (CHOLMOD); T. A. Davis, Direct Methods for Sparse Linear Systems, SIAM (2006).
#pragma once

#include "libfvp/linear/LinearSolver.hpp"

#include <memory>

namespace fvp::linearSolvers {

class Cholmod final : public LinearSolver {
public:
    static ParameterSchema schema();
    static std::string description();

    explicit Cholmod(const ModelChoice& choice);
    ~Cholmod() override;

    double tolerance() const override { return controls_.tolerance; }

    /// Symbolic analyses done since construction (a new one only when the pattern changes).
    long analyses() const { return analyses_; }

private:
    void doSetMatrix(const SparseMatrixView& A) override;
    LinearSolveReport doSolve(const VectorView& b, MutableVectorView x) override;

    struct Impl; // CHOLMOD's types stay out of this installed header
    linear::SolverControls controls_;
    std::optional<SparseMatrixView> A_;
    std::unique_ptr<Impl> impl_;
    long analyses_ = 0;
};

} // namespace fvp::linearSolvers
