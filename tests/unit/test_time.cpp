// Time: controlDict schema, the time step chosen by nextDeltaT (landing on write times and on
// endTime), write decisions of every writeControl, restart bookkeeping and the state round trip.
#include "libcore/driver/SolverModule.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/time/Time.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace fvp;

namespace {

#define EXPECT_CONTAINS(haystack, needle)                                                          \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                               \
        << "'" << (needle) << "' not found in:\n"                                                  \
        << (haystack)

const char* const solverName = "timeTestDummySolver";

/// A solver module that does nothing: the "solver" family needs a registered model for the
/// controlDict schema to accept `solver:`.
class DummySolver : public SolverModule {
public:
    static ParameterSchema schema() { return ParameterSchema("dummy solver of the Time tests"); }
    static std::string description() { return "does nothing (Time unit tests)"; }
    DummySolver(const ModelChoice&, RunContext& context) : SolverModule(context) {}
    void readState(const StateReader&) override {}
    void writeState(StateWriter&) const override {}
    double maxDeltaT() const override { return great; }
    void solve(double, double) override {}
    const ParticleSet& particles() const override { return particles_; }

private:
    ParticleSet particles_;
};

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

/// Bitwise equality of doubles, printed with all digits when it fails.
#define EXPECT_BITWISE_EQ(a, b)                                                                    \
    EXPECT_EQ(bits(a), bits(b)) << std::setprecision(17) << #a " = " << (a) << ", " #b " = " << (b)

struct Step {
    double t;
    double dt;
    long index;
    bool write;
};

/// Run the time loop to the end with the module step `moduleDt(stepNumber)`.
std::vector<Step> runLoop(Time& time, const std::function<double(long)>& moduleDt,
                          long maxSteps = 100000) {
    std::vector<Step> steps;
    for (long n = 0; time.running() && n < maxSteps; ++n) {
        const double dt = time.nextDeltaT(moduleDt(n));
        time.advance(dt);
        steps.push_back(Step{time.value(), dt, time.timeIndex(), time.writeTime()});
    }
    return steps;
}

std::vector<double> writeTimes(const std::vector<Step>& steps) {
    std::vector<double> out;
    for (const Step& s : steps)
        if (s.write)
            out.push_back(s.t);
    return out;
}

class TimeControl : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto& solvers = SolverModule::Factory::instance();
        if (!solvers.has(solverName)) {
            RegistrationScope scope("test_time");
            solvers.add<DummySolver>(solverName);
        }
    }

    static ParameterValues controlDict(const std::string& yaml) {
        const Dictionary d = Dictionary::fromString(
            std::string("solver: ") + solverName + "\n" + yaml, "system/controlDict.yaml");
        return Time::schema().read(d);
    }
    static Time makeTime(const std::string& yaml) { return Time(controlDict(yaml)); }
    static std::optional<InputError> timeError(const std::string& yaml) {
        try {
            (void)makeTime(yaml);
        } catch (const InputError& e) {
            return e;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "expected an InputError, got: " << e.what();
            return std::nullopt;
        }
        ADD_FAILURE() << "expected an InputError, nothing was thrown";
        return std::nullopt;
    }

    fs::path tempFile(const std::string& name) const {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir = fs::temp_directory_path() /
                             ("openfvp_time_" + std::string(info->name()) + "_" +
                              std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::create_directories(dir);
        dirs_.push_back(dir);
        return dir / name;
    }
    void TearDown() override {
        for (const auto& d : dirs_) {
            std::error_code ec;
            fs::remove_all(d, ec);
        }
    }

private:
    mutable std::vector<fs::path> dirs_;
};

const std::string adjustable = "endTime: 1.0\n"
                               "deltaT: 0.03\n"
                               "writeControl: adjustableRunTime\n"
                               "writeInterval: 0.1\n";

} // namespace

// -- settings -------------------------------------------------------------------------------------

