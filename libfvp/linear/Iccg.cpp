#include "libfvp/linear/Iccg.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::linearSolvers {

ParameterSchema Iccg::schema() {
    return linear::SolverControls::schema("IC(0)-preconditioned conjugate gradient (ICCG)", true);
}

std::string Iccg::description() {
    return "conjugate gradient preconditioned by the zero fill-in incomplete Cholesky "
           "factorisation IC(0), with a Manteuffel diagonal shift if a pivot is <= 0";
}

Iccg::Iccg(const ModelChoice& choice)
    : LinearSolver(choice), controls_(linear::SolverControls::read(choice, true)) {}

void Iccg::setMatrix(const SparseMatrix& A) {
    A_ = nullptr;
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    const auto n = static_cast<std::size_t>(A.rows());
    const double* v = A.valuePtr();
    const StorageIndex* outer = A.outerIndexPtr();
    const StorageIndex* inner = A.innerIndexPtr();

    // Lower triangle of A in compressed rows: count, prefix sum, fill in column order (so every
    // row comes out in ascending column order, its diagonal last).
    rowStart_.assign(n + 1, 0);
    for (std::size_t j = 0; j < n; ++j)
        for (StorageIndex p = outer[j]; p < outer[j + 1]; ++p)
            if (static_cast<std::size_t>(inner[p]) >= j)
                ++rowStart_[static_cast<std::size_t>(inner[p]) + 1];
    for (std::size_t i = 0; i < n; ++i)
        rowStart_[i + 1] += rowStart_[i];
    const auto nnz = static_cast<std::size_t>(rowStart_[n]);
    col_.resize(nnz);
    lowerA_.resize(nnz);
    val_.resize(nnz);
    cursor_.assign(rowStart_.begin(), rowStart_.end() - 1);
    for (std::size_t j = 0; j < n; ++j)
        for (StorageIndex p = outer[j]; p < outer[j + 1]; ++p) {
            const auto i = static_cast<std::size_t>(inner[p]);
            if (i < j)
                continue;
            const auto at = static_cast<std::size_t>(cursor_[i]++);
            col_[at] = static_cast<StorageIndex>(j);
            lowerA_[at] = v[p];
        }
    for (std::size_t i = 0; i < n; ++i) {
        const bool hasDiagonal = rowStart_[i + 1] > rowStart_[i] &&
                                 static_cast<std::size_t>(col_[rowStart_[i + 1] - 1]) == i;
        const double aii =
            hasDiagonal ? lowerA_[static_cast<std::size_t>(rowStart_[i + 1] - 1)] : 0.0;
        if (!(aii > 0.0))
            linear::throwNotPositiveDefinite(
                name(), static_cast<long>(i),
                fmt::format("diagonal entry A_ii = {} (an SPD matrix has A_ii > 0)", aii));
    }

    invDiag_.resize(n);
    mark_.resize(n);
    pos_.resize(n);
    double alpha = 0.0;
    int retries = 0;
    while (!factorise(alpha)) {
        if (retries == maxShiftRetries)
            linear::throwNotPositiveDefinite(
                name(), failedRow_,
                fmt::format("IC(0) pivot <= 0 even on A + {:g} diag(A)", alpha));
        alpha = retries == 0 ? firstShift : 2.0 * alpha;
        ++retries;
    }
    lastShift_ = alpha;
    if (alpha > 0.0)
        ++shiftCount_;
    A_ = &A;
}

bool Iccg::factorise(double alpha) {
    const std::size_t n = invDiag_.size();
    std::copy(lowerA_.begin(), lowerA_.end(), val_.begin());
    std::fill(mark_.begin(), mark_.end(), StorageIndex(-1));
    const double scale = 1.0 + alpha;
    for (std::size_t i = 0; i < n; ++i) {
        const auto begin = static_cast<std::size_t>(rowStart_[i]);
        const auto diag = static_cast<std::size_t>(rowStart_[i + 1]) - 1;
        // Where row i keeps column m (for the intersections with the rows k < i).
        for (std::size_t e = begin; e < diag; ++e) {
            mark_[static_cast<std::size_t>(col_[e])] = static_cast<StorageIndex>(i);
            pos_[static_cast<std::size_t>(col_[e])] = static_cast<StorageIndex>(e);
        }
        double d = scale * val_[diag];
        for (std::size_t e = begin; e < diag; ++e) {
            const auto k = static_cast<std::size_t>(col_[e]);
            double s = val_[e];
            const auto kEnd = static_cast<std::size_t>(rowStart_[k + 1]) - 1; // before L_kk
            for (auto f = static_cast<std::size_t>(rowStart_[k]); f < kEnd; ++f) {
                const auto m = static_cast<std::size_t>(col_[f]);
                if (mark_[m] == static_cast<StorageIndex>(i))
                    s -= val_[static_cast<std::size_t>(pos_[m])] * val_[f];
            }
            const double lik = s * invDiag_[k];
            val_[e] = lik;
            d -= lik * lik;
        }
        if (!(d > 0.0) || !std::isfinite(d)) {
            failedRow_ = static_cast<long>(i);
            return false;
        }
        val_[diag] = std::sqrt(d);
        invDiag_[i] = 1.0 / val_[diag];
    }
    failedRow_ = -1;
    return true;
}

void Iccg::Ic0::apply(const DenseVector& r, DenseVector& z) const {
    const std::size_t n = s_.invDiag_.size();
    const StorageIndex* rs = s_.rowStart_.data();
    const StorageIndex* col = s_.col_.data();
    const double* val = s_.val_.data();
    const double* inv = s_.invDiag_.data();
    double* y = z.data();
    // L y = r (rows in ascending order).
    for (std::size_t i = 0; i < n; ++i) {
        double s = r[static_cast<Eigen::Index>(i)];
        const auto end = static_cast<std::size_t>(rs[i + 1]) - 1;
        for (auto e = static_cast<std::size_t>(rs[i]); e < end; ++e)
            s -= val[e] * y[col[e]];
        y[i] = s * inv[i];
    }
    // L^T z = y, in place (rows in descending order, column-oriented on L^T).
    for (std::size_t i = n; i-- > 0;) {
        const double zi = y[i] * inv[i];
        y[i] = zi;
        const auto end = static_cast<std::size_t>(rs[i + 1]) - 1;
        for (auto e = static_cast<std::size_t>(rs[i]); e < end; ++e)
            y[col[e]] -= val[e] * zi;
    }
}

LinearSolveReport Iccg::solve(const DenseVector& b, DenseVector& x) {
    linear::prepareSolve(A_, b, x, name());
    const Ic0 preconditioner(*this);
    return linear::preconditionedCg(*A_, b, x, preconditioner, controls_.tolerance,
                                    controls_.maxIterations, work_);
}

Iccg::Factor Iccg::factor() const {
    FVP_CHECK(A_ != nullptr, InternalError("iccg: factor() before setMatrix()", "fvpLinearSolver"));
    const auto n = static_cast<Eigen::Index>(invDiag_.size());
    return Factor(n, n, static_cast<Eigen::Index>(val_.size()), rowStart_.data(), col_.data(),
                  val_.data());
}

} // namespace fvp::linearSolvers
