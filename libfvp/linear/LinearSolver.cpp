#include "libfvp/linear/LinearSolver.hpp"

#include "libcore/config/Dictionary.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvp {

void CompressedMatrix::resize(Index rows, Index cols) {
    rows_ = rows;
    cols_ = cols;
    assignWithSlack(outer_, static_cast<std::size_t>(cols) + 1, StorageIndex{0});
    inner_.clear();
    value_.clear();
}

void CompressedMatrix::resizeNonZeros(Index nnz) {
    resizeWithSlack(inner_, static_cast<std::size_t>(nnz));
    resizeWithSlack(value_, static_cast<std::size_t>(nnz));
}

SparseMatrixView CompressedMatrix::view() const {
    return SparseMatrixView(rows_, cols_, nonZeros(), outer_.data(), inner_.data(), value_.data());
}

void LinearSolver::setMatrix(const SparseMatrix& A) {
    linear::checkMatrix(A, name());
    doSetMatrix(linear::view(A));
}

void LinearSolver::updateMatrix(const SparseMatrix& A) {
    linear::checkMatrix(A, name());
    doUpdateMatrix(linear::view(A));
}

LinearSolveReport LinearSolver::solve(const DenseVector& b, DenseVector& x) {
    if (x.size() == 0 && b.size() > 0)
        x.setZero(b.size());
    return doSolve(VectorView(b), MutableVectorView(x));
}

} // namespace fvp