TEST_F(TimeControl, SchemaDefaults) {
    const ParameterValues p = controlDict("endTime: 2\ndeltaT: 1e-3\nwriteInterval: 10\n");
    EXPECT_EQ(p.model("solver").type, solverName);
    const Time t(p);
    EXPECT_EQ(t.startFrom(), StartFrom::LatestTime);
    EXPECT_EQ(t.startTimeSetting(), 0.0);
    EXPECT_EQ(t.endTime(), 2.0);
    EXPECT_EQ(t.deltaTSetting(), 1e-3);
    EXPECT_EQ(t.maxDeltaT(), great);
    EXPECT_TRUE(t.adjustTimeStep());
    EXPECT_EQ(t.writeControl(), WriteControl::TimeStep);
    EXPECT_EQ(t.writeInterval(), 10.0);
    EXPECT_EQ(t.purgeWrite(), 0);
    EXPECT_EQ(t.precision(), 6);
    EXPECT_TRUE(t.writeAtEnd());
    EXPECT_EQ(t.logInterval(), 1);
    EXPECT_EQ(t.value(), 0.0);
    EXPECT_EQ(t.timeIndex(), 0);
    EXPECT_EQ(t.deltaT(), 1e-3);
    EXPECT_TRUE(t.running());
    EXPECT_FALSE(t.writeTime());
    EXPECT_EQ(t.nextWriteTime(), great);
    EXPECT_EQ(t.timeName(), "0");
    EXPECT_EQ(t.timeName(0.125), "0.125");
    EXPECT_TRUE(p.words("libs").empty());
    EXPECT_TRUE(p.models("functions").empty());
}

TEST_F(TimeControl, AllSettingsRead) {
    const Time t = makeTime("startFrom: startTime\nstartTime: 0.5\nendTime: 3\ndeltaT: 0.01\n"
                            "maxDeltaT: 0.02\nadjustTimeStep: off\nwriteControl: runTime\n"
                            "writeInterval: 0.25\npurgeWrite: 3\ntimePrecision: 8\n"
                            "writeAtEnd: false\nlogInterval: 10\n");
    EXPECT_EQ(t.startFrom(), StartFrom::StartTime);
    EXPECT_EQ(t.startTimeSetting(), 0.5);
    EXPECT_EQ(t.maxDeltaT(), 0.02);
    EXPECT_FALSE(t.adjustTimeStep());
    EXPECT_EQ(t.writeControl(), WriteControl::RunTime);
    EXPECT_EQ(t.purgeWrite(), 3);
    EXPECT_EQ(t.precision(), 8);
    EXPECT_FALSE(t.writeAtEnd());
    EXPECT_EQ(t.logInterval(), 10);
    EXPECT_EQ(
        makeTime("startFrom: firstTime\nendTime: 1\ndeltaT: 1\nwriteInterval: 1\n").startFrom(),
        StartFrom::FirstTime);
    EXPECT_EQ(parseWriteControl("timeStep"), WriteControl::TimeStep);
    EXPECT_EQ(parseWriteControl("runTime"), WriteControl::RunTime);
    EXPECT_EQ(parseWriteControl("adjustableRunTime"), WriteControl::AdjustableRunTime);
}

TEST_F(TimeControl, SolverIsRequiredAndValidated) {
    try {
        (void)Time::schema().read(
            Dictionary::fromString("endTime: 1\ndeltaT: 1\nwriteInterval: 1\n", "cd.yaml"));
        FAIL() << "a missing solver must throw";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.message(), "missing required entry 'solver'");
        EXPECT_EQ(e.location().keyPath, "solver");
    }
    try {
        (void)Time::schema().read(Dictionary::fromString(
            "solver: timeTestDummySolvr\nendTime: 1\ndeltaT: 1\nwriteInterval: 1\n", "cd.yaml"));
        FAIL() << "an unknown solver must throw";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.message(), "unknown solver model 'timeTestDummySolvr'. Did you mean "
                                     "'timeTestDummySolver'?");
    }
}

