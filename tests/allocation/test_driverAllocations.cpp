// The driver's time loop around the step (libcore/driver/Driver.cpp; issue 8), for fvpFlow,
// demFlow and fvpDemFlow run in-process on small cases with a function object that is not due:
// between two steps the loop allocates exactly what its last good state allocates (the whole
// state written into a StateWriter every step, for the crash directory: the time's entries and
// the module's writeState), nothing else: no function object that does not execute, no timer,
// no time control, no log line between log intervals.
//
// How: each solver runs wrapped in a probe module (probe.<solver>) that forwards everything to
// the real module and counts, per step, the allocations of its solve(), of its writeState() and
// of everything from the end of one solve() to the start of the next (the loop). The solves are
// printed; tests/allocation/test_stepAllocations.cpp pins them to zero.
#include "AllocationCases.hpp"
#include "AllocationCounter.hpp"
#include "CaseRunner.hpp"

#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/driver/Driver.hpp"
#include "libcore/driver/SolverModule.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/selection/Registry.hpp"
#include "libcore/time/Time.hpp"
#include "libcoupling/registerAllModels.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libdem/preprocessing/InitialBodies.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fvp::test {
namespace {

/// What the probe module counted, per step.
struct ProbeRecord {
    std::vector<AllocationCounts> loop, solve, snapshot;
    AllocationCounts lastSnapshot;
    std::optional<AllocationScope> interval;

    void reset() {
        interval.reset();
        for (auto* v : {&loop, &solve, &snapshot}) {
            v->clear();
            v->reserve(1000); // push_back inside a counted interval must not allocate
        }
    }
};

ProbeRecord& record() {
    static ProbeRecord r;
    return r;
}

/// The solver module `inner` (fvpFlow, demFlow, fvpDemFlow) with counters around it.
class ProbeModule final : public SolverModule {
public:
    ProbeModule(const ModelChoice& choice, RunContext& context, const std::string& inner)
        : SolverModule(context) {
        ModelChoice innerChoice = choice;
        innerChoice.type = inner;
        inner_ = SolverModule::Factory::instance().create(innerChoice, context);
    }

