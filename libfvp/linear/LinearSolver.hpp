// Linear solvers of the FVP step: the Factory family `fvpLinearSolver`, selected by name in
// system/fvpSolution.yaml for the pressure Poisson equation (METHOD §4.1) and the implicit
// viscous solve (METHOD §4.3).
//
// Both systems are symmetric positive definite (METHOD §4.1, §4.3) and change every PISO
// iteration (new neighbours, new coefficients), so a solver is given the matrix once per
// system (setMatrix: analysis + factorisation / preconditioner) and then one or more
// right-hand sides (solve: the viscous solve has d of them). The initial content of x is the
// initial guess (warm start from the previous step's pressure).
//
// A solver never throws for non-convergence: it reports it, and the caller (which knows the
// step, time and system) raises a NumericalError naming them. It throws InternalError for a
// malformed matrix (not square, wrong sizes) and NumericalError when a factorisation breaks
// down (matrix not positive definite), with the row.
//
// Usage (system/fvpSolution.yaml)
//     pressure:
//       type: iccg
//       iccg: { tolerance: 1e-9, maxIterations: 2000 }
//     viscous:
//       type: iccg
//       iccg: { tolerance: 1e-10 }
//
//     auto s = LinearSolverFactory::instance().create(params.model("pressure"));
//     s->setMatrix(A);  LinearSolveReport r = s->solve(b, x);
//
// The matrix and the vectors may also be views of someone else's arrays (SparseMatrixView,
// VectorView): the FVP step assembles into a CompressedMatrix and std::vectors whose capacity it
// keeps, so that a system of another size allocates nothing (an Eigen SparseMatrix or VectorXd
// reallocates at every change of size; docs/performance.md, "Allocations in the step").
//
// Registered solvers (libfvp/registerFvpModels.cpp; each header documents its algorithm):
//     iccg      IC(0)-preconditioned conjugate gradient (Iccg.hpp)            [Z09]
//     jacobiCG  diagonally (Jacobi) preconditioned conjugate gradient (JacobiCg.hpp)
//     cholmod   direct sparse Cholesky, SuiteSparse CHOLMOD (Cholmod.hpp; built only with
//               OPENFVP_WITH_SUITESPARSE=ON)
//     boomerAMG algebraic-multigrid (hypre BoomerAMG) preconditioned conjugate gradient
//               (BoomerAmg.hpp; built only when hypre and MPI are found, OPENFVP_WITH_HYPRE)
//
// Shared rules of every solver (the helpers in namespace fvp::linear below implement them):
//   - an empty system (size 0) returns converged with 0 iterations;
//   - b = 0 returns x = 0, residual 0, converged;
//   - the reported residual is the true ||b - A x||_2 / ||b||_2, recomputed at return;
//   - every reduction is serial in a fixed order, so x is bitwise the same for any OpenMP
//     thread count and for repeated solves;
//   - the work vectors are members that keep their capacity: iccg and jacobiCG allocate nothing
//     in setMatrix, updateMatrix and solve once they have seen a system as large (the other
//     solvers say in their headers what their libraries allocate).
//
// Adding a solver: derive from LinearSolver, implement doSetMatrix and doSolve (and
// doUpdateMatrix to keep a preconditioner) on the views, declare its schema() on
// linear::SolverControls::schema() (tolerance, maxIterations), register it in
// libfvp/registerFvpModels.cpp; tests/fvp/test_linearSolvers.cpp iterates the factory's names
// and tests it without further changes.
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcore/selection/Factory.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

/// Sparse matrix of the FVP systems: column-major, full storage (both triangles), compressed.
using SparseMatrix = Eigen::SparseMatrix<double>;
using DenseVector = Eigen::VectorXd;
/// The arrays of a compressed SparseMatrix held by someone else (CompressedMatrix::view(),
/// linear::view(const SparseMatrix&)): what the solvers work on.
using SparseMatrixView = Eigen::Map<const SparseMatrix>;
/// A vector in someone else's storage: a DenseVector, a segment of one, an Eigen::Map of a
/// std::vector (linear::mapResized).
using VectorView = Eigen::Ref<const DenseVector>;
using MutableVectorView = Eigen::Ref<DenseVector>;

/// A square matrix in the layout of SparseMatrix (compressed columns) whose arrays keep their
/// capacity: resize() and resizeNonZeros() allocate only when the matrix is larger than any
/// before. What the FVP step assembles into (SparseAssembly.hpp).
class CompressedMatrix {
public:
    using Index = Eigen::Index;
    using StorageIndex = SparseMatrix::StorageIndex;

