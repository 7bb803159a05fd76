// iccg: conjugate gradient preconditioned by the incomplete Cholesky factorisation IC(0), the
// solver of the paper [Z09] for the pressure Poisson equation (METHOD §4.1) and of the implicit
// viscous system (METHOD §4.3).
//
// Algorithm
//   setMatrix(A): the factor L is lower triangular with exactly the sparsity of the lower
//   triangle of A (zero fill-in) and L L^T = A on that pattern (Meijerink & van der Vorst 1977).
//   It is computed row by row (row i only reads rows k < i, in ascending column order):
//
//       L_ik = (a_ik - sum_{m < k} L_im L_km) / L_kk        for k < i, (i, k) in pattern(A)
//       L_ii = sqrt(a_ii - sum_{k < i} L_ik^2)
//
//   For an M-matrix (the PPE with eliminated Dirichlet columns, METHOD §4.1; the viscous matrix,
//   §4.3) every pivot is positive. If a pivot is <= 0 (A not an M-matrix, or not positive
//   definite), the factorisation is restarted on A + alpha diag(A) with alpha = 1e-3, 2e-3,
//   4e-3, ... until every pivot is positive (Manteuffel 1980); the preconditioner then belongs
//   to the shifted matrix while CG still solves A x = b. lastShift() reports the alpha of the
//   last factorisation (0: none needed), shiftCount() how many factorisations needed one. A
//   diagonal entry a_ii <= 0 cannot be shifted away: NumericalError naming the row.
//
//   blocks = B > 1 (block-Jacobi IC(0)): the rows are cut into B contiguous blocks of equal
//   size and the entries of A that couple two blocks are left out of the factor, so that
//   M = blockdiag(L_b L_b^T). Each block is factorised and substituted on its own, the blocks in
//   parallel. CG still solves A x = b; the preconditioner is weaker at the cuts (a few more
//   iterations). The blocks depend on B only, never on the thread count.
//
//   domains = 2 (nested dissection with one separator, for two threads): the rows below the
//   middle that couple to a row above it are the separator; the unknowns are renumbered as
//   [the rest of the lower half | the upper half | the separator], P A P^T. The two halves do
//   not couple, so their rows are factorised and substituted in parallel, the separator's (a
//   few per cent of the rows, reading both halves) after them, on one thread; every entry of A
//   stays in the factor (L L^T = P A P^T on A's pattern), so the preconditioner loses nothing
//   at the cut, unlike blocks, and needs a few per cent more iterations than the band
//   numbering alone. The numbering is a function of A's pattern only; matrices below 256 rows
//   keep one range. blocks and domains exclude each other.
//
//   solve(b, x): preconditioned CG from the initial guess x (linear::preconditionedCg), with
//   M^-1 r = L^-T L^-1 r by a forward and a backward substitution. Every row is computed in a
//   fixed order by one thread: x is bitwise the same for any OpenMP thread count. The true
//   relative residual ||b - A x||_2 / ||b||_2 is reported.
//
//   reuseFactor = true: updateMatrix(A) (the next PISO corrector, same unknowns) keeps the
//   factor of the last setMatrix and CG runs on the new A with it. The matrices of a step's
//   correctors differ only by the particles' displacement within the step, so the old factor
//   stays a good preconditioner: a few more iterations, two factorisations fewer per step.
//   The factor is rebuilt at every step's first corrector (setMatrix), so a restarted run
//   makes the same choices as an unbroken one.
//
//   Cost: the factorisation is O(sum_i sum_{k in row i} (len_i + len_k)); one iteration is one
//   product with A, two triangular solves and three inner products, O(nnz(A)).
//
// Usage (system/fvpSolution.yaml)
//     pressure:
//       type: iccg
//       iccg: { tolerance: 1e-9, maxIterations: 2000, blocks: 1, domains: 1, reuseFactor: true }
//
// Parameters
//     tolerance      -  default 1e-9, in (0, 1)  relative residual ||b - A x||_2 / ||b||_2
//     maxIterations  -  default 2000, >= 1       CG iterations before non-convergence is reported
//     blocks         -  default 1, 1..64         diagonal blocks of the factor (parallel)
//     domains        -  default 1, 1..2          two halves and a separator (parallel, exact)
//     reuseFactor    -  default true             keep the factor over a step's correctors
//
// References
//   J. A. Meijerink, H. A. van der Vorst, Math. Comp. 31 (1977) 148-162 (IC(0), M-matrices).
//   T. A. Manteuffel, Math. Comp. 34 (1980) 473-497 (shifted incomplete Cholesky).
//   M. R. Hestenes, E. Stiefel, J. Res. Nat. Bur. Standards 49 (1952) 409-436 (CG).
//   Y. Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., SIAM (2003), §12.2
//   (block-Jacobi preconditioners), §3.3.3 and §12.4 (nested dissection, multicolour and
//   domain orderings for parallel ILU).
//   A. George, SIAM J. Numer. Anal. 10 (1973) 345-363 (nested dissection).
//   S. Zhang et al., J. Comput. Phys. 228 (2009) 2552-2565 (ICCG for the PPE).
#pragma once

#include "libfvp/linear/LinearSolver.hpp"

#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace fvp::linearSolvers {