TEST_F(TimeControl, InvalidSettings) {
    auto e = timeError("endTime: 1\ndeltaT: 0\nwriteInterval: 1\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().keyPath, "deltaT");
    auto e2 =
        timeError("endTime: 1\ndeltaT: 1\nwriteInterval: 1\nwriteControl: adjustableRunTme\n");
    ASSERT_TRUE(e2);
    EXPECT_CONTAINS(e2->message(), "Did you mean 'adjustableRunTime'?");
    auto e3 = timeError("endTime: 1\ndeltaT: 1\nwriteInterval: 1\ntimePrecision: 18\n");
    ASSERT_TRUE(e3);
    EXPECT_EQ(e3->location().keyPath, "timePrecision");
    auto e4 = timeError("deltaT: 1\nwriteInterval: 1\n");
    ASSERT_TRUE(e4);
    EXPECT_CONTAINS(e4->message(), "missing required entry 'endTime'");
    auto e5 = timeError("endTime: 1\ndeltaT: 1\nwriteInterval: 1\nlogInterval: 0\n");
    ASSERT_TRUE(e5);
    EXPECT_EQ(e5->location().keyPath, "logInterval");
}

TEST_F(TimeControl, FractionalWriteIntervalWithTimeStepIsInputError) {
    auto e = timeError("endTime: 1\ndeltaT: 0.1\nwriteControl: timeStep\nwriteInterval: 2.5\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "writeInterval 2.5 must be a whole number of steps with "
                            "writeControl: timeStep");
    EXPECT_EQ(e->location().keyPath, "writeInterval");
    EXPECT_EQ(e->location().file, "system/controlDict.yaml");
    EXPECT_EQ(e->location().line, 5);
    EXPECT_CONTAINS(e->hint(), "adjustableRunTime");
    // timeStep is the default writeControl.
    auto e2 = timeError("endTime: 1\ndeltaT: 0.1\nwriteInterval: 0.1\n");
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->location().keyPath, "writeInterval");
    // Seconds are fine with the run-time controls, whole numbers with timeStep.
    EXPECT_NO_THROW((void)makeTime("endTime: 1\ndeltaT: 0.1\nwriteInterval: 3\n"));
    EXPECT_NO_THROW((void)makeTime("endTime: 1\ndeltaT: 0.1\nwriteInterval: 2.5\n"
                                   "writeControl: runTime\n"));
}

TEST_F(TimeControl, DeltaTLargerThanMaxDeltaTIsInputError) {
    auto e = timeError("endTime: 1\ndeltaT: 0.2\nmaxDeltaT: 0.1\nwriteInterval: 1\n");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "deltaT 0.2 is larger than maxDeltaT 0.1");
    EXPECT_EQ(e->location().keyPath, "deltaT");
    EXPECT_EQ(e->location().line, 3);
    EXPECT_EQ(e->hint(), "make deltaT <= maxDeltaT");
    EXPECT_NO_THROW((void)makeTime("endTime: 1\ndeltaT: 0.1\nmaxDeltaT: 0.1\nwriteInterval: 1\n"));
}

// -- adjustableRunTime ----------------------------------------------------------------------------

TEST_F(TimeControl, AdjustableRunTimeLandsExactlyOnWriteTimes) {
    Time time = makeTime(adjustable);
    EXPECT_BITWISE_EQ(time.nextWriteTime(), 0.1);
    const std::vector<Step> steps = runLoop(time, [](long) { return 0.03; });
    const std::vector<double> writes = writeTimes(steps);
    ASSERT_EQ(writes.size(), 10u);
    for (std::size_t k = 1; k <= writes.size(); ++k)
        EXPECT_BITWISE_EQ(writes[k - 1], static_cast<double>(k) * 0.1);
    // Four equal steps of 0.025 per interval, none longer than the module's step.
    EXPECT_EQ(steps.size(), 40u);
    double previous = 0.0;
    for (const Step& s : steps) {
        EXPECT_LE(s.dt, 0.03);
        EXPECT_NEAR(s.dt, 0.025, 1e-15);
        EXPECT_LE(s.t, 1.0);
        EXPECT_GT(s.t, previous);
        previous = s.t;
        // A write exactly when the time is a multiple of the interval, never otherwise.
        const double k = std::round(s.t / 0.1);
        const bool onMultiple = bits(s.t) == bits(k * 0.1);
        EXPECT_EQ(s.write, onMultiple) << "t = " << s.t;
    }
    EXPECT_BITWISE_EQ(steps.back().t, 1.0);
    EXPECT_EQ(steps.back().index, 40);
    EXPECT_FALSE(time.running());
    EXPECT_BITWISE_EQ(time.value(), time.endTime());
}

