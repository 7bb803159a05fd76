// FVP operator loops (libfvp/operators/Operators.hpp) on a jittered square lattice of spacing dl
// with the paper's kernel fvpAsin at r_e = 3.1 dl (28 neighbours per interior particle): pair
// weights, number density, gradient (pmin, diff, corrected), divergence, Laplacian, PPE
// coefficients and the viscous term. The neighbour list is built once, in cell order, outside
// the timing; each benchmark times one pass of one loop.
//
//   build/bin/benchFvpOperators --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Arguments of each benchmark: {N, OpenMP threads}. Times are wall-clock (UseRealTime). Counters:
//   ns_per_particle     wall time of one pass divided by N
//   items_per_second    particles per second
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/operators/Operators.hpp"
#include "libfvp/registerFvpModels.hpp"

#include <benchmark/benchmark.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace {

using fvp::Label;
using fvp::Vector;

constexpr double dl = 1.0e-3;  // m, lattice spacing (the paper's 1 mm)
constexpr double jitter = 0.2; // uniform jitter amplitude, in units of dl
constexpr std::uint64_t seed = 2024;

/// One cloud with everything the loops read, built once per N and kept for all benchmarks.
struct Setup {
    std::unique_ptr<fvp::Kernel> kernel;
    fvp::OperatorCoefficients coeffs;
    std::vector<Vector> x;
    std::vector<std::int32_t> type;
    fvp::CellList cells;
    fvp::NeighbourList neighbours;
    std::vector<double> weights;
    std::vector<double> phi, rho, mu, scalarOut, pairOut;
    std::vector<Vector> u, vectorOut;

    fvp::Stencil stencil() const { return fvp::Stencil(neighbours, weights, type); }
};

std::unique_ptr<fvp::Kernel> paperKernel() {
    fvp::registerFvpModels();
    fvp::ParameterSchema s("bench");
    s.model("kernel", "fvpKernel").required();
    const fvp::ParameterValues p = s.read(fvp::Dictionary::fromString(
        "kernel: {type: fvpAsin, fvpAsin: {reOverDl: 3.1}}\n", "bench.yaml"));
    return fvp::KernelFactory::instance().create(p.model("kernel"), dl);
}

const Setup& setup(Label n) {
    static std::map<Label, std::unique_ptr<Setup>> cache;
    auto& slot = cache[n];
    if (slot)
        return *slot;
    slot = std::make_unique<Setup>();
    Setup& s = *slot;
    s.kernel = paperKernel();
    s.coeffs = fvp::operatorCoefficients(*s.kernel, fvp::LaplacianNormalisation::Lattice);
    // Jittered row-major lattice, then reordered by cell as the solvers keep particles.
    const auto columns = static_cast<Label>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> jit(-jitter * dl, jitter * dl);
    std::vector<Vector> raw(static_cast<std::size_t>(n));
    for (Label i = 0; i < n; ++i) {
        const double jx = jit(rng);
        const double jy = jit(rng);
        raw[static_cast<std::size_t>(i)] = Vector(static_cast<double>(i % columns) * dl + jx,
                                                  static_cast<double>(i / columns) * dl + jy);
    }
    s.cells.build(raw, s.kernel->cutoff());
    const auto order = s.cells.sortedIndices();
    s.x.resize(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k)
        s.x[k] = raw[static_cast<std::size_t>(order[k])];
    s.cells.build(s.x, s.kernel->cutoff());
    s.neighbours.build(s.cells, s.x, s.kernel->cutoff());
    s.weights.resize(static_cast<std::size_t>(s.neighbours.totalPairs()));
    fvp::ops::pairWeights(*s.kernel, s.neighbours, s.weights);
    // Every particle fluid, but with a type array so the type rules are exercised.
    s.type.assign(s.x.size(), static_cast<std::int32_t>(fvp::ParticleType::Fluid));
    s.phi.resize(s.x.size());
    s.u.resize(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        s.phi[i] = 1e3 * std::sin(50.0 * s.x[i].x()) * std::cos(30.0 * s.x[i].y());
        s.u[i] = Vector(std::cos(40.0 * s.x[i].y()), std::sin(20.0 * s.x[i].x()));
    }
    s.rho.assign(s.x.size(), 1000.0);
    s.mu.assign(s.x.size(), 1.0e-3);
    s.scalarOut.resize(s.x.size());
    s.vectorOut.resize(s.x.size());
    s.pairOut.resize(s.weights.size());
    return s;
}