    /// rows x cols with no entries (column starts all 0).
    void resize(Index rows, Index cols);
    /// Room for nnz entries (their values undefined); the column starts are the caller's.
    void resizeNonZeros(Index nnz);

    Index rows() const { return rows_; }
    Index cols() const { return cols_; }
    Index nonZeros() const { return static_cast<Index>(inner_.size()); }
    StorageIndex* outerIndexPtr() { return outer_.data(); }
    StorageIndex* innerIndexPtr() { return inner_.data(); }
    double* valuePtr() { return value_.data(); }
    const StorageIndex* outerIndexPtr() const { return outer_.data(); }
    const StorageIndex* innerIndexPtr() const { return inner_.data(); }
    const double* valuePtr() const { return value_.data(); }

    /// The matrix for the solvers, valid while this object is not resized.
    SparseMatrixView view() const;

private:
    Index rows_ = 0, cols_ = 0;
    std::vector<StorageIndex> outer_{0}; ///< cols + 1 column starts
    std::vector<StorageIndex> inner_;    ///< row of each entry
    std::vector<double> value_;
};

/// What one solve did.
struct LinearSolveReport {
    long iterations = 0;    ///< CG iterations (0 for a direct solver)
    double residual = 0.0;  ///< ||b - A x||_2 / ||b||_2 at return (0 when b = 0)
    bool converged = false; ///< residual <= the solver's tolerance
};

class LinearSolver {
public:
    static std::string familyName() { return "fvpLinearSolver"; }
    static std::string familyDescription() {
        return "linear solvers of the pressure and viscous systems (system/fvpSolution.yaml)";
    }
    using Factory = fvp::Factory<LinearSolver>;

    explicit LinearSolver(const ModelChoice& choice) : name_(choice.type) {}
    virtual ~LinearSolver() = default;
    LinearSolver(const LinearSolver&) = delete;
    LinearSolver& operator=(const LinearSolver&) = delete;

    const std::string& name() const { return name_; }

    /// Take the SPD matrix A (full storage) for the following solves; A (its arrays) must stay
    /// alive and unchanged until the next setMatrix.
    void setMatrix(const SparseMatrixView& A) { doSetMatrix(A); }
    /// The same for a SparseMatrix (InternalError unless square and compressed).
    void setMatrix(const SparseMatrix& A);
    /// Take A for the following solves where A has the size and the unknowns (in the same
    /// order) of the matrix of the last setMatrix and differs from it a little: the next PISO
    /// corrector of the same step. A solver may keep the preconditioner it built from that
    /// matrix and use A only in its products (the iterations then converge on A, the
    /// preconditioner being any SPD approximation); a direct solver must refactorise. A must stay
    /// alive and unchanged until the next call. Default: setMatrix(A).
    void updateMatrix(const SparseMatrixView& A) { doUpdateMatrix(A); }
    void updateMatrix(const SparseMatrix& A);
    /// Solve A x = b from the initial guess x (of b's size).
    LinearSolveReport solve(const VectorView& b, MutableVectorView x) { return doSolve(b, x); }
    /// The same, x resized to b's size with zeros if empty.
    LinearSolveReport solve(const DenseVector& b, DenseVector& x);
    /// Relative residual the solver aims for.
    virtual double tolerance() const = 0;
    /// Preconditioners (factorisations, hierarchies) built since construction: one per
    /// setMatrix, none for an updateMatrix that kept the last one.
    long setups() const { return setups_; }

protected:
    /// What a concrete solver implements (the public calls above check and forward).
    virtual void doSetMatrix(const SparseMatrixView& A) = 0;
    virtual void doUpdateMatrix(const SparseMatrixView& A) { doSetMatrix(A); }
    virtual LinearSolveReport doSolve(const VectorView& b, MutableVectorView x) = 0;
    /// A concrete solver's setMatrix calls this once it has built its preconditioner.
    void countSetup() { ++setups_; }

private:
    std::string name_;
    long setups_ = 0;
};

using LinearSolverFactory = LinearSolver::Factory;

/// Building blocks shared by the solvers of the fvpLinearSolver family.
namespace linear {

/// The parameters every solver of the family reads.
struct SolverControls {
    double tolerance = 1.0e-9; ///< relative residual ||b - A x|| / ||b|| to reach, 1
    long maxIterations = 0;    ///< iteration limit of an iterative solver (0: direct solver)