TEST_F(TimeControl, AdjustableRunTimeWithVaryingModuleStep) {
    Time time = makeTime("endTime: 0.98\ndeltaT: 0.01\nwriteControl: adjustableRunTime\n"
                         "writeInterval: 0.05\n");
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> dist(0.004, 0.037);
    std::vector<double> moduleSteps;
    const std::vector<Step> steps = runLoop(time, [&](long) {
        moduleSteps.push_back(dist(rng));
        return moduleSteps.back();
    });
    ASSERT_FALSE(steps.empty());
    const std::vector<double> writes = writeTimes(steps);
    ASSERT_EQ(writes.size(), 19u);
    for (std::size_t k = 1; k <= writes.size(); ++k)
        EXPECT_BITWISE_EQ(writes[k - 1], static_cast<double>(k) * 0.05);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        EXPECT_LE(steps[i].dt, moduleSteps[i] * (1.0 + 1e-6)) << "step " << i;
        EXPECT_LE(steps[i].t, 0.98) << "step " << i;
        const double k = std::round(steps[i].t / 0.05);
        EXPECT_EQ(steps[i].write, bits(steps[i].t) == bits(k * 0.05)) << "t = " << steps[i].t;
    }
    // The last step ends exactly at endTime (not a write time: writeAtEnd is the driver's job).
    EXPECT_BITWISE_EQ(steps.back().t, 0.98);
    EXPECT_FALSE(steps.back().write);
    EXPECT_FALSE(time.running());
}

TEST_F(TimeControl, AdjustableRunTimeWithFixedStep) {
    Time time = makeTime(adjustable + "adjustTimeStep: false\n");
    const std::vector<Step> steps = runLoop(time, [](long) { return 1.0; });
    const std::vector<double> writes = writeTimes(steps);
    ASSERT_EQ(writes.size(), 10u);
    for (std::size_t k = 1; k <= writes.size(); ++k)
        EXPECT_BITWISE_EQ(writes[k - 1], static_cast<double>(k) * 0.1);
    // The fixed step is kept, only shortened to land on the write times.
    ASSERT_GE(steps.size(), 4u);
    EXPECT_EQ(steps[0].dt, 0.03);
    EXPECT_EQ(steps[1].dt, 0.03);
    EXPECT_EQ(steps[2].dt, 0.03);
    EXPECT_NEAR(steps[3].dt, 0.01, 1e-15);
    for (const Step& s : steps) {
        EXPECT_LE(s.dt, 0.03);
        EXPECT_LE(s.t, 1.0);
    }
    EXPECT_BITWISE_EQ(steps.back().t, 1.0);
}

TEST_F(TimeControl, MaxDeltaTCapsTheModuleStep) {
    Time time = makeTime("endTime: 0.1\ndeltaT: 0.01\nmaxDeltaT: 0.02\n"
                         "writeControl: adjustableRunTime\nwriteInterval: 0.1\n");
    const std::vector<Step> steps = runLoop(time, [](long) { return 1.0; });
    ASSERT_EQ(steps.size(), 5u);
    for (const Step& s : steps)
        EXPECT_LE(s.dt, 0.02 * (1.0 + 1e-9)); // the last one may take the rounding remainder
    EXPECT_BITWISE_EQ(steps.back().t, 0.1);
    EXPECT_TRUE(steps.back().write);
}

TEST_F(TimeControl, InvalidModuleStepFallsBackToDeltaT) {
    for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                       -std::numeric_limits<double>::infinity()}) {
        Time time = makeTime("endTime: 10\ndeltaT: 0.01\nmaxDeltaT: 0.5\nwriteInterval: 100\n");
        EXPECT_EQ(time.nextDeltaT(bad), 0.01) << bad;
    }
    // No limit from the module: maxDeltaT.
    Time unlimited = makeTime("endTime: 10\ndeltaT: 0.01\nmaxDeltaT: 0.5\nwriteInterval: 100\n");
    EXPECT_EQ(unlimited.nextDeltaT(std::numeric_limits<double>::infinity()), 0.5);
    EXPECT_EQ(unlimited.nextDeltaT(great), 0.5);
    Time fixed = makeTime("endTime: 10\ndeltaT: 0.01\nadjustTimeStep: false\nwriteInterval: 1\n");
    EXPECT_EQ(fixed.nextDeltaT(0.5), 0.01);
    EXPECT_EQ(fixed.nextDeltaT(1e-6), 0.01);
}

TEST_F(TimeControl, NextDeltaTLandsOnExtraTargets) {
    Time time = makeTime(adjustable);
    const std::vector<double> targets{0.05};
    double dt = time.nextDeltaT(0.03, targets);
    EXPECT_NEAR(dt, 0.025, 1e-15);
    time.advance(dt);
    dt = time.nextDeltaT(0.03, targets);
    time.advance(dt);
    EXPECT_NEAR(time.value(), 0.05, 1e-15);
    EXPECT_FALSE(time.writeTime());
    // Past targets are ignored.
    dt = time.nextDeltaT(0.03, targets);
    EXPECT_NEAR(dt, 0.025, 1e-15);
}

