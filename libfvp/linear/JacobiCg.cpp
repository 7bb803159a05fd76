#include "libfvp/linear/JacobiCg.hpp"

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
    linear::positiveDiagonal(A, name(), invDiag_);
    invDiag_ = invDiag_.cwiseInverse();
    countSetup();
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
