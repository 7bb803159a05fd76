// boomerAMG: conjugate gradient preconditioned by one V-cycle of hypre's algebraic multigrid
// BoomerAMG, for the pressure Poisson equation (METHOD §4.1) and the implicit viscous system
// (METHOD §4.3). Registered only when OpenFVP is built with hypre (OPENFVP_WITH_HYPRE=ON and
// hypre + MPI found, Debian package libhypre-dev; libfvp defines OPENFVP_HAVE_HYPRE then).
//
// Algorithm
//   setMatrix(A): A (symmetric, full storage) is copied into a hypre IJ/ParCSR matrix on one
//   MPI rank (MPI_COMM_SELF), row i being column i of A. BoomerAMG builds the multigrid
//   hierarchy (Ruge & Stueben 1987; Henson & Yang 2002):
//     - strength: j strongly influences i if -a_ij >= theta max_{k != i} (-a_ik), theta the
//       strongThreshold;
//     - coarsening: the coarse points C are chosen on the strength graph (HMIS, PMIS or
//       Falgout = Ruge-Stueben + CLJP; De Sterck, Yang & Heys 2006), aggressively (distance-2
//       strength, multipass interpolation) on the first aggressiveLevels levels;
//     - interpolation P from the coarse points: direct (from the strong coarse neighbours
//       only; the cheapest setup, measured fastest on the PPE), classical, extended+i
//       (hypre's default) or standard, at most 4 entries per row;
//     - Galerkin coarse operator A_c = P^T A P, recursively until at most 9 rows or maxLevels
//       levels; the coarsest system is solved by Gaussian elimination (or, when maxLevels
//       leaves it larger than 9 rows, smoothed by one symmetric Gauss-Seidel sweep).
//   The preconditioner M^-1 r is one V(1,1)-cycle from z = 0: on each level one sweep of the
//   relaxation before the restriction (forward) and one after the prolongation (backward for
//   the Gauss-Seidel smoothers), so that M is symmetric and CG applies.
//   A diagonal entry a_ii <= 0 (or missing) cannot be smoothed: NumericalError naming the row.
//
//   solve(b, x): hypre's PCG (HYPRE_ParCSRPCGSolve, the two-norm test
//   ||b - A x||_2 < tolerance ||b||_2, with the residual recomputed from b - A x before
//   convergence is accepted) from the initial guess x. The true relative residual is first
//   computed here: a guess that already meets the tolerance returns with 0 iterations. After
//   hypre returns, the true residual is recomputed (fixed-order sums, linear::residual) and
//   reported; if it misses the tolerance while hypre's own test passed, PCG restarts from x
//   with the iterations left. Non-convergence is reported (converged = false), never thrown:
//   the caller names the step and raises the NumericalError (LinearSolver.hpp).
//
//   updateMatrix(A) with reuseHierarchy (the next PISO corrector, same unknowns): the
//   hierarchy of the last setMatrix is kept, and solve runs CG here (linear::preconditionedCg,
//   the products with the new A) with that hierarchy's V-cycle from z = 0 as M^-1 r. The setup
//   is the larger part of an AMG solve on the PPE, and a step's correctors differ only by the
//   particles' displacement within the step.
//
//   Determinism: hypre (Debian's build has no OpenMP) runs serially on one rank, its PMIS/HMIS
//   random measures are seeded with a constant, so x is bitwise the same for any
//   OMP_NUM_THREADS and for repeated solves.
//
//   MPI: hypre is built against MPI (OpenMPI on Debian). The first boomerAMG solver of a
//   process initialises MPI as a singleton (MPI_Init_thread, MPI_THREAD_SERIALIZED) if the
//   program has not done so, and hypre (HYPRE_Init); both are finalised at exit (std::atexit,
//   after the last solver is destroyed), MPI only if it was initialised here. A program that
//   initialises MPI itself keeps it; the solver then works on MPI_COMM_SELF of each rank.
//
//   Allocation: hypre allocates in every setMatrix (its IJ matrix, the hierarchy: about 500
//   blocks for 900 unknowns) and in every solve (its PCG and V-cycles: about 300 blocks); the
//   wrapper's own arrays keep their capacity. A step with boomerAMG therefore allocates in its
//   pressure solves (docs/performance.md, "Allocations in the step"; counted by
//   tests/allocation/test_solverAllocations.cpp).
//
//   Cost: the setup (strength, coarsening, P, P^T A P on every level) costs some tens of
//   products with A (operator complexity sum_l nnz(A_l) / nnz(A) ~ 1.3 on the dam-break PPE
//   with the defaults); one iteration is a product with A and one V-cycle (~ 3-4 products);
//   the iterations hardly grow with N (5-7 on the dam-break PPE from 1.7e3 to 2.9e4
//   unknowns), where IC(0)-CG's grow as N^(1/2) in 2D. The defaults were chosen by measuring
//   every parameter on the dam-break PPE (docs/performance.md): direct interpolation halves
//   the setup of extended+i at the same iterations; pmis needs extendedI (3 times the
//   iterations with direct); aggressive coarsening trades a cheaper setup for twice the
//   iterations; theta from 0.15 to 0.35 and the Gauss-Seidel variants make no difference.
//
// Usage (system/fvpSolution.yaml)
//     pressure:
//       type: boomerAMG
//       boomerAMG: { tolerance: 1e-9, maxIterations: 500, strongThreshold: 0.25,
//                    coarsening: hmis, interpolation: direct, relaxation: hybridGaussSeidel,
//                    aggressiveLevels: 0, maxLevels: 25, reuseHierarchy: true }
//
// Parameters
//     tolerance         -  default 1e-9, in (0, 1)   relative residual ||b - A x||_2 / ||b||_2
//     maxIterations     -  default 2000, >= 1        PCG iterations before non-convergence
//     strongThreshold   -  default 0.25, in (0, 1)   theta of the strength of connection (0.25
//                                                    for 2D Laplacians, 0.5 for 3D)
//     coarsening        -  default hmis              hmis | pmis | falgout
//     interpolation     -  default direct            direct | classical | extendedI | standard
//     relaxation        -  default hybridGaussSeidel hybridGaussSeidel | l1GaussSeidel |
//                                                    symmetricGaussSeidel | l1Jacobi | chebyshev
//     aggressiveLevels  -  default 0, 0..50          levels of aggressive coarsening
//     maxLevels         -  default 25, 2..50         most levels of the hierarchy
//     reuseHierarchy    -  default true              keep it over a step's correctors
//
// References
//   J. W. Ruge, K. Stueben, in Multigrid Methods (S. F. McCormick, ed.), SIAM (1987) 73-130.
//   V. E. Henson, U. M. Yang, Appl. Numer. Math. 41 (2002) 155-177 (BoomerAMG).
//   H. De Sterck, U. M. Yang, J. J. Heys, SIAM J. Matrix Anal. Appl. 27 (2006) 1019-1039
//   (PMIS, HMIS).
//   U. M. Yang, in Numerical Solution of PDEs on Parallel Computers, Springer (2006) 209-236
//   (smoothers, aggressive coarsening).
//   R. D. Falgout, U. M. Yang, hypre: a library of high performance preconditioners, ICCS 2002,
//   LNCS 2331, 632-641.
//   M. R. Hestenes, E. Stiefel, J. Res. Nat. Bur. Standards 49 (1952) 409-436 (CG).
#pragma once