    void readState(const StateReader& state) override { inner_->readState(state); }
    void writeState(StateWriter& state) const override {
        AllocationCounts c;
        {
            const AllocationScope scope;
            inner_->writeState(state);
            c = scope.counts();
        }
        record().lastSnapshot = c;
    }
    double maxDeltaT() const override { return inner_->maxDeltaT(); }
    void solve(double t, double dt) override {
        ProbeRecord& r = record();
        if (r.interval) {
            r.loop.push_back(r.interval->counts());
            r.snapshot.push_back(r.lastSnapshot);
            r.interval.reset();
        }
        AllocationCounts c;
        {
            const AllocationScope scope;
            inner_->solve(t, dt);
            c = scope.counts();
        }
        r.solve.push_back(c);
        r.interval.emplace();
    }
    const ParticleSet& particles() const override { return inner_->particles(); }
    std::string stepSummary() const override { return inner_->stepSummary(); }

private:
    std::unique_ptr<SolverModule> inner_;
};

void registerProbes() {
    registerAllModels();
    auto& solvers = SolverModule::Factory::instance();
    if (solvers.has("probe.fvpFlow"))
        return;
    RegistrationScope scope("allocationTests");
    for (const char* inner : {"fvpFlow", "demFlow", "fvpDemFlow"})
        solvers.add(
            std::string("probe.") + inner,
            [name = std::string(inner)](const ModelChoice& choice,
                                        RunContext& context) -> std::unique_ptr<SolverModule> {
                return std::make_unique<ProbeModule>(choice, context, name);
            },
            "counts the allocations of a solver module's steps (tests)", ParameterSchema("probe"));
}

std::string controlDict(const std::string& solver, int steps, double deltaT) {
    // No write, no log line and no function-object output before the end of the run.
    return fmt::format("solver: probe.{}\n"
                       "startFrom: latestTime\n"
                       "endTime: {}\n"
                       "deltaT: {}\n"
                       "maxDeltaT: {}\n"
                       "writeControl: timeStep\n"
                       "writeInterval: 100000\n"
                       "logInterval: 100000\n"
                       "functions:\n"
                       "  minMax:\n"
                       "    type: fieldMinMax\n"
                       "    writeControl: timeStep\n"
                       "    writeInterval: 100000\n"
                       "    fieldMinMax: {{ fields: [velocity] }}\n",
                       solver, steps * deltaT, deltaT, deltaT);
}

/// What the driver's Time writes into the last good state (its entries only).
AllocationCounts timeSnapshot(const std::string& controlDictText) {
    const Time time(
        Time::schema().read(Dictionary::fromString(controlDictText, "system/controlDict.yaml")));
    StateWriter w;
    const AllocationScope scope;
    time.writeState(w);
    return scope.counts();
}

Scene makeScene(const std::string& yaml, double spacing, const Vector& min, const Vector& max) {
    ParameterSchema schema("particleGenDict");
    schema.modelMap("generators", "particleGenerator");
    const ParameterValues p = schema.read(Dictionary::fromString(yaml, "particleGenDict.yaml"));
    Scene scene;
    scene.spacing = spacing;
    scene.domain.min = min;
    scene.domain.max = max;
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    return scene;
}

/// Run the case and check the loop's steps after `warmUp`: the loop allocates what its last good
/// state does and nothing more.
void runAndCheck(const TempCase& c, const std::string& what, const std::string& controlDictText,
                 long warmUp) {
    record().reset();
    std::ostringstream log;
    DriverOptions options;
    options.caseDir = c.dir();
    options.application = "allocationTests";
    const RunResult result = runCase(options, log);
    ASSERT_TRUE(result.completed) << log.str();
    record().interval.reset();
    const ProbeRecord& r = record();
    ASSERT_GT(static_cast<long>(r.loop.size()), warmUp + 5) << log.str();
    const AllocationCounts time = timeSnapshot(controlDictText);
    std::int64_t solves = 0;
    for (std::size_t k = static_cast<std::size_t>(warmUp); k < r.loop.size(); ++k) {
        EXPECT_EQ(r.loop[k].total(), r.snapshot[k].total() + time.total())
            << what << ", between steps " << k + 1 << " and " << k + 2 << ": the loop made "
            << r.loop[k] << ", its last good state " << r.snapshot[k] << " (module) + " << time
            << " (time)";
        solves += r.solve[k + 1].total();
    }
    std::cout << what << ": per step, the last good state allocates " << r.snapshot.back()
              << " (module) + " << time << " (time); the loop nothing else. Solves of steps "
              << warmUp + 2 << ".." << r.solve.size() << ": " << solves << " allocations\n";
}

constexpr double dl = 1.0e-3;

const char* const fluidProperties = "fluid: { density: 1000, viscosity: 1.0e-3 }\n";

TEST(DriverAllocations, FvpFlowLoopAllocatesOnlyItsLastGoodState) {
    if (!AllocationScope::available())
        GTEST_SKIP() << "allocation counting is off in sanitizer builds";
    registerProbes();
    TempCase c("allocationDriverFvp");
    const std::string control = controlDict("fvpFlow", 40, 1.0e-4);
    c.write("system/controlDict.yaml", control);
    c.write("constant/fvpProperties.yaml", fluidProperties);
    const Scene scene =
        makeScene("generators:\n"
                  "  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.01, 0.02] } }\n"
                  "  tank: { type: tank, tank: { min: [0, 0], max: [0.04, 0.03], walls: [floor, "
                  "left, right] } }\n",
                  dl, Vector(-0.005, -0.005), Vector(0.045, 0.04));
    StateWriter w;
    writeInitialParticles(scene, w);
    std::filesystem::create_directories(c.dir() / "0");
    w.write(c.dir() / "0" / "state.fvp");
    runAndCheck(c, "fvpFlow", control, 10);
}

TEST(DriverAllocations, DemFlowLoopAllocatesOnlyItsLastGoodState) {
    if (!AllocationScope::available())
        GTEST_SKIP() << "allocation counting is off in sanitizer builds";
    registerProbes();
    TempCase c("allocationDriverDem");
    const std::string control = controlDict("demFlow", 20, 2.0e-3);
    c.write("system/controlDict.yaml", control);
    c.write("constant/demProperties.yaml",
            "deltaT: 1.0e-5\n"
            "maxSubSteps: 200\n"
            "bodies: {density: [2700]}\n"
            "walls:\n"
            "  floor: {type: fixed, start: [0, 0], end: [0.04, 0]}\n"
            "  left: {type: fixed, start: [0, 0], end: [0, 0.1]}\n"
            "  right: {type: fixed, start: [0.04, 0], end: [0.04, 0.1]}\n"
            "  plate: {type: removeAt, start: [0.03, 0], end: [0.03, 0.1], removeAt: {time: 0}}\n");
    ParticleSet bodies = test::staggeredDiscPile();
    StateWriter w;
    w.putParticles(dem::bodiesPrefix, bodies);
    std::filesystem::create_directories(c.dir() / "0");
    w.write(c.dir() / "0" / "state.fvp");
    runAndCheck(c, "demFlow", control, 5);
}

TEST(DriverAllocations, FvpDemFlowLoopAllocatesOnlyItsLastGoodState) {
    if (!AllocationScope::available())
        GTEST_SKIP() << "allocation counting is off in sanitizer builds";
    registerProbes();
    TempCase c("allocationDriverCoupled");
    const std::string control = controlDict("fvpDemFlow", 30, 1.0e-4);
    c.write("system/controlDict.yaml", control);
    c.write("constant/fvpProperties.yaml", fluidProperties);
    c.write("constant/demProperties.yaml",
            fmt::format("deltaT: 1.0e-5\n"
                        "bodies: {{ density: [2700], massModel: particles, inertiaModel: "
                        "particles, particleSpacing: {} }}\n"
                        "walls:\n"
                        "  left:   {{ type: fixed, start: [0, 0],    end: [0, 0.04] }}\n"
                        "  bottom: {{ type: fixed, start: [0, 0],    end: [0.04, 0] }}\n"
                        "  right:  {{ type: fixed, start: [0.04, 0], end: [0.04, 0.04] }}\n",
                        dl));
    const Scene scene = makeScene(
        "generators:\n"
        "  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.04, 0.025] } }\n"
        "  tank: { type: tank, tank: { min: [0, 0], max: [0.04, 0.04], walls: [floor, left, "
        "right] } }\n"
        "  a: { type: disc, disc: { centre: [0.015, 0.005], diameter: 0.01 } }\n"
        "  b: { type: disc, disc: { centre: [0.025, 0.005], diameter: 0.01 } }\n"
        "  solid: { type: bodyParticles }\n",
        dl, Vector(-0.005, -0.005), Vector(0.045, 0.05));
    StateWriter w;
    writeInitialParticles(scene, w);
    dem::writeInitialBodies(scene.bodies, w);
    std::filesystem::create_directories(c.dir() / "0");
    w.write(c.dir() / "0" / "state.fvp");
    runAndCheck(c, "fvpDemFlow", control, 10);
}

} // namespace
} // namespace fvp::test
