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
//   - the work vectors are members, so repeated solves of one size allocate nothing.
//
// Adding a solver: derive from LinearSolver, declare its schema() on
// linear::SolverControls::schema() (tolerance, maxIterations), register it in
// libfvp/registerFvpModels.cpp; tests/fvp/test_linearSolvers.cpp iterates the factory's names
// and tests it without further changes.
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcore/selection/Factory.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>

namespace fvp {

/// Sparse matrix of the FVP systems: column-major, full storage (both triangles), compressed.
using SparseMatrix = Eigen::SparseMatrix<double>;
using DenseVector = Eigen::VectorXd;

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

    /// Take the SPD matrix A (full storage) for the following solves; A must stay alive and
    /// unchanged until the next setMatrix.
    virtual void setMatrix(const SparseMatrix& A) = 0;
    /// Take A for the following solves where A has the size and the unknowns (in the same
    /// order) of the matrix of the last setMatrix and differs from it a little: the next PISO
    /// corrector of the same step. A solver may keep the preconditioner it built from that
    /// matrix and use A only in its products (the iterations then converge on A, the
    /// preconditioner being any SPD approximation); a direct solver must refactorise. A must stay
    /// alive and unchanged until the next call. Default: setMatrix(A).
    virtual void updateMatrix(const SparseMatrix& A) { setMatrix(A); }
    /// Solve A x = b from the initial guess x (resized to b's size with zeros if empty).
    virtual LinearSolveReport solve(const DenseVector& b, DenseVector& x) = 0;
    /// Relative residual the solver aims for.
    virtual double tolerance() const = 0;
    /// Preconditioners (factorisations, hierarchies) built since construction: one per
    /// setMatrix, none for an updateMatrix that kept the last one.
    long setups() const { return setups_; }

protected:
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

/// InternalError unless A is square and compressed (the shape LinearSolver::setMatrix expects).
void checkMatrix(const SparseMatrix& A, const std::string& solver);
/// NumericalError naming the first entry of A (column order) that is not finite.
void requireFinite(const SparseMatrix& A, const std::string& solver);
/// NumericalError for the matrix of `solver` not being positive definite, found at `row`.
[[noreturn]] void throwNotPositiveDefinite(const std::string& solver, long row,
                                           const std::string& detail);
/// The diagonal of A (A_jj, column order), each checked to be > 0: NumericalError naming the
/// first row with A_jj <= 0 (or NaN), which no SPD matrix has. `diagonal` is resized only if its
/// size differs.
void positiveDiagonal(const SparseMatrix& A, const std::string& solver, DenseVector& diagonal);
/// The shared early answers of a solve: true, with `report` converged after 0 iterations, for
/// the empty system and for b = 0 (then x = 0); false otherwise, when `bNorm` = ||b||_2 > 0.
bool trivialSolve(const DenseVector& b, DenseVector& x, LinearSolveReport& report, double& bNorm);
/// Check the sizes of a solve: InternalError if no matrix was set, b has the wrong size, or x
/// is neither empty nor of b's size; an empty x becomes zeros of b's size.
void prepareSolve(const SparseMatrix* A, const DenseVector& b, DenseVector& x,
                  const std::string& solver);

/// a . b, summed serially in a fixed order (four interleaved partial sums, then combined in a
/// fixed order): bitwise reproducible for any thread count.
double dot(const DenseVector& a, const DenseVector& b);
/// ||v||_2 with dot().
double norm(const DenseVector& v);
/// y = A x for a symmetric A in full storage (the FVP systems), as a gather over A's columns:
/// threaded above the loop threshold, each y_i summed in a fixed order (bitwise the same for any
/// thread count); y is resized only if its size differs.
void multiply(const SparseMatrix& A, const DenseVector& x, DenseVector& y);
/// r = b - A x; returns ||r||_2.
double residual(const SparseMatrix& A, const DenseVector& b, const DenseVector& x, DenseVector& r);

/// Preconditioner of preconditionedCg: z = M^-1 r (M symmetric positive definite).
class Preconditioner {
public:
    virtual ~Preconditioner() = default;
    virtual void apply(const DenseVector& r, DenseVector& z) const = 0;
};

/// Work vectors of preconditionedCg, kept by the solver between solves.
struct CgWorkspace {
    DenseVector r, z, p, q;
};

/// Preconditioned conjugate gradient (Hestenes & Stiefel 1952) on A x = b from the initial guess
/// x, stopped at ||b - A x|| <= tolerance ||b|| or after maxIterations iterations, or at a
/// breakdown (p.Ap <= 0 or r.z <= 0: A or M not positive definite; or a non-finite value), which
/// is reported as not converged. When the recursive residual passes the test the true residual
/// b - A x is computed and replaces it; CG restarts from it if it does not pass. The report's
/// residual is the true one at return. Handles the empty system and b = 0 (see above).
LinearSolveReport preconditionedCg(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                                   const Preconditioner& M, double tolerance, long maxIterations,
                                   CgWorkspace& work);

} // namespace linear

} // namespace fvp
