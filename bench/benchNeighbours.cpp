// Neighbour-list build: cell list + CSR neighbour list on a jittered square lattice of spacing
// dl with the paper's radius r_e = 3.1 dl (cell size = r_e), and the cell-order sort of a
// ParticleSet. Results and how to read them: docs/performance.md, "Neighbour-list build".
//
//   build/bin/benchNeighbours --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Arguments of each benchmark: {N, OpenMP threads}. "Time" and the counters are wall-clock
// (UseRealTime), since the work runs on several threads; "CPU" is the CPU time of the whole
// process (all threads), which on a busy machine is a steadier measure of the work. Counters:
//   ns_per_particle     wall time of one build divided by N
//   pairs_per_particle  stored (directed) pairs per particle (28 inside a lattice at 3.1 dl)
//   items_per_second    particles per second
#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <benchmark/benchmark.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using fvp::CellList;
using fvp::Label;
using fvp::NeighbourList;
using fvp::Vector;

constexpr double dl = 1.0e-3;   // m, lattice spacing (the paper's 1 mm)
constexpr double re = 3.1 * dl; // m, interaction radius r_e
constexpr double jitter = 0.2;  // uniform jitter amplitude, in units of dl
constexpr std::uint64_t seed = 2024;

/// The first N points of a row-major (x fastest) square lattice with ceil(sqrt(N)) columns,
/// each moved by a uniform random offset of at most jitter*dl per axis.
std::vector<Vector> jitteredLattice(Label n) {
    const auto columns = static_cast<Label>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-jitter * dl, jitter * dl);
    std::vector<Vector> x(static_cast<std::size_t>(n));
    for (Label i = 0; i < n; ++i) {
        const double jx = u(rng);
        const double jy = u(rng);
        x[static_cast<std::size_t>(i)] = Vector(static_cast<double>(i % columns) * dl + jx,
                                                static_cast<double>(i / columns) * dl + jy);
    }
    return x;
}

std::vector<Vector> shuffled(std::vector<Vector> x) {
    std::mt19937_64 rng(seed + 1);
    std::shuffle(x.begin(), x.end(), rng);
    return x;
}

void setThreads([[maybe_unused]] const benchmark::State& state) {
#ifdef _OPENMP
    omp_set_num_threads(static_cast<int>(state.range(1)));
#endif
}

void setCounters(benchmark::State& state, Label n) {
    state.SetItemsProcessed(state.iterations() * n);
    // Inverted iteration-invariant rate: seconds per (N * 1e-9) particles = ns per particle.
    state.counters["ns_per_particle"] = benchmark::Counter(
        static_cast<double>(n) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// Full neighbour build (cell list + neighbour list with distances and separations).
void buildLoop(benchmark::State& state, const std::vector<Vector>& x) {
    setThreads(state);
    const auto n = static_cast<Label>(x.size());
    CellList cells;
    NeighbourList list;
    cells.build(x, re); // warm-up: allocate and touch the storage once
    list.build(cells, x, re);
    for (auto _ : state) {
        cells.build(x, re);
        list.build(cells, x, re);
        benchmark::DoNotOptimize(list.indices().data());
        benchmark::ClobberMemory();
    }
    setCounters(state, n);
    state.counters["pairs_per_particle"] =
        static_cast<double>(list.totalPairs()) / static_cast<double>(n);
}

/// Points in lattice (row-major) order, as a generator writes them.
void BM_NeighbourBuild(benchmark::State& state) {
    buildLoop(state, jitteredLattice(state.range(0)));
}

/// Points reordered by cell (CellList::sortedOrder), as the solvers keep them: candidate rows
/// are contiguous and every neighbour list comes out ascending without a sort.
void BM_NeighbourBuildCellOrdered(benchmark::State& state) {
    const auto x = jitteredLattice(state.range(0));
    CellList cells;
    cells.build(x, re);
    std::vector<Vector> y(x.size());
    const auto order = cells.sortedIndices();
    for (std::size_t k = 0; k < x.size(); ++k)
        y[k] = x[static_cast<std::size_t>(order[k])];
    buildLoop(state, y);
}

/// Same points in random memory order (no reordering by cell): shows the cost of cache misses.
void BM_NeighbourBuildShuffled(benchmark::State& state) {
    buildLoop(state, shuffled(jitteredLattice(state.range(0))));
}

/// Cell list alone (bounding box, binning, counting sort).
void BM_CellListBuild(benchmark::State& state) {
    setThreads(state);
    const auto x = jitteredLattice(state.range(0));
    CellList cells;
    cells.build(x, re);
    for (auto _ : state) {
        cells.build(x, re);
        benchmark::DoNotOptimize(cells.sortedIndices().data());
        benchmark::ClobberMemory();
    }
    setCounters(state, static_cast<Label>(x.size()));
}

/// sortedOrder() + ParticleSet::reorder of a shuffled set with a typical field layout
/// (position, velocity, pressure, type, body id). The cell list is built outside the timing;
/// each iteration restores the shuffled set outside the timing.
void BM_SortedOrderAndReorder(benchmark::State& state) {
    setThreads(state);
    const auto n = state.range(0);
    const auto x = shuffled(jitteredLattice(n));
    fvp::ParticleSet original;
    original.resize(n);
    auto& position = original.add<Vector>(fvp::field::position, "m");
    auto& velocity = original.add<Vector>(fvp::field::velocity, "m/s");
    auto& pressure = original.add<double>(fvp::field::pressure, "Pa");
    auto& type = original.add<std::int32_t>(fvp::field::type, "-");
    auto& body = original.add<std::int32_t>(fvp::field::bodyId, "-");
    for (std::size_t i = 0; i < x.size(); ++i) {
        position[i] = x[i];
        velocity[i] = Vector(x[i].y(), -x[i].x());
        pressure[i] = x[i].x() + x[i].y();
        type[i] = static_cast<std::int32_t>(i % 3);
        body[i] = static_cast<std::int32_t>(i % 7);
    }
    CellList cells;
    cells.build(x, re);
    fvp::ParticleSet set = original;
    for (auto _ : state) {
        state.PauseTiming();
        set = original;
        state.ResumeTiming();
        const std::vector<Label> order = cells.sortedOrder();
        set.reorder(order);
        benchmark::DoNotOptimize(set.get<Vector>(fvp::field::position).data());
        benchmark::ClobberMemory();
    }
    setCounters(state, n);
}

void sizesAndThreads(benchmark::internal::Benchmark* b) {
    for (const Label n : {Label{10'000}, Label{100'000}, Label{1'000'000}})
        for (const Label threads : {Label{1}, Label{2}})
            b->Args({n, threads});
    b->ArgNames({"N", "threads"});
    b->MeasureProcessCPUTime();
    b->UseRealTime();
    b->Unit(benchmark::kMillisecond);
}

/// ParticleSet::reorder is serial: one thread only.
void sizes(benchmark::internal::Benchmark* b) {
    for (const Label n : {Label{10'000}, Label{100'000}, Label{1'000'000}})
        b->Args({n, 1});
    b->ArgNames({"N", "threads"});
    b->MeasureProcessCPUTime();
    b->UseRealTime();
    b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_NeighbourBuild)->Apply(sizesAndThreads);
BENCHMARK(BM_NeighbourBuildCellOrdered)->Apply(sizesAndThreads);
BENCHMARK(BM_NeighbourBuildShuffled)->Apply(sizesAndThreads);
BENCHMARK(BM_CellListBuild)->Apply(sizesAndThreads);
BENCHMARK(BM_SortedOrderAndReorder)->Apply(sizes);

BENCHMARK_MAIN();