TEST_F(TimeControl, NeverOvershootsEndTime) {
    for (const char* control : {"timeStep", "runTime", "adjustableRunTime"}) {
        const std::string interval =
            std::string(control) == "timeStep" ? "writeInterval: 7\n" : "writeInterval: 0.3\n";
        Time time = makeTime(std::string("endTime: 1.013\ndeltaT: 0.007\nwriteControl: ") +
                             control + "\n" + interval);
        const std::vector<Step> steps =
            runLoop(time, [](long n) { return 0.007 + 1e-4 * static_cast<double>(n % 5); });
        ASSERT_FALSE(steps.empty()) << control;
        for (const Step& s : steps)
            EXPECT_LE(s.t, 1.013) << control;
        EXPECT_BITWISE_EQ(steps.back().t, 1.013);
        EXPECT_FALSE(time.running()) << control;
    }
}

// -- runTime and timeStep
// ----------------------------------------------------------------------------

TEST_F(TimeControl, RunTimeWritesOncePerIntervalCrossed) {
    Time time = makeTime("endTime: 1.0\ndeltaT: 0.03\nwriteControl: runTime\nwriteInterval: 0.1\n");
    EXPECT_EQ(time.nextWriteTime(), great);
    const std::vector<Step> steps = runLoop(time, [](long) { return 0.03; });
    // The steps are not shortened to land on write times.
    for (std::size_t i = 0; i + 1 < steps.size(); ++i)
        EXPECT_EQ(steps[i].dt, 0.03) << "step " << i;
    EXPECT_BITWISE_EQ(steps.back().t, 1.0);
    int written = 0;
    double previous = 0.0;
    for (const Step& s : steps) {
        const long before = static_cast<long>(std::floor(previous / 0.1 + 1e-9));
        const long after = static_cast<long>(std::floor(s.t / 0.1 + 1e-9));
        EXPECT_EQ(s.write, after > before) << "t = " << s.t;
        written += s.write ? 1 : 0;
        previous = s.t;
    }
    EXPECT_EQ(written, 10);
}

TEST_F(TimeControl, RunTimeWithStepsLongerThanTheInterval) {
    Time time = makeTime("endTime: 1.0\ndeltaT: 0.25\nwriteControl: runTime\nwriteInterval: 0.1\n");
    const std::vector<Step> steps = runLoop(time, [](long) { return 0.25; });
    ASSERT_EQ(steps.size(), 4u);
    for (const Step& s : steps)
        EXPECT_TRUE(s.write) << "t = " << s.t;
}

TEST_F(TimeControl, TimeStepWritesEveryNSteps) {
    Time time = makeTime("endTime: 0.23\ndeltaT: 0.01\nwriteControl: timeStep\nwriteInterval: 5\n");
    const std::vector<Step> steps = runLoop(time, [](long) { return 0.01; });
    ASSERT_EQ(steps.size(), 23u);
    std::vector<long> writtenAt;
    for (const Step& s : steps)
        if (s.write)
            writtenAt.push_back(s.index);
    EXPECT_EQ(writtenAt, (std::vector<long>{5, 10, 15, 20}));
    EXPECT_NEAR(steps.back().t, 0.23, 1e-15);
    EXPECT_BITWISE_EQ(steps.back().t, 0.23);
}

// -- restart --------------------------------------------------------------------------------------

TEST_F(TimeControl, SetStartRestoresWriteBookkeeping) {
    Time time = makeTime(adjustable);
    time.setStart(0.4, 40);
    EXPECT_EQ(time.value(), 0.4);
    EXPECT_EQ(time.timeIndex(), 40);
    EXPECT_FALSE(time.writeTime());
    EXPECT_BITWISE_EQ(time.nextWriteTime(), 5 * 0.1);
    const std::vector<Step> steps = runLoop(time, [](long) { return 0.03; });
    const std::vector<double> writes = writeTimes(steps);
    ASSERT_EQ(writes.size(), 6u);
    for (std::size_t i = 0; i < writes.size(); ++i)
        EXPECT_BITWISE_EQ(writes[i], static_cast<double>(i + 5) * 0.1);
    EXPECT_EQ(steps.front().index, 41);

    // Between write times, and on the rounding side of one.
    Time between = makeTime(adjustable);
    between.setStart(0.45, 45);
    EXPECT_BITWISE_EQ(between.nextWriteTime(), 5 * 0.1);
    Time rounded = makeTime(adjustable);
    rounded.setStart(0.3, 30); // 0.3 < 3 * 0.1 in binary
    EXPECT_BITWISE_EQ(rounded.nextWriteTime(), 4 * 0.1);
    rounded.setStart(3 * 0.1, 30);
    EXPECT_BITWISE_EQ(rounded.nextWriteTime(), 4 * 0.1);
}