void setThreads([[maybe_unused]] const benchmark::State& state) {
#ifdef _OPENMP
    omp_set_num_threads(static_cast<int>(state.range(1)));
#endif
}

void setCounters(benchmark::State& state, const Setup& s) {
    const auto n = static_cast<double>(s.x.size());
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.x.size()));
    // Inverted iteration-invariant rate: seconds per (N * 1e-9) particles = ns per particle.
    state.counters["ns_per_particle"] = benchmark::Counter(
        n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["pairs_per_particle"] = static_cast<double>(s.neighbours.totalPairs()) / n;
}

/// Time `body` (one pass of one loop) on the cached cloud of N particles.
template <class Body> void run(benchmark::State& state, Body&& body) {
    Setup& s = const_cast<Setup&>(setup(state.range(0)));
    setThreads(state);
    body(s); // warm-up: touch the output once
    for (auto _ : state) {
        body(s);
        benchmark::ClobberMemory();
    }
    setCounters(state, s);
}

void BM_PairWeights(benchmark::State& state) {
    run(state, [](Setup& s) { fvp::ops::pairWeights(*s.kernel, s.neighbours, s.pairOut); });
}

void BM_NumberDensity(benchmark::State& state) {
    run(state, [](Setup& s) { fvp::ops::numberDensity(s.stencil(), s.scalarOut); });
}

void BM_GradientPmin(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::gradient(s.stencil(), s.coeffs, fvp::GradientForm::Pmin, s.phi, s.vectorOut);
    });
}

void BM_GradientDiff(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::gradient(s.stencil(), s.coeffs, fvp::GradientForm::Diff, s.phi, s.vectorOut);
    });
}

void BM_GradientCorrected(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::gradient(s.stencil(), s.coeffs, fvp::GradientForm::Corrected, s.phi, s.vectorOut);
    });
}

void BM_PressureAcceleration(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::pressureAcceleration(s.stencil(), s.coeffs, fvp::GradientForm::Pmin,
                                       fvp::GradientDensity::Pair, s.phi, s.rho, s.vectorOut);
    });
}

void BM_Divergence(benchmark::State& state) {
    run(state, [](Setup& s) { fvp::ops::divergence(s.stencil(), s.coeffs, s.u, s.scalarOut); });
}

void BM_Laplacian(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::laplacian(s.stencil(), s.coeffs, fvp::Sum::Pressure, s.phi, s.scalarOut);
    });
}

void BM_PpeCoefficients(benchmark::State& state) {
    run(state,
        [](Setup& s) { fvp::ops::ppeCoefficients(s.stencil(), s.coeffs, s.rho, s.pairOut); });
}

void BM_ViscousTerm(benchmark::State& state) {
    run(state, [](Setup& s) {
        fvp::ops::viscousTerm(s.stencil(), s.coeffs, fvp::WallSlip::NoSlip, s.mu, s.u, s.vectorOut);
    });
}

void sizesAndThreads(benchmark::internal::Benchmark* b) {
    for (const Label n : {Label{10'000}, Label{100'000}, Label{1'000'000}})
        for (const Label threads : {Label{1}, Label{2}})
            b->Args({n, threads});
    b->ArgNames({"N", "threads"});
    b->UseRealTime();
    b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_PairWeights)->Apply(sizesAndThreads);
BENCHMARK(BM_NumberDensity)->Apply(sizesAndThreads);
BENCHMARK(BM_GradientPmin)->Apply(sizesAndThreads);
BENCHMARK(BM_GradientDiff)->Apply(sizesAndThreads);
BENCHMARK(BM_GradientCorrected)->Apply(sizesAndThreads);
BENCHMARK(BM_PressureAcceleration)->Apply(sizesAndThreads);
BENCHMARK(BM_Divergence)->Apply(sizesAndThreads);
BENCHMARK(BM_Laplacian)->Apply(sizesAndThreads);
BENCHMARK(BM_PpeCoefficients)->Apply(sizesAndThreads);
BENCHMARK(BM_ViscousTerm)->Apply(sizesAndThreads);

BENCHMARK_MAIN();
