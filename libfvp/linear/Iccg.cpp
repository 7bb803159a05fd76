#include "libfvp/linear/Iccg.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::linearSolvers {

ParameterSchema Iccg::schema() {
    ParameterSchema s =
        linear::SolverControls::schema("IC(0)-preconditioned conjugate gradient (ICCG)", true);
    s.integer("blocks")
        .defaultValue(1)
        .min(1.0)
        .max(static_cast<double>(maxBlocks))
        .doc("diagonal blocks of the factorisation (block-Jacobi IC(0)), factorised and applied "
             "in parallel; results depend on this number, never on the thread count");
    s.boolean("reuseFactor")
        .defaultValue(true)
        .doc("keep the factor of a step's first PISO corrector for its other correctors when "
             "the unknowns are the same (fewer factorisations, a few more iterations); false "
             "refactorises at every corrector");
    return s;
}

std::string Iccg::description() {
    return "conjugate gradient preconditioned by the zero fill-in incomplete Cholesky "
           "factorisation IC(0), with a Manteuffel diagonal shift if a pivot is <= 0";
}

Iccg::Iccg(const ModelChoice& choice)
    : LinearSolver(choice), controls_(linear::SolverControls::read(choice, true)),
      blocks_(choice.coeffs ? choice.coeffs->integer("blocks") : 1),
      reuseFactor_(choice.coeffs ? choice.coeffs->boolean("reuseFactor") : true) {}

void Iccg::doUpdateMatrix(const SparseMatrixView& A) {
    if (!reuseFactor_ || !A_ || A.rows() != static_cast<Eigen::Index>(invDiag_.size())) {
        doSetMatrix(A);
        return;
    }
    A_.reset();
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    A_.emplace(A);
}