class Iccg final : public LinearSolver {
public:
    using StorageIndex = SparseMatrix::StorageIndex;
    /// The IC(0) factor L: lower triangular, compressed rows.
    using Factor = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, StorageIndex>>;

    /// First diagonal shift alpha of a failed factorisation; doubled at each retry.
    static constexpr double firstShift = 1.0e-3;
    /// Retries before giving up (alpha = 1e-3 * 2^59 ~ 6e14 makes any matrix with a positive
    /// diagonal strictly diagonally dominant long before).
    static constexpr int maxShiftRetries = 60;
    /// Most diagonal blocks of the factor (far more than the cores of the machines in view).
    static constexpr long maxBlocks = 64;
    /// Fewest rows that domains: 2 splits (below, one range: not worth two threads).
    static constexpr std::size_t minDomainRows = 256;

    static ParameterSchema schema();
    static std::string description();

    explicit Iccg(const ModelChoice& choice);

    double tolerance() const override { return controls_.tolerance; }
    long maxIterations() const { return controls_.maxIterations; }

    /// alpha of the last factorisation (L L^T ~ A + alpha diag(A)); 0 when no shift was needed.
    double lastShift() const { return lastShift_; }
    /// Number of factorisations since construction that needed a shift.
    long shiftCount() const { return shiftCount_; }
    /// The factor of the last setMatrix (valid until the next one; updateMatrix keeps it), of
    /// P A P^T with P = permutation() (domains: 2).
    Factor factor() const;
    /// Row k of the factor is row permutation()[k] of A; empty for the identity.
    const std::vector<StorageIndex>& permutation() const { return perm_; }
    /// Rows of the factor from which the separator of domains: 2 starts (n: none).
    StorageIndex separatorStart() const { return separatorStart_; }
    /// The first rows of the ranges factorised in parallel (the blocks, or the two halves),
    /// then the end of the last.
    const std::vector<StorageIndex>& rangeStarts() const { return blockStart_; }

private:
    void doSetMatrix(const SparseMatrixView& A) override;
    /// With reuseFactor: take A and keep the factor of the last setMatrix (A of its size, else
    /// setMatrix(A)); without: setMatrix(A).
    void doUpdateMatrix(const SparseMatrixView& A) override;
    LinearSolveReport doSolve(const VectorView& b, MutableVectorView x) override;

    class Ic0 final : public linear::Preconditioner {
    public:
        explicit Ic0(const Iccg& s) : s_(s) {}
        void apply(const VectorView& r, MutableVectorView z) const override;

    private:
        /// L y = r on the rows [first, last), in place (y holds r there on entry).
        void forward(double* y, std::size_t first, std::size_t last) const;
        /// L^T z = y on the rows [first, last), in place.
        void backward(double* y, std::size_t first, std::size_t last) const;
        const Iccg& s_;
    };

    /// domains: 2: perm_, invPerm_, blockStart_ (the two halves) and separatorStart_ for A's
    /// pattern; leaves the identity numbering (perm_ empty) for a small or uncoupled matrix.
    void numberDomains(const SparseMatrixView& A);

    /// Factorise A + alpha diag(A) into val_; false (and failedRow_) at the first pivot <= 0.
    bool factorise(double alpha);
    /// Factorise the rows [first, last) of one block; the first row with a pivot <= 0, or -1.
    long factoriseRows(double alpha, std::size_t first, std::size_t last);

    linear::SolverControls controls_;
    std::optional<SparseMatrixView> A_; ///< the matrix of the last setMatrix or updateMatrix
    // Lower triangle of A in compressed rows (ascending columns, diagonal last in each row).
    std::vector<StorageIndex> rowStart_, col_;
    std::vector<double> lowerA_;  ///< values of A's lower triangle
    std::vector<double> val_;     ///< values of L
    std::vector<double> invDiag_; ///< 1 / L_ii
    std::vector<StorageIndex> mark_, pos_, cursor_;
    // L^T's strict upper triangle in compressed rows (ascending columns): the backward
    // substitution then gathers, like the forward one, instead of scattering.
    std::vector<StorageIndex> upperStart_, upperCol_, upperFrom_; ///< upperFrom_: index in val_
    std::vector<double> upperVal_;
    long blocks_ = 1;                   ///< the 'blocks' parameter
    long domains_ = 1;                  ///< the 'domains' parameter
    std::vector<StorageIndex> perm_;    ///< factor row k is A's row perm_[k] (empty: same)
    std::vector<StorageIndex> invPerm_; ///< A's row i is factor row invPerm_[i]
    StorageIndex separatorStart_ = 0;   ///< first separator row (n: none)
    std::vector<std::uint8_t> separatorMark_;
    mutable std::vector<double> permuted_; ///< P r, then the solution, in apply()
    std::vector<StorageIndex> blockStart_; ///< first row of each block, then n
    std::vector<StorageIndex> rowBlock_;   ///< block of each row
    std::vector<long> failedInBlock_;      ///< per block: first row with a pivot <= 0, or -1
    long failedRow_ = -1;
    double lastShift_ = 0.0;
    long shiftCount_ = 0;
    bool reuseFactor_ = true; ///< the 'reuseFactor' parameter
    linear::CgWorkspace work_;
};

} // namespace fvp::linearSolvers
