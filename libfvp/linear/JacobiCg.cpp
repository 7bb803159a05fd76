#include "libfvp/linear/JacobiCg.hpp"

#include <fmt/format.h>

namespace fvp::linearSolvers {

ParameterSchema JacobiCg::schema() {
    return linear::SolverControls::schema("Jacobi (diagonally) preconditioned conjugate gradient",
                                          true);
}

std::string JacobiCg::description() {
    return "conjugate gradient preconditioned by the diagonal of the matrix (Jacobi)";
}

JacobiCg::JacobiCg(const ModelChoice& choice)
    : LinearSolver(choice), controls_(linear::SolverControls::read(choice, true)) {}

void JacobiCg::setMatrix(const SparseMatrix& A) {
    A_ = nullptr;
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    const Eigen::Index n = A.rows();
    if (invDiag_.size() != n)
        invDiag_.resize(n);
    const double* v = A.valuePtr();
    const auto* outer = A.outerIndexPtr();
    const auto* inner = A.innerIndexPtr();
    for (Eigen::Index j = 0; j < n; ++j) {
        double ajj = 0.0;
        for (auto p = outer[j]; p < outer[j + 1]; ++p)
            if (inner[p] == j)
                ajj = v[p];
        if (!(ajj > 0.0))
            linear::throwNotPositiveDefinite(
                name(), static_cast<long>(j),
                fmt::format("diagonal entry A_ii = {} (an SPD matrix has A_ii > 0)", ajj));
        invDiag_[j] = 1.0 / ajj;
    }
    A_ = &A;
}

void JacobiCg::Diagonal::apply(const DenseVector& r, DenseVector& z) const {
    const Eigen::Index n = r.size();
    for (Eigen::Index i = 0; i < n; ++i)
        z[i] = inverse_[i] * r[i];
}

LinearSolveReport JacobiCg::solve(const DenseVector& b, DenseVector& x) {
    linear::prepareSolve(A_, b, x, name());
    const Diagonal preconditioner(invDiag_);
    return linear::preconditionedCg(*A_, b, x, preconditioner, controls_.tolerance,
                                    controls_.maxIterations, work_);
}

} // namespace fvp::linearSolvers