TEST_F(TimeControl, RestartFollowsTheUnbrokenRunBitwise) {
    Time unbroken = makeTime(adjustable);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> dist(0.01, 0.04);
    std::vector<double> moduleSteps(1000);
    for (double& d : moduleSteps)
        d = dist(rng);
    const std::vector<Step> all =
        runLoop(unbroken, [&](long n) { return moduleSteps[static_cast<std::size_t>(n)]; });
    // Restart from the fourth write.
    std::size_t restartAt = 0;
    int seen = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].write && ++seen == 4) {
            restartAt = i;
            break;
        }
    ASSERT_EQ(seen, 4);
    EXPECT_BITWISE_EQ(all[restartAt].t, 4 * 0.1);
    Time restarted = makeTime(adjustable);
    restarted.setStart(all[restartAt].t, all[restartAt].index);
    const std::vector<Step> rest = runLoop(restarted, [&](long n) {
        return moduleSteps[restartAt + 1 + static_cast<std::size_t>(n)];
    });
    ASSERT_EQ(rest.size(), all.size() - restartAt - 1);
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const Step& a = all[restartAt + 1 + i];
        EXPECT_BITWISE_EQ(rest[i].t, a.t);
        EXPECT_BITWISE_EQ(rest[i].dt, a.dt);
        EXPECT_EQ(rest[i].index, a.index);
        EXPECT_EQ(rest[i].write, a.write);
    }
}

TEST_F(TimeControl, StateRoundTrip) {
    Time original = makeTime(adjustable);
    for (int i = 0; i < 17; ++i) {
        const double dt = original.nextDeltaT(0.03 - 1e-4 * i);
        original.advance(dt);
    }
    StateWriter writer;
    original.writeState(writer);
    EXPECT_TRUE(writer.has("time.value"));
    EXPECT_TRUE(writer.has("time.index"));
    EXPECT_TRUE(writer.has("time.deltaT"));
    EXPECT_TRUE(writer.has("time.writeIndex"));
    const fs::path file = tempFile("state.fvp");
    writer.write(file);
    const StateReader reader = StateReader::read(file);

    Time restored = makeTime(adjustable);
    restored.readState(reader);
    EXPECT_BITWISE_EQ(restored.value(), original.value());
    EXPECT_EQ(restored.timeIndex(), original.timeIndex());
    EXPECT_BITWISE_EQ(restored.deltaT(), original.deltaT());
    EXPECT_BITWISE_EQ(restored.nextWriteTime(), original.nextWriteTime());
    EXPECT_FALSE(restored.writeTime());
    EXPECT_EQ(restored.timeName(), original.timeName());

    const std::vector<Step> a = runLoop(original, [](long) { return 0.027; });
    const std::vector<Step> b = runLoop(restored, [](long) { return 0.027; });
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_BITWISE_EQ(b[i].t, a[i].t);
        EXPECT_BITWISE_EQ(b[i].dt, a[i].dt);
        EXPECT_EQ(b[i].index, a[i].index);
        EXPECT_EQ(b[i].write, a[i].write);
    }
}

TEST_F(TimeControl, ReadStateWithoutWriteIndexFallsBackToSetStart) {
    StateWriter writer;
    writer.put("time.value", 0.4);
    writer.put("time.index", std::int64_t{40});
    const fs::path file = tempFile("old.fvp");
    writer.write(file);
    Time time = makeTime(adjustable);
    time.readState(StateReader::read(file));
    EXPECT_EQ(time.value(), 0.4);
    EXPECT_EQ(time.timeIndex(), 40);
    EXPECT_EQ(time.deltaT(), 0.03); // the setting, as nothing was stored
    EXPECT_BITWISE_EQ(time.nextWriteTime(), 5 * 0.1);
}