namespace fvp::linear {

SparseMatrixView view(const SparseMatrix& A) {
    return SparseMatrixView(A.rows(), A.cols(), A.nonZeros(), A.outerIndexPtr(), A.innerIndexPtr(),
                            A.valuePtr());
}

Eigen::Map<DenseVector> mapResized(std::vector<double>& v, std::size_t n) {
    resizeWithSlack(v, n);
    return Eigen::Map<DenseVector>(v.data(), static_cast<Eigen::Index>(n));
}

ParameterSchema SolverControls::schema(const std::string& title, bool iterative) {
    ParameterSchema s(title);
    // Relative residual: dimensionless, shown as "-" like every ratio in the reference.
    s.real("tolerance")
        .defaultValue(1.0e-9)
        .min(0.0, false)
        .max(1.0, false)
        .doc("relative residual ||b - A x||_2 / ||b||_2 at which the solve has converged");
    if (iterative)
        s.integer("maxIterations")
            .defaultValue(2000)
            .min(1.0)
            .doc("iterations after which the solve stops and reports non-convergence");
    return s;
}

SolverControls SolverControls::read(const ModelChoice& choice, bool iterative) {
    SolverControls c;
    const auto take = [&](const ParameterValues& p) {
        c.tolerance = p.real("tolerance");
        if (iterative)
            c.maxIterations = static_cast<long>(p.integer("maxIterations"));
    };
    if (choice.coeffs) {
        take(*choice.coeffs);
    } else {
        const ParameterSchema s = schema(choice.type, iterative);
        take(s.read(Dictionary()));
    }
    return c;
}

void checkMatrix(const SparseMatrixView& A, const std::string& solver) {
    FVP_CHECK(A.rows() == A.cols(),
              InternalError(fmt::format("linear solver '{}' was given a {} x {} matrix", solver,
                                        A.rows(), A.cols()),
                            "fvpLinearSolver", "the system matrix must be square"));
}

void checkMatrix(const SparseMatrix& A, const std::string& solver) {
    FVP_CHECK(A.rows() == A.cols(),
              InternalError(fmt::format("linear solver '{}' was given a {} x {} matrix", solver,
                                        A.rows(), A.cols()),
                            "fvpLinearSolver", "the system matrix must be square"));
    FVP_CHECK(
        A.isCompressed(),
        InternalError(fmt::format("linear solver '{}' was given an uncompressed matrix", solver),
                      "fvpLinearSolver", "call makeCompressed() after assembly"));
}

void requireFinite(const SparseMatrixView& A, const std::string& solver) {
    const double* v = A.valuePtr();
    const auto* outer = A.outerIndexPtr();
    const auto* inner = A.innerIndexPtr();
    // x - x is 0 for a finite x and NaN otherwise: one branch-free (vectorised) pass finds
    // whether there is anything to report; the search for the entry runs only then.
    const auto nnz = static_cast<std::size_t>(A.nonZeros());
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t q = 0;
    for (; q + 4 <= nnz; q += 4) {
        s0 += v[q] - v[q];
        s1 += v[q + 1] - v[q + 1];
        s2 += v[q + 2] - v[q + 2];
        s3 += v[q + 3] - v[q + 3];
    }
    for (; q < nnz; ++q)
        s0 += v[q] - v[q];
    if (s0 + s1 + s2 + s3 == 0.0)
        return;
    for (Eigen::Index j = 0; j < A.outerSize(); ++j)
        for (auto p = outer[j]; p < outer[j + 1]; ++p)
            if (!std::isfinite(v[p]))
                throw NumericalError(
                    fmt::format("matrix entry ({}, {}) is {}", inner[p], j, v[p]),
                    fmt::format("linear solver '{}'", solver), -1,
                    std::numeric_limits<double>::quiet_NaN(),
                    "a non-finite coefficient comes from the assembly (a NaN density, "
                    "viscosity or pair distance)");
}

void throwNotPositiveDefinite(const std::string& solver, long row, const std::string& detail) {
    throw NumericalError(fmt::format("the matrix is not positive definite: {}", detail),
                         fmt::format("linear solver '{}', row {}", solver, row), -1,
                         std::numeric_limits<double>::quiet_NaN(),
                         "the pressure and viscous systems are SPD (METHOD §4.1, §4.3): a "
                         "fluid region without free surface makes the PPE singular (enable "
                         "ppe.compressibility); else the assembly is wrong");
}

void positiveDiagonal(const SparseMatrixView& A, const std::string& solver,
                      std::vector<double>& diagonal) {
    const Eigen::Index n = A.rows();
    diagonal.resize(static_cast<std::size_t>(n));
    const double* v = A.valuePtr();
    const auto* outer = A.outerIndexPtr();
    const auto* inner = A.innerIndexPtr();
    for (Eigen::Index j = 0; j < n; ++j) {
        // Rows ascending within a column (compressed storage): search, do not scan.
        const auto* first = inner + outer[j];
        const auto* last = inner + outer[j + 1];
        const auto* at = std::lower_bound(first, last, static_cast<int>(j));
        if (at == last || *at != j) // not sorted after all (a hand-made matrix): scan
            at = std::find(first, last, static_cast<int>(j));
        const double ajj = at != last ? v[at - inner] : 0.0;
        if (!(ajj > 0.0))
            throwNotPositiveDefinite(
                solver, static_cast<long>(j),
                fmt::format("diagonal entry A_ii = {} (an SPD matrix has A_ii > 0)", ajj));
        diagonal[static_cast<std::size_t>(j)] = ajj;
    }
}

bool trivialSolve(const VectorView& b, MutableVectorView x, LinearSolveReport& report,
                  double& bNorm) {
    report = LinearSolveReport{};
    bNorm = 0.0;
    if (b.size() == 0) {
        report.converged = true;
        return true;
    }
    bNorm = norm(b);
    if (bNorm == 0.0) {
        x.setZero();
        report.converged = true;
        return true;
    }
    return false;
}

void prepareSolve(const std::optional<SparseMatrixView>& A, const VectorView& b,
                  const VectorView& x, const std::string& solver) {
    FVP_CHECK(A.has_value(),
              InternalError(fmt::format("linear solver '{}': solve() without a matrix (setMatrix() "
                                        "not called, or it threw)",
                                        solver),
                            "fvpLinearSolver"));
    FVP_CHECK(b.size() == A->rows(),
              InternalError(fmt::format("linear solver '{}': right-hand side of size {} for a "
                                        "matrix of size {}",
                                        solver, b.size(), A->rows()),
                            "fvpLinearSolver"));
    FVP_CHECK(x.size() == b.size(),
              InternalError(fmt::format("linear solver '{}': initial guess of size {} for a "
                                        "system of size {}",
                                        solver, x.size(), b.size()),
                            "fvpLinearSolver"));
}

double dot(const VectorView& a, const VectorView& b) {
    const Eigen::Index n = a.size();
    const double* x = a.data();
    const double* y = b.data();
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    Eigen::Index i = 0;
    for (; i + 4 <= n; i += 4) {
        s0 += x[i] * y[i];
        s1 += x[i + 1] * y[i + 1];
        s2 += x[i + 2] * y[i + 2];
        s3 += x[i + 3] * y[i + 3];
    }
    for (; i < n; ++i)
        s0 += x[i] * y[i];
    return (s0 + s1) + (s2 + s3);
}

double norm(const VectorView& v) {
    return std::sqrt(dot(v, v));
}

void multiply(const SparseMatrixView& A, const VectorView& x, MutableVectorView y) {
    // A is symmetric in full storage: row i of A is its column i, so y_i is a gather over the
    // column. Each y_i is summed by one thread in a fixed order, whatever the thread count.
    const Eigen::Index n = A.outerSize();
    FVP_ASSERT(y.size() == A.rows() && x.size() == A.cols());
    const double* v = A.valuePtr();
    const auto* outer = A.outerIndexPtr();
    const auto* inner = A.innerIndexPtr();
    const double* in = x.data();
    double* out = y.data();
    const bool fvpParallel = useThreads(static_cast<long>(n));
    parallelFor(n, fvpParallel, [&](Eigen::Index i) {
        out[i] = gatherDot(v, inner, in, static_cast<std::size_t>(outer[i]),
                           static_cast<std::size_t>(outer[i + 1]));
    });
}

double residual(const SparseMatrixView& A, const VectorView& b, const VectorView& x,
                MutableVectorView r) {
    multiply(A, x, r);
    const Eigen::Index n = b.size();
    for (Eigen::Index i = 0; i < n; ++i)
        r[i] = b[i] - r[i];
    return norm(r);
}

LinearSolveReport preconditionedCg(const SparseMatrixView& A, const VectorView& b,
                                   MutableVectorView x, const Preconditioner& M, double tolerance,
                                   long maxIterations, CgWorkspace& w) {
    LinearSolveReport report;
    const Eigen::Index n = b.size();
    if (n == 0) {
        report.converged = true;
        return report;
    }
    const double bNorm = norm(b);
    if (bNorm == 0.0) {
        x.setZero();
        report.converged = true;
        return report;
    }
    const auto size = static_cast<std::size_t>(n);
    Eigen::Map<DenseVector> r = mapResized(w.r, size);
    Eigen::Map<DenseVector> z = mapResized(w.z, size);
    Eigen::Map<DenseVector> p = mapResized(w.p, size);
    Eigen::Map<DenseVector> q = mapResized(w.q, size);

    const double target = tolerance * bNorm;
    const bool fvpParallel = useThreads(static_cast<long>(n)); // the element-wise updates
    double rNorm = residual(A, b, x, r);                       // true residual
    bool rIsTrue = true;
    long it = 0;
    if (std::isfinite(rNorm) && rNorm > target) {
        M.apply(r, z);
        p = z;
        double rz = dot(r, z);
        while (it < maxIterations) {
            if (!(rz > 0.0) || !std::isfinite(rz))
                break; // preconditioner not positive definite (or r = 0 in exact arithmetic)
            multiply(A, p, q);
            const double pq = dot(p, q);
            if (!(pq > 0.0) || !std::isfinite(pq))
                break; // A is not positive definite along p
            const double alpha = rz / pq;
            parallelFor(n, fvpParallel, [&](Eigen::Index i) {
                x[i] += alpha * p[i];
                r[i] -= alpha * q[i];
            });
            ++it;
            rNorm = norm(r);
            rIsTrue = false;
            if (!std::isfinite(rNorm))
                break;
            if (rNorm <= target) {
                // The recursive residual drifts from b - A x; only the true one counts.
                rNorm = residual(A, b, x, r);
                rIsTrue = true;
                if (rNorm <= target || !std::isfinite(rNorm))
                    break;
                M.apply(r, z); // restart from the true residual
                p = z;
                rz = dot(r, z);
                continue;
            }
            M.apply(r, z);
            const double rzNew = dot(r, z);
            const double beta = rzNew / rz;
            rz = rzNew;
            parallelFor(n, fvpParallel, [&](Eigen::Index i) { p[i] = z[i] + beta * p[i]; });
        }
    }
    if (!rIsTrue)
        rNorm = residual(A, b, x, r);
    report.iterations = it;
    report.residual = rNorm / bNorm;
    report.converged = report.residual <= tolerance; // false for NaN
    return report;
}

} // namespace fvp::linear