#include "libfvp/linear/LinearSolver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace fvp::linearSolvers {

class BoomerAmg final : public LinearSolver {
public:
    /// Coarsening algorithms (the words of the 'coarsening' parameter).
    static std::vector<std::string> coarseningNames();
    /// Interpolations (the words of the 'interpolation' parameter).
    static std::vector<std::string> interpolationNames();
    /// Smoothers (the words of the 'relaxation' parameter).
    static std::vector<std::string> relaxationNames();

    static ParameterSchema schema();
    static std::string description();

    explicit BoomerAmg(const ModelChoice& choice);
    ~BoomerAmg() override;

    double tolerance() const override { return controls_.tolerance; }
    long maxIterations() const { return controls_.maxIterations; }

    /// Levels of the hierarchy of the last setMatrix (0 before, and for an empty matrix).
    int levels() const;
    /// Operator complexity of that hierarchy: sum over the levels of nnz(A_l) / nnz(A).
    double operatorComplexity() const;

private:
    void doSetMatrix(const SparseMatrixView& A) override;
    /// With reuseHierarchy and A of the last setMatrix's size: keep the hierarchy (see above);
    /// else setMatrix(A).
    void doUpdateMatrix(const SparseMatrixView& A) override;
    LinearSolveReport doSolve(const VectorView& b, MutableVectorView x) override;

    struct Impl; // hypre's and MPI's types stay out of this installed header
    linear::SolverControls controls_;
    std::optional<SparseMatrixView> A_;
    std::unique_ptr<Impl> impl_;
    bool reuseHierarchy_ = true; ///< the 'reuseHierarchy' parameter
    bool reused_ = false;        ///< A_ is not the matrix the hierarchy was built from
    linear::CgWorkspace work_;
};

} // namespace fvp::linearSolvers