// Found by fuzzStateReader (tests/fuzz/regressions/fuzzStateReader/crash-hugeTimeValue): a state
// with time.value -4.5e269 (or 1e300, or NaN) made readState cast floor(value / writeInterval) to
// long, undefined behaviour (UBSan: "outside the range of representable values"). Now an IoError
// naming the file; a bad index or deltaT is refused too, and the Time is left unchanged.
TEST_F(TimeControl, ReadStateRefusesTimesItCannotCount) {
    struct Case {
        double value;
        std::int64_t index;
        double deltaT;
        const char* message;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const Case& c :
         {Case{1e300, 1, 0.01, "more than 9e18 write intervals"},
          Case{nan, 1, 0.01, "not a finite time"}, Case{-inf, 1, 0.01, "not a finite time"},
          Case{0.5, -3, 0.01, "negative step count"}, Case{0.5, 1, 0.0, "not a positive time step"},
          Case{0.5, 1, nan, "not a positive time step"}}) {
        StateWriter writer;
        writer.put("time.value", c.value);
        writer.put("time.index", c.index);
        writer.put("time.deltaT", c.deltaT);
        const fs::path file = tempFile("bad.fvp");
        writer.write(file);
        Time time = makeTime(adjustable);
        try {
            time.readState(StateReader::read(file));
            ADD_FAILURE() << "accepted time.value " << c.value << ", index " << c.index
                          << ", deltaT " << c.deltaT;
        } catch (const IoError& e) {
            EXPECT_CONTAINS(e.message(), c.message);
            EXPECT_EQ(e.where(), file.string());
        }
        EXPECT_EQ(time.value(), 0.0);
        EXPECT_EQ(time.timeIndex(), 0);
    }
}

TEST_F(TimeControl, TimesBeyondCountableWriteIntervalsAreRefused) {
    auto e = timeError("endTime: 1e300\ndeltaT: 0.03\nwriteControl: runTime\nwriteInterval: 0.1\n");
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "endTime 1e+300 s is more than 9e18 write intervals");
    EXPECT_EQ(e->location().keyPath, "endTime");
    // Counted in steps, a huge endTime is fine.
    EXPECT_NO_THROW((void)makeTime("endTime: 1e300\ndeltaT: 0.03\nwriteInterval: 10\n"));
    Time time = makeTime(adjustable);
    EXPECT_THROW(time.setStart(1e300, 0), IoError);
}

TEST_F(TimeControl, RestartWithChangedWriteIntervalWritesOnNewMultiples) {
    // An unbroken run with writeInterval 0.1 saves its state at t = 0.4 ...
    Time first = makeTime(adjustable);
    first.setStart(0.4, 40);
    StateWriter writer;
    first.writeState(writer);
    const fs::path file = tempFile("state.fvp");
    writer.write(file);
    const StateReader reader = StateReader::read(file);

    // ... and the user restarts it with another writeInterval.
    Time finer = makeTime("endTime: 1.0\ndeltaT: 0.03\nwriteControl: adjustableRunTime\n"
                          "writeInterval: 0.05\n");
    finer.readState(reader);
    Time coarser = makeTime("endTime: 1.0\ndeltaT: 0.03\nwriteControl: adjustableRunTime\n"
                            "writeInterval: 0.2\n");
    coarser.readState(reader);
    EXPECT_BITWISE_EQ(finer.nextWriteTime(), 9 * 0.05);
    EXPECT_BITWISE_EQ(coarser.nextWriteTime(), 3 * 0.2);
    const std::vector<double> finerWrites = writeTimes(runLoop(finer, [](long) { return 0.03; }));
    ASSERT_FALSE(finerWrites.empty());
    EXPECT_BITWISE_EQ(finerWrites.front(), 9 * 0.05);
    const std::vector<double> coarserWrites =
        writeTimes(runLoop(coarser, [](long) { return 0.03; }));
    ASSERT_EQ(coarserWrites.size(), 3u);
    EXPECT_BITWISE_EQ(coarserWrites.front(), 3 * 0.2);
}

TEST_F(TimeControl, RunningAndEndTime) {
    Time zero = makeTime("endTime: 0\ndeltaT: 0.1\nwriteInterval: 1\n");
    EXPECT_FALSE(zero.running());
    Time t = makeTime("endTime: 0.3\ndeltaT: 0.1\nwriteInterval: 1\n");
    EXPECT_TRUE(t.running());
    t.setStart(0.3, 3);
    EXPECT_FALSE(t.running());
}
