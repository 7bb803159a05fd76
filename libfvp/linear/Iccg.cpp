#include "libfvp/linear/Iccg.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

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
    s.integer("domains").defaultValue(1).min(1.0).max(2.0).doc(
        "2: number the unknowns as two halves and the separator between them (last), so "
        "that the two halves are factorised and substituted in parallel with the full "
        "IC(0) (no coupling dropped); results depend on this number, never on the thread "
        "count; needs blocks: 1");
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
      domains_(choice.coeffs ? choice.coeffs->integer("domains") : 1),
      reuseFactor_(choice.coeffs ? choice.coeffs->boolean("reuseFactor") : true) {
    if (blocks_ > 1 && domains_ > 1)
        throw InputError(fmt::format("iccg: blocks: {} and domains: {} together; the two ways "
                                     "of parallelising the factor exclude each other",
                                     blocks_, domains_),
                         choice.dict.location(),
                         "set one of them to 1 (domains: 2 keeps every coupling, blocks drops "
                         "those between blocks)");
}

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
    separatorStart_ = static_cast<StorageIndex>(n);
    perm_.clear();
    if (domains_ > 1)
        numberDomains(A);
    const bool permuted = !perm_.empty();
    const auto inFactor = [&](std::size_t i, std::size_t j) {
        return i >= j && rowBlock_[i] == rowBlock_[j];
    };
    // Row i (column j) of the factor is row (column) oldOf(i) of A.
    const auto oldOf = [&](std::size_t i) {
        return permuted ? static_cast<std::size_t>(perm_[i]) : i;
    };
    const auto newOf = [&](StorageIndex i) {
        return permuted ? static_cast<std::size_t>(invPerm_[static_cast<std::size_t>(i)])
                        : static_cast<std::size_t>(i);
    };

    // Lower triangle of A in compressed rows: count, prefix sum, fill in column order (so every
    // row comes out in ascending column order, its diagonal last).
    assignWithSlack(rowStart_, n + 1, StorageIndex{0});
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t jo = oldOf(j);
        for (StorageIndex p = outer[jo]; p < outer[jo + 1]; ++p) {
            const std::size_t i = newOf(inner[p]);
            if (inFactor(i, j))
                ++rowStart_[i + 1];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        rowStart_[i + 1] += rowStart_[i];
    const auto nnz = static_cast<std::size_t>(rowStart_[n]);
    resizeWithSlack(col_, nnz);
    resizeWithSlack(lowerA_, nnz);
    resizeWithSlack(val_, nnz);
    assignWithSlack(cursor_, rowStart_.begin(), rowStart_.end() - 1);
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t jo = oldOf(j);
        for (StorageIndex p = outer[jo]; p < outer[jo + 1]; ++p) {
            const std::size_t i = newOf(inner[p]);
            if (!inFactor(i, j))
                continue;
            const auto at = static_cast<std::size_t>(cursor_[i]++);
            col_[at] = static_cast<StorageIndex>(j);
            lowerA_[at] = v[p];
        }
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

    // The transpose's pattern: row k of L^T holds the rows i > k of L's column k, ascending.
    assignWithSlack(upperStart_, n + 1, StorageIndex{0});
    for (std::size_t i = 0; i < n; ++i)
        for (auto e = static_cast<std::size_t>(rowStart_[i]);
             e + 1 < static_cast<std::size_t>(rowStart_[i + 1]); ++e)
            ++upperStart_[static_cast<std::size_t>(col_[e]) + 1];
    for (std::size_t i = 0; i < n; ++i)
        upperStart_[i + 1] += upperStart_[i];
    resizeWithSlack(upperCol_, static_cast<std::size_t>(upperStart_[n]));
    resizeWithSlack(upperFrom_, upperCol_.size());
    assignWithSlack(cursor_, upperStart_.begin(), upperStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
        for (auto e = static_cast<std::size_t>(rowStart_[i]);
             e + 1 < static_cast<std::size_t>(rowStart_[i + 1]); ++e) {
            const auto at = static_cast<std::size_t>(cursor_[static_cast<std::size_t>(col_[e])]++);
            upperCol_[at] = static_cast<StorageIndex>(i);
            upperFrom_[at] = static_cast<StorageIndex>(e);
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
    resizeWithSlack(upperVal_, upperFrom_.size());
    for (std::size_t a = 0; a < upperFrom_.size(); ++a)
        upperVal_[a] = val_[static_cast<std::size_t>(upperFrom_[a])];
    lastShift_ = alpha;
    if (alpha > 0.0)
        ++shiftCount_;
    countSetup();
    A_.emplace(A);
}

void Iccg::numberDomains(const SparseMatrixView& A) {
    const auto n = static_cast<std::size_t>(A.rows());
    if (n < minDomainRows)
        return; // too small to pay for two threads: one range, the identity numbering
    const StorageIndex* outer = A.outerIndexPtr();
    const StorageIndex* inner = A.innerIndexPtr();
    // Rows below the cut that couple to a row at or above it form the separator; the rest of
    // those below (first half) and those above (second half) then never couple. The cut is
    // moved once so that the halves are of equal size.
    std::vector<std::uint8_t>& separator = separatorMark_;
    std::size_t cut = n / 2;
    std::size_t separators = 0;
    for (int pass = 0; pass < 2; ++pass) {
        separator.assign(n, 0);
        separators = 0;
        for (std::size_t i = 0; i < cut; ++i)
            for (StorageIndex p = outer[i]; p < outer[i + 1]; ++p)
                if (static_cast<std::size_t>(inner[p]) >= cut) {
                    separator[i] = 1;
                    ++separators;
                    break;
                }
        if (pass == 0)
            cut = std::min(n - 1, (n + separators) / 2);
    }
    if (separators == 0 || 2 * separators > n)
        return; // no coupling to cut, or no two halves to speak of
    perm_.resize(n);
    invPerm_.resize(n);
    std::size_t next = 0;
    for (std::size_t i = 0; i < cut; ++i)
        if (!separator[i])
            perm_[next++] = static_cast<StorageIndex>(i);
    const std::size_t firstHalf = next;
    for (std::size_t i = cut; i < n; ++i)
        perm_[next++] = static_cast<StorageIndex>(i);
    const std::size_t halves = next;
    for (std::size_t i = 0; i < cut; ++i)
        if (separator[i])
            perm_[next++] = static_cast<StorageIndex>(i);
    for (std::size_t k = 0; k < n; ++k)
        invPerm_[static_cast<std::size_t>(perm_[k])] = static_cast<StorageIndex>(k);
    blockStart_ = {0, static_cast<StorageIndex>(firstHalf), static_cast<StorageIndex>(halves)};
    separatorStart_ = static_cast<StorageIndex>(halves);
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
    // The separator of domains: 2, after both halves (its rows read theirs).
    failedRow_ = factoriseRows(alpha, static_cast<std::size_t>(separatorStart_), invDiag_.size());
    return failedRow_ < 0;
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
    const auto nBlocks = static_cast<long>(start.size()) - 1;
    const std::size_t n = s_.invDiag_.size();
    const auto separator = static_cast<std::size_t>(s_.separatorStart_);
    const bool fvpParallel = nBlocks > 1 && useThreads(static_cast<long>(n));
    // With domains: 2 the factor is that of P A P^T: y = P r, solve, z = P^T y. Else the
    // substitutions run in place on z.
    const bool permuted = !s_.perm_.empty();
    double* y = z.data();
    if (permuted) {
        resizeWithSlack(s_.permuted_, n);
        y = s_.permuted_.data();
        for (std::size_t k = 0; k < n; ++k)
            y[k] = r[static_cast<Eigen::Index>(s_.perm_[k])];
    } else {
        z = r;
    }
    const auto range = [&](long b) {
        return std::pair{static_cast<std::size_t>(start[static_cast<std::size_t>(b)]),
                         static_cast<std::size_t>(start[static_cast<std::size_t>(b) + 1])};
    };
    if (separator == n) {
        // Blocks only (or one range): each block's two substitutions on its own.
        parallelFor(nBlocks, fvpParallel, [&](long b) {
            const auto [first, last] = range(b);
            forward(y, first, last);
            backward(y, first, last);
        });
    } else {
        // The halves, then the separator, which reads both; backwards in the reverse order.
        parallelFor(nBlocks, fvpParallel, [&](long b) {
            const auto [first, last] = range(b);
            forward(y, first, last);
        });
        forward(y, separator, n);
        backward(y, separator, n);
        parallelFor(nBlocks, fvpParallel, [&](long b) {
            const auto [first, last] = range(b);
            backward(y, first, last);
        });
    }
    if (permuted)
        for (std::size_t k = 0; k < n; ++k)
            z[static_cast<Eigen::Index>(s_.perm_[k])] = y[k];
}

void Iccg::Ic0::forward(double* y, std::size_t first, std::size_t last) const {
    const StorageIndex* rs = s_.rowStart_.data();
    const StorageIndex* col = s_.col_.data();
    const double* val = s_.val_.data();
    const double* inv = s_.invDiag_.data();
    // L y = r in place (rows in ascending order; a row references earlier rows of its block or
    // half, and the separator's rows any row before them). Four partial sums per row, as in
    // linear::multiply: the latest y (the row's last columns) then waits for the previous row
    // only at the end of the row.
    for (std::size_t i = first; i < last; ++i)
        y[i] = (y[i] - linear::gatherDot(val, col, y, static_cast<std::size_t>(rs[i]),
                                         static_cast<std::size_t>(rs[i + 1]) - 1)) *
               inv[i];
}

void Iccg::Ic0::backward(double* y, std::size_t first, std::size_t last) const {
    // L^T z = y, in place (rows in descending order, gathered from L^T's rows).
    const StorageIndex* us = s_.upperStart_.data();
    const StorageIndex* ucol = s_.upperCol_.data();
    const double* uval = s_.upperVal_.data();
    const double* inv = s_.invDiag_.data();
    for (std::size_t i = last; i-- > first;)
        y[i] = (y[i] - linear::gatherDot(uval, ucol, y, static_cast<std::size_t>(us[i]),
                                         static_cast<std::size_t>(us[i + 1]))) *
               inv[i];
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
