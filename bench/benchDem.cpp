// DEM throughput (libdem DemSystem) with the paper's contact law and step (alpha_tm = 300,
// alpha_cn = 0.3, nu = 0.3, mu = 0.3, Delta t_DEM = 1e-6 s, D = 1 cm, aluminium):
//
//   BM_SettledStack   the 12-layer stack of the cylinder collapse (66 discs, rows of 6 and 5
//                     between the left wall and the plate, METHOD §13.2), settled for 0.05 s
//                     before timing; one iteration = one driver step of 1 ms = 1000 DEM steps.
//   BM_CollapsingStack the same stack after the plate is removed (contacts open and close, the
//                     candidate list is rebuilt).
//   BM_BoxFill        10 000 discs filling a box 100 discs wide, on a square lattice of spacing
//                     0.9995 D (slightly jittered, so every disc touches its 4 neighbours and
//                     the pack relaxes), run for 2 ms before timing; one iteration = 100 DEM
//                     steps.
//
//   build/bin/benchDem --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Argument: OpenMP threads. Counters (rates over wall time, UseRealTime):
//   body_steps_per_s     bodies x DEM steps per second
//   contacts_per_s       active contacts (pairs + walls) x DEM steps per second
//   contacts_per_body    active contacts per body at the end of the timed work
#include "libcore/config/Dictionary.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libdem/registerDemModels.hpp"
#include "libdem/solver/DemSystem.hpp"

#include <benchmark/benchmark.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using fvp::Label;
using fvp::ParameterValues;
using fvp::ParticleSet;
using fvp::Vector;
using fvp::dem::BodyFields;
using fvp::dem::DemSystem;

constexpr double D = 0.01; // m

ParameterValues props(const std::string& walls) {
    fvp::registerCoreModels();
    fvp::registerDemModels();
    return DemSystem::schema().read(fvp::Dictionary::fromString(
        "deltaT: 1.0e-6\nbodies: {density: [2700]}\n" + walls, "benchDem"));
}

ParticleSet bodies(const std::vector<Vector>& x) {
    ParticleSet s;
    BodyFields f = BodyFields::add(s);
    s.resize(static_cast<Label>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        f.position[i] = x[i];
        f.diameter[i] = D;
        f.bodyId[i] = static_cast<std::int64_t>(i);
    }
    return s;
}

/// 12 layers of alternately 6 and 5 touching discs, bottom row of 6 on the floor against the
/// left wall (zhang2009_initial_com_geometry.csv).
std::vector<Vector> stack12() {
    std::vector<Vector> x;
    const double pitch = std::sqrt(3.0) / 2.0 * D;
    for (int row = 0; row < 12; ++row)
        for (int k = 0; k < (row % 2 ? 5 : 6); ++k)
            x.emplace_back(0.5 * D + k * D + (row % 2 ? 0.5 * D : 0.0),
                           0.5 * D + row * pitch * (1.0 + 1e-6));
    return x;
}

const std::string tank = "walls:\n"
                         "  floor: {type: fixed, start: [0, 0], end: [0.26, 0]}\n"
                         "  left: {type: fixed, start: [0, 0], end: [0, 0.26]}\n"
                         "  right: {type: fixed, start: [0.26, 0], end: [0.26, 0.26]}\n"
                         "  plate: {type: removeAt, start: [0.06, 0], end: [0.06, 0.26], "
                         "removeAt: {time: 0}}\n";

void setThreads(benchmark::State& state) {
#ifdef _OPENMP
    omp_set_num_threads(static_cast<int>(state.range(0)));
#else
    if (state.range(0) > 1)
        state.SkipWithError("built without OpenMP");
#endif
}

/// Time `iterations` x advance(dt); counters as in the header.
void timeAdvance(benchmark::State& state, DemSystem& s, double& t, double dt) {
    double bodySteps = 0.0, contactSteps = 0.0;
    for (auto _ : state) {
        s.advance(t, dt);
        t += dt;
        const auto& st = s.lastStep();
        bodySteps += static_cast<double>(s.size() * st.subSteps);
        contactSteps += static_cast<double>((st.pairContacts + st.wallContacts) * st.subSteps);
    }
    using benchmark::Counter;
    state.counters["body_steps_per_s"] = Counter(bodySteps, Counter::kIsRate);
    state.counters["contacts_per_s"] = Counter(contactSteps, Counter::kIsRate);
    state.counters["contacts_per_body"] =
        static_cast<double>(s.lastStep().pairContacts + s.lastStep().wallContacts) /
        static_cast<double>(s.size());
}

void BM_SettledStack(benchmark::State& state) {
    setThreads(state);
    const ParameterValues p = props(tank);
    DemSystem s(p, bodies(stack12()));
    double t = -1.0;
    for (int k = 0; k < 50; ++k, t += 1e-3)
        s.advance(t, 1e-3); // settle 0.05 s
    timeAdvance(state, s, t, 1e-3);
}

void BM_CollapsingStack(benchmark::State& state) {
    setThreads(state);
    const ParameterValues p = props(tank);
    DemSystem s(p, bodies(stack12()));
    double t = -0.05;
    for (int k = 0; k < 50; ++k, t += 1e-3)
        s.advance(t, 1e-3);
    t = 0.0; // plate removed
    timeAdvance(state, s, t, 1e-3);
}

void BM_BoxFill(benchmark::State& state) {
    setThreads(state);
    const int n = 10000, columns = 100;
    const double spacing = 0.9995 * D;
    const double width = columns * spacing;
    const ParameterValues p =
        props("walls:\n  floor: {type: fixed, start: [0, 0], end: [" + std::to_string(width) +
              ", 0]}\n  left: {type: fixed, start: [0, 0], end: [0, 2]}\n  right: {type: fixed, "
              "start: [" +
              std::to_string(width) + ", 0], end: [" + std::to_string(width) + ", 2]}\n");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> jitter(-1e-4 * D, 1e-4 * D);
    std::vector<Vector> x;
    for (int k = 0; k < n; ++k)
        x.emplace_back(0.5 * spacing + (k % columns) * spacing + jitter(rng),
                       0.5 * spacing + (k / columns) * spacing + jitter(rng));
    DemSystem s(p, bodies(x));
    double t = 0.0;
    for (int k = 0; k < 20; ++k, t += 1e-4)
        s.advance(t, 1e-4); // 2 ms: the lower layers are in contact
    timeAdvance(state, s, t, 1e-4);
}

} // namespace

BENCHMARK(BM_SettledStack)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollapsingStack)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BoxFill)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