void Iccg::doSetMatrix(const SparseMatrixView& A) {
    A_.reset();
    linear::checkMatrix(A, name());
    linear::requireFinite(A, name());
    const auto n = static_cast<std::size_t>(A.rows());
    const double* v = A.valuePtr();
    const StorageIndex* outer = A.outerIndexPtr();
    const StorageIndex* inner = A.innerIndexPtr();

    // Contiguous row blocks of (almost) equal size; couplings between blocks are dropped from
    // the factor, so that each block is factorised and substituted on its own.
    const std::size_t nBlocks =
        std::max<std::size_t>(1, std::min(static_cast<std::size_t>(blocks_), n));
    blockStart_.resize(nBlocks + 1);
    for (std::size_t b = 0; b <= nBlocks; ++b)
        blockStart_[b] = static_cast<StorageIndex>(b * n / nBlocks);
    resizeWithSlack(rowBlock_, n);
    for (std::size_t b = 0; b < nBlocks; ++b)
        std::fill(rowBlock_.begin() + blockStart_[b], rowBlock_.begin() + blockStart_[b + 1],
                  static_cast<StorageIndex>(b));
    const auto inFactor = [&](std::size_t i, std::size_t j) {
        return i >= j && rowBlock_[i] == rowBlock_[j];
    };

    // Lower triangle of A in compressed rows: count, prefix sum, fill in column order (so every
    // row comes out in ascending column order, its diagonal last).
    assignWithSlack(rowStart_, n + 1, StorageIndex{0});
    for (std::size_t j = 0; j < n; ++j)
        for (StorageIndex p = outer[j]; p < outer[j + 1]; ++p)
            if (inFactor(static_cast<std::size_t>(inner[p]), j))
                ++rowStart_[static_cast<std::size_t>(inner[p]) + 1];
    for (std::size_t i = 0; i < n; ++i)
        rowStart_[i + 1] += rowStart_[i];
    const auto nnz = static_cast<std::size_t>(rowStart_[n]);
    resizeWithSlack(col_, nnz);
    resizeWithSlack(lowerA_, nnz);
    resizeWithSlack(val_, nnz);
    assignWithSlack(cursor_, rowStart_.begin(), rowStart_.end() - 1);
    for (std::size_t j = 0; j < n; ++j)
        for (StorageIndex p = outer[j]; p < outer[j + 1]; ++p) {
            const auto i = static_cast<std::size_t>(inner[p]);
            if (!inFactor(i, j))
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

    resizeWithSlack(invDiag_, n);
    resizeWithSlack(mark_, n);
    resizeWithSlack(pos_, n);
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
    countSetup();
    A_.emplace(A);
}

bool Iccg::factorise(double alpha) {
    std::copy(lowerA_.begin(), lowerA_.end(), val_.begin());
    std::fill(mark_.begin(), mark_.end(), StorageIndex(-1));
    const std::size_t nBlocks = blockStart_.size() - 1;
    failedInBlock_.assign(nBlocks, -1);
    // Blocks touch disjoint rows and columns of val_, invDiag_, mark_ and pos_.
    const bool fvpParallel = nBlocks > 1 && useThreads(static_cast<long>(invDiag_.size()));
    parallelFor(static_cast<long>(nBlocks), fvpParallel, [&](long b) {
        failedInBlock_[static_cast<std::size_t>(b)] =
            factoriseRows(alpha, static_cast<std::size_t>(blockStart_[static_cast<std::size_t>(b)]),
                          static_cast<std::size_t>(blockStart_[static_cast<std::size_t>(b) + 1]));
    });
    failedRow_ = -1;
    for (const long row : failedInBlock_) // the first failure in row order
        if (row >= 0) {
            failedRow_ = row;
            return false;
        }
    return true;
}

long Iccg::factoriseRows(double alpha, std::size_t first, std::size_t last) {
    const double scale = 1.0 + alpha;
    for (std::size_t i = first; i < last; ++i) {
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
        if (!(d > 0.0) || !std::isfinite(d))
            return static_cast<long>(i);
        val_[diag] = std::sqrt(d);
        invDiag_[i] = 1.0 / val_[diag];
    }
    return -1;
}

void Iccg::Ic0::apply(const VectorView& r, MutableVectorView z) const {
    const auto& start = s_.blockStart_;
    const std::size_t nBlocks = start.size() - 1;
    const bool fvpParallel = nBlocks > 1 && useThreads(static_cast<long>(s_.invDiag_.size()));
    parallelFor(static_cast<long>(nBlocks), fvpParallel, [&](long b) {
        substitute(r, z, static_cast<std::size_t>(start[static_cast<std::size_t>(b)]),
                   static_cast<std::size_t>(start[static_cast<std::size_t>(b) + 1]));
    });
}

void Iccg::Ic0::substitute(const VectorView& r, MutableVectorView z, std::size_t first,
                           std::size_t last) const {
    const StorageIndex* rs = s_.rowStart_.data();
    const StorageIndex* col = s_.col_.data();
    const double* val = s_.val_.data();
    const double* inv = s_.invDiag_.data();
    double* y = z.data();
    // L y = r (rows in ascending order; a block's rows reference only its own columns).
    for (std::size_t i = first; i < last; ++i) {
        double s = r[static_cast<Eigen::Index>(i)];
        const auto end = static_cast<std::size_t>(rs[i + 1]) - 1;
        for (auto e = static_cast<std::size_t>(rs[i]); e < end; ++e)
            s -= val[e] * y[col[e]];
        y[i] = s * inv[i];
    }
    // L^T z = y, in place (rows in descending order, column-oriented on L^T).
    for (std::size_t i = last; i-- > first;) {
        const double zi = y[i] * inv[i];
        y[i] = zi;
        const auto end = static_cast<std::size_t>(rs[i + 1]) - 1;
        for (auto e = static_cast<std::size_t>(rs[i]); e < end; ++e)
            y[col[e]] -= val[e] * zi;
    }
}

LinearSolveReport Iccg::doSolve(const VectorView& b, MutableVectorView x) {
    linear::prepareSolve(A_, b, x, name());
    const Ic0 preconditioner(*this);
    return linear::preconditionedCg(*A_, b, x, preconditioner, controls_.tolerance,
                                    controls_.maxIterations, work_);
}

Iccg::Factor Iccg::factor() const {
    FVP_CHECK(A_.has_value(),
              InternalError("iccg: factor() before setMatrix()", "fvpLinearSolver"));
    const auto n = static_cast<Eigen::Index>(invDiag_.size());
    return Factor(n, n, static_cast<Eigen::Index>(val_.size()), rowStart_.data(), col_.data(),
                  val_.data());
}

} // namespace fvp::linearSolvers