    /// tolerance (1, default 1e-9, in (0, 1)) and, for an iterative solver, maxIterations
    /// (1, default 2000, >= 1), under the title of a concrete solver.
    static ParameterSchema schema(const std::string& title, bool iterative);
    /// Read them from `choice` (the declared defaults when it carries no coefficients: a
    /// ModelChoice built by hand).
    static SolverControls read(const ModelChoice& choice, bool iterative);
};

/// The view of A (which must be compressed: checkMatrix).
SparseMatrixView view(const SparseMatrix& A);
/// The first n entries of v as a DenseVector, v resized to n (its capacity kept: no allocation
/// unless n exceeds it; then it grows with slack, libcore/util/WorkArrays.hpp).
Eigen::Map<DenseVector> mapResized(std::vector<double>& v, std::size_t n);
/// InternalError unless A is square (and, for a SparseMatrix, compressed): the shape
/// LinearSolver::setMatrix expects.
void checkMatrix(const SparseMatrixView& A, const std::string& solver);
void checkMatrix(const SparseMatrix& A, const std::string& solver);
/// NumericalError naming the first entry of A (column order) that is not finite.
void requireFinite(const SparseMatrixView& A, const std::string& solver);
/// NumericalError for the matrix of `solver` not being positive definite, found at `row`.
[[noreturn]] void throwNotPositiveDefinite(const std::string& solver, long row,
                                           const std::string& detail);
/// The diagonal of A (A_jj, column order), each checked to be > 0: NumericalError naming the
/// first row with A_jj <= 0 (or NaN), which no SPD matrix has. `diagonal` is resized to A's size.
void positiveDiagonal(const SparseMatrixView& A, const std::string& solver,
                      std::vector<double>& diagonal);
/// The shared early answers of a solve: true, with `report` converged after 0 iterations, for
/// the empty system and for b = 0 (then x = 0); false otherwise, when `bNorm` = ||b||_2 > 0.
bool trivialSolve(const VectorView& b, MutableVectorView x, LinearSolveReport& report,
                  double& bNorm);
/// Check the sizes of a solve: InternalError if no matrix was set (A empty) or b or x does not
/// have the size of A.
void prepareSolve(const std::optional<SparseMatrixView>& A, const VectorView& b,
                  const VectorView& x, const std::string& solver);

/// a . b, summed serially in a fixed order (four interleaved partial sums, then combined in a
/// fixed order): bitwise reproducible for any thread count.
double dot(const VectorView& a, const VectorView& b);
/// sum over e in [begin, end) of v[e] x[index[e]] (a sparse row times a vector), with four
/// partial sums combined in a fixed order: one chain of dependent additions would make every
/// entry wait on the adder's latency. The product, and IC(0)'s substitutions, use it.
template <class Index>
inline double gatherDot(const double* v, const Index* index, const double* x, std::size_t begin,
                        std::size_t end) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t e = begin;
    for (; e + 4 <= end; e += 4) {
        s0 += v[e] * x[index[e]];
        s1 += v[e + 1] * x[index[e + 1]];
        s2 += v[e + 2] * x[index[e + 2]];
        s3 += v[e + 3] * x[index[e + 3]];
    }
    for (; e < end; ++e)
        s0 += v[e] * x[index[e]];
    return (s0 + s1) + (s2 + s3);
}
/// ||v||_2 with dot().
double norm(const VectorView& v);
/// y = A x for a symmetric A in full storage (the FVP systems), as a gather over A's columns:
/// threaded above the loop threshold, each y_i summed in a fixed order (bitwise the same for any
/// thread count); y must have A's size.
void multiply(const SparseMatrixView& A, const VectorView& x, MutableVectorView y);
/// r = b - A x (r of A's size); returns ||r||_2.
double residual(const SparseMatrixView& A, const VectorView& b, const VectorView& x,
                MutableVectorView r);

/// Preconditioner of preconditionedCg: z = M^-1 r (M symmetric positive definite).
class Preconditioner {
public:
    virtual ~Preconditioner() = default;
    virtual void apply(const VectorView& r, MutableVectorView z) const = 0;
};

/// Work vectors of preconditionedCg, kept by the solver between solves (their capacity too).
struct CgWorkspace {
    std::vector<double> r, z, p, q;
};

/// Preconditioned conjugate gradient (Hestenes & Stiefel 1952) on A x = b from the initial guess
/// x, stopped at ||b - A x|| <= tolerance ||b|| or after maxIterations iterations, or at a
/// breakdown (p.Ap <= 0 or r.z <= 0: A or M not positive definite; or a non-finite value), which
/// is reported as not converged. When the recursive residual passes the test the true residual
/// b - A x is computed and replaces it; CG restarts from it if it does not pass. The report's
/// residual is the true one at return. Handles the empty system and b = 0 (see above).
LinearSolveReport preconditionedCg(const SparseMatrixView& A, const VectorView& b,
                                   MutableVectorView x, const Preconditioner& M, double tolerance,
                                   long maxIterations, CgWorkspace& work);

} // namespace linear

} // namespace fvp
