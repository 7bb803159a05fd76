// Linear solvers of the fvpLinearSolver family (libfvp/linear/) on the 2D 5-point Poisson matrix
// with the Dirichlet neighbours eliminated (diagonal 4, off-diagonals -1: the shape of the PPE
// of METHOD §4.1) on grids of 100 x 100 (10^4 unknowns) and 250 x 400 (10^5 unknowns), with
// the default tolerance 1e-9 and a zero initial guess. Every registered solver is benchmarked
// (the names come from the factory).
//
//   build/bin/benchLinearSolvers --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Benchmarks, each with the argument {N}:
//   <solver>/setMatrixAndSolve   setMatrix (preconditioner or factorisation) + one solve, as one
//                                PPE solve of a PISO corrector does (new matrix every time)
//   <solver>/setMatrix           setMatrix alone (IC(0) factorisation, CHOLMOD factorisation
//                                with the symbolic analysis kept: same pattern)
//   <solver>/solve               one solve with the matrix already set (e.g. the d right-hand
//                                sides of the viscous system)
// Counters:
//   iterations   CG iterations of one solve (0 for a direct solver)
//   residual     true relative residual ||b - A x|| / ||b|| at return
//   ns_per_row   wall time divided by N
// The solvers are serial (deterministic for any thread count), so wall and CPU time agree.
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/registerFvpModels.hpp"

#include "TestMatrices.hpp" // tests/support: the Poisson matrix of the solver tests

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

using fvp::DenseVector;
using fvp::SparseMatrix;

/// The grid of N unknowns.
std::pair<int, int> grid(long n) {
    return n == 10000 ? std::pair{100, 100} : std::pair{250, 400};
}

/// The matrix and a right-hand side with a smooth known solution, built once per N.
struct Problem {
    SparseMatrix A;
    DenseVector b;
};

const Problem& problem(long n) {
    static std::map<long, std::unique_ptr<Problem>> cache;
    auto& slot = cache[n];
    if (!slot) {
        slot = std::make_unique<Problem>();
        const auto [nx, ny] = grid(n);
        slot->A = fvp::test::poisson(nx, ny);
        DenseVector x(slot->A.rows());
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x[i] = 1.0 + 0.5 * std::sin(0.01 * static_cast<double>(i));
        slot->b = slot->A * x;
    }
    return *slot;
}

std::unique_ptr<fvp::LinearSolver> makeSolver(const std::string& name) {
    fvp::ParameterSchema s("bench");
    s.model("pressure", "fvpLinearSolver").required();
    const fvp::ParameterValues p =
        s.read(fvp::Dictionary::fromString(fmt::format("pressure: {}\n", name), "bench.yaml"));
    return fvp::LinearSolverFactory::instance().create(p.model("pressure"));
}

void report(benchmark::State& state, const fvp::LinearSolveReport& r, long n) {
    state.counters["iterations"] = static_cast<double>(r.iterations);
    state.counters["residual"] = r.residual;
    // Inverted iteration-invariant rate: seconds per (N * 1e-9) rows = ns per row.
    state.counters["ns_per_row"] = benchmark::Counter(
        static_cast<double>(n) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
}

void setMatrixAndSolve(benchmark::State& state, const std::string& name) {
    const long n = state.range(0);
    const Problem& p = problem(n);
    const auto solver = makeSolver(name);
    DenseVector x;
    fvp::LinearSolveReport r;
    for (auto _ : state) {
        x.setZero(p.A.rows());
        solver->setMatrix(p.A);
        r = solver->solve(p.b, x);
        benchmark::DoNotOptimize(x.data());
    }
    if (!r.converged)
        state.SkipWithError("the solve did not converge");
    report(state, r, n);
}

void setMatrixOnly(benchmark::State& state, const std::string& name) {
    const long n = state.range(0);
    const Problem& p = problem(n);
    const auto solver = makeSolver(name);
    solver->setMatrix(p.A); // first call: allocation (and CHOLMOD's symbolic analysis)
    for (auto _ : state) {
        solver->setMatrix(p.A);
        benchmark::ClobberMemory();
    }
    DenseVector x;
    report(state, solver->solve(p.b, x), n);
}

void solveOnly(benchmark::State& state, const std::string& name) {
    const long n = state.range(0);
    const Problem& p = problem(n);
    const auto solver = makeSolver(name);
    solver->setMatrix(p.A);
    DenseVector x;
    fvp::LinearSolveReport r;
    for (auto _ : state) {
        x.setZero(p.A.rows());
        r = solver->solve(p.b, x);
        benchmark::DoNotOptimize(x.data());
    }
    if (!r.converged)
        state.SkipWithError("the solve did not converge");
    report(state, r, n);
}

} // namespace

int main(int argc, char** argv) {
    fvp::registerFvpModels();
    for (const std::string& name : fvp::LinearSolverFactory::instance().names()) {
        for (const auto& [what, fn] :
             {std::pair{"setMatrixAndSolve", &setMatrixAndSolve},
              std::pair{"setMatrix", &setMatrixOnly}, std::pair{"solve", &solveOnly}}) {
            benchmark::RegisterBenchmark(
                (name + "/" + what).c_str(),
                [name, fn = fn](benchmark::State& state) { fn(state, name); })
                ->Arg(10000)
                ->Arg(100000)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
