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

void JacobiCg::doSetMatrix(const SparseMatrixView& A) {
    A_.reset();
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    linear::positiveDiagonal(A, name(), invDiag_);
    for (double& d : invDiag_)
        d = 1.0 / d;
    countSetup();
    A_.emplace(A);
}

void JacobiCg::Diagonal::apply(const VectorView& r, MutableVectorView z) const {
    const Eigen::Index n = r.size();
    for (Eigen::Index i = 0; i < n; ++i)
        z[i] = inverse_[static_cast<std::size_t>(i)] * r[i];
}

LinearSolveReport JacobiCg::doSolve(const VectorView& b, MutableVectorView x) {
    linear::prepareSolve(A_, b, x, name());
    const Diagonal preconditioner(invDiag_);
    return linear::preconditionedCg(*A_, b, x, preconditioner, controls_.tolerance,
                                    controls_.maxIterations, work_);
}

} // namespace fvp::linearSolvers
