// jacobiCG: conjugate gradient preconditioned by the diagonal of A (Jacobi), for the pressure
// Poisson equation (METHOD §4.1) and the implicit viscous system (METHOD §4.3).
//
// Algorithm
//   setMatrix(A): d_i = 1 / A_ii. A diagonal entry A_ii <= 0 (A not positive definite) is a
//   NumericalError naming the row.
//   solve(b, x): preconditioned CG from the initial guess x (linear::preconditionedCg) with
//   M^-1 r = diag(d) r. Serial reductions in a fixed order: x is bitwise the same for any
//   OpenMP thread count. The true relative residual ||b - A x||_2 / ||b||_2 is reported.
//
//   Cheaper to set up than iccg (O(nnz(A)) to find the diagonal, no factorisation) and to
//   apply, but needs more iterations: both need O(1/h) on the 2D 5-point Poisson problem, IC(0)
//   about 2.5-3.5 times fewer (tolerance 1e-9, zero initial guess, bench/benchLinearSolvers.cpp:
//   270 against 86 at 10^4 unknowns, 706 against 211 at 10^5). It is the reference against
//   which the IC(0) preconditioner is measured.
//
// Usage (system/fvpSolution.yaml)
//     viscous:
//       type: jacobiCG
//       jacobiCG: { tolerance: 1e-10, maxIterations: 2000 }
//
// Parameters
//     tolerance      -  default 1e-9, in (0, 1)  relative residual ||b - A x||_2 / ||b||_2
//     maxIterations  -  default 2000, >= 1       CG iterations before non-convergence is reported
//
// References
//   M. R. Hestenes, E. Stiefel, J. Res. Nat. Bur. Standards 49 (1952) 409-436 (CG).
//   Y. Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., SIAM (2003), §9.2 (PCG),
//   §10.2 (Jacobi preconditioner).
#pragma once

#include "libfvp/linear/LinearSolver.hpp"

namespace fvp::linearSolvers {

class JacobiCg final : public LinearSolver {
public:
    static ParameterSchema schema();
    static std::string description();

    explicit JacobiCg(const ModelChoice& choice);

    double tolerance() const override { return controls_.tolerance; }
    long maxIterations() const { return controls_.maxIterations; }

private:
    void doSetMatrix(const SparseMatrixView& A) override;
    LinearSolveReport doSolve(const VectorView& b, MutableVectorView x) override;

    class Diagonal final : public linear::Preconditioner {
    public:
        explicit Diagonal(const std::vector<double>& inverse) : inverse_(inverse) {}
        void apply(const VectorView& r, MutableVectorView z) const override;

    private:
        const std::vector<double>& inverse_;
    };

    linear::SolverControls controls_;
    std::optional<SparseMatrixView> A_;
    std::vector<double> invDiag_; ///< 1 / A_ii
    linear::CgWorkspace work_;
};

} // namespace fvp::linearSolvers
