#include "libcore/driver/Driver.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/selection/Plugins.hpp"
#include "libcore/time/Time.hpp"
#include "libcore/util/Timers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>
#include <unistd.h>

namespace fvp {

namespace fs = std::filesystem;

namespace {

constexpr const char* stateFileName = "state.fvp";
volatile std::sig_atomic_t stopSignal = 0;

extern "C" void onStopSignal(int sig) {
    stopSignal = sig;
}

/// Installs the stop handlers for the lifetime of a run and restores the previous ones.
class SignalGuard {
public:
    SignalGuard() {
        stopSignal = 0;
        struct sigaction sa {};
        sa.sa_handler = onStopSignal;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = 0;
        sigaction(SIGINT, &sa, &oldInt_);
        sigaction(SIGTERM, &sa, &oldTerm_);
    }
    ~SignalGuard() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
    }
    SignalGuard(const SignalGuard&) = delete;
    SignalGuard& operator=(const SignalGuard&) = delete;

private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

std::string formatDuration(double s) {
    if (!std::isfinite(s) || s < 0)
        return "--";
    const long total = static_cast<long>(s + 0.5);
    if (total >= 3600)
        return fmt::format("{}h{:02}m", total / 3600, (total / 60) % 60);
    if (total >= 60)
        return fmt::format("{}m{:02}s", total / 60, total % 60);
    return fmt::format("{}s", total);
}

} // namespace

const TimeDir& startDirectory(const std::vector<TimeDir>& times, const Time& time, const Case& c,
                              const ParameterValues& control) {
    if (times.empty())
        throw InputError(
            fmt::format("no time directory with a state file ({}) in case '{}'", stateFileName,
                        c.dir().string()),
            InputLocation{"system/controlDict.yaml", "startFrom", -1, -1},
            "create the initial state first (run the case's pre-processing, e.g. particleGen, "
            "which writes 0/" +
                std::string(stateFileName) + ")");
    switch (time.startFrom()) {
    case StartFrom::FirstTime:
        return times.front();
    case StartFrom::LatestTime:
        return times.back();
    case StartFrom::StartTime: {
        const double t0 = time.startTimeSetting();
        for (const auto& t : times)
            if (t.name == time.timeName(t0) || std::abs(t.value - t0) <= 1e-12 * (1 + std::abs(t0)))
                return t;
        std::string names;
        for (const auto& t : times)
            names += (names.empty() ? "" : ", ") + t.name;
        throw control.error("startTime", fmt::format("no time directory for startTime {}", t0),
                            "available times: " + names +
                                "; set startTime to one of them, or startFrom: latestTime");
    }
    }
    return times.back();
}

void checkSolverBlock(const Dictionary& controlDict) {
    // A solver module's schema documents its property files (fvpInfo solver <name>); its
    // parameters are read from constant/ and system/, never from a block in controlDict, where
    // they would be validated and then ignored.
    if (const Dictionary solverDict = controlDict.optional("solver");
        solverDict.isMap() && solverDict.has("type")) {
        const std::string type = solverDict.get<std::string>("type");
        if (solverDict.has(type))
            throw solverDict.errorAt(
                type,
                fmt::format("the parameters of solver '{}' do not go in system/controlDict.yaml",
                            type),
                fmt::format("move them to the solver's property files (fvpInfo solver {} lists "
                            "them) and write just 'solver: {}'",
                            type, type));
    }
}

void checkEndTime(const Time& time, const ParameterValues& control, const std::string& startName) {
    if (time.endTime() < time.value())
        throw control.error("endTime",
                            fmt::format("endTime {} s is before the start time {} s (time "
                                        "directory {})",
                                        time.endTime(), time.value(), startName),
                            "set endTime after the start time, or start from an earlier time "
                            "(startFrom: startTime)");
}

namespace {

struct TimeInfo {
    std::string application;
    std::string name;
    double value;
    long index;
    double deltaT;
};

/// The content of a time directory: the state file and a human-readable time.yaml.
void fillTimeDirectory(const fs::path& dir, const StateWriter& state, const TimeInfo& info) {
    state.write(dir / stateFileName);
    std::ofstream out(dir / "time.yaml");
    out << fmt::format("# written by {}; the state itself is in {}\nvalue: {:.17g}\n"
                       "name: \"{}\"\nindex: {}\ndeltaT: {:.17g}\n",
                       info.application, stateFileName, info.value, info.name, info.index,
                       info.deltaT);
    if (!out.flush())
        throw IoError("cannot write time.yaml", (dir / "time.yaml").string(),
                      "check the free space and the permissions of the case directory");
}

/// The state at the start of the step being taken: what a failed step falls back to.
struct LastGood {
    StateWriter state;
    TimeInfo info;
};

/// Write the last good state of a failed run to <case>/crash/<name>/ (a free name: an earlier
/// crash directory is never replaced) with the error in error.txt; returns the path relative
/// to the case.
std::string writeLastGood(const Case& c, LastGood& lastGood, const Error& failure) {
    const fs::path crashDir = c.dir() / lastGoodDirectory;
    std::string name = lastGood.info.name;
    for (int k = 2; fs::exists(crashDir / name); ++k)
        name = fmt::format("{}-{}", lastGood.info.name, k);
    writeTimeDirectoryAtomically(crashDir, name, [&](const fs::path& dir) {
        fillTimeDirectory(dir, lastGood.state, lastGood.info);
        std::ofstream err(dir / "error.txt");
        err << lastGood.info.application << ": " << failure.paragraph() << "\n";
    });
    return (fs::path(lastGoodDirectory) / name).string();
}

} // namespace

RunResult runCase(const DriverOptions& options, std::ostream& log) {
    const auto wallStart = std::chrono::steady_clock::now();
    auto wallSeconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    };

    if (!fs::is_directory(options.caseDir))
        throw InputError(
            fmt::format("case directory '{}' does not exist", options.caseDir.string()),
            InputLocation{options.caseDir.string(), {}, -1, -1},
            "give the case directory with --case, or run from inside it");
    Case runCase(options.caseDir);
    const Dictionary controlDict =
        runCase.dictionary("system/controlDict.yaml", "run control: solver, times, output");

    // Plugins first: they may provide the solver and function objects named below.
    loadPlugins(controlDict.optional("libs"), runCase.dir());
    checkSolverBlock(controlDict);
    const ParameterValues control = Time::schema().read(controlDict);
    Time time(control);
    Timers timers;

    const ModelChoice& solverChoice = control.model("solver");

    if (!options.requiredSolver.empty() && solverChoice.type != options.requiredSolver)
        throw control.error(
            "solver",
            fmt::format("{} runs '{}' cases, but this case's solver is '{}'", options.application,
                        options.requiredSolver, solverChoice.type),
            fmt::format("run it with fvpRun, or set 'solver: {}'", options.requiredSolver));

    log << fmt::format("{} — OpenFVP\nCase: {}\n\n", options.application, runCase.dir().string());
    log << "system/controlDict.yaml (effective values):\n";
    control.print(log);
    log << "\n";

    // Start state.
    const auto times = listTimeDirectories(runCase.dir(), stateFileName);
    const TimeDir& start = startDirectory(times, time, runCase, control);
    const StateReader state = StateReader::read(start.path / stateFileName);
    if (state.has("time.value"))
        time.readState(state);
    else
        time.setStart(start.value, 0);
    log << fmt::format("Starting from time {} ({})\n", start.name, start.path.string());
    checkEndTime(time, control, start.name);

    RunContext context{runCase, time, timers};
    std::unique_ptr<SolverModule> module =
        SolverModule::Factory::instance().create(solverChoice, context);
    module->readState(state);
    module->printSetup(log);

    const FunctionObjectContext foContext{runCase, start.name, time.value()};
    auto functions = createFunctionObjects(control.models("functions"), foContext);
    auto runState = [&](bool writeTime) {
        return RunState{runCase,       *module,    time.value(), time.timeIndex(),
                        time.deltaT(), start.name, writeTime};
    };
    {
        auto t = timers.scope("functionObjects");
        for (auto& f : functions)
            f->check(runState(false));
        for (auto& f : functions)
            f->start(runState(false));
    }

    RunResult result;
    std::string lastWrittenName = start.name;
    double lastWrittenValue = start.value;
    // The name of time t: more digits when the default precision would repeat the last name
    // of another time. The same time is the same name: a start directory's name (0.8869) and
    // the value restored from its state (0.88689999999999...) differ in the last bits, and a
    // crash right after the start got a second name for that time.
    auto isLastWritten = [&](double t) {
        return std::abs(t - lastWrittenValue) <= 1e-12 * (1 + std::abs(t));
    };
    auto uniqueTimeName = [&](double t) {
        int precision = time.precision();
        std::string name = timeName(t, precision);
        const bool sameTime = isLastWritten(t);
        while (name == lastWrittenName && !sameTime && precision < 17)
            name = timeName(t, ++precision);
        return name;
    };
    auto writeNow = [&] {
        auto t = timers.scope("write");
        const std::string name = uniqueTimeName(time.value());
        StateWriter w;
        time.writeState(w);
        module->writeState(w);
        writeTimeDirectoryAtomically(runCase.dir(), name, [&](const fs::path& dir) {
            fillTimeDirectory(
                dir, w,
                TimeInfo{options.application, name, time.value(), time.timeIndex(), time.deltaT()});
        });
        lastWrittenName = name;
        lastWrittenValue = time.value();
        result.lastWritten = name;
        if (time.purgeWrite() > 0)
            purgeTimeDirectories(runCase.dir(), static_cast<std::size_t>(time.purgeWrite()),
                                 {start.name});
    };

    const bool tty = isatty(STDOUT_FILENO) && !std::getenv("CI");
    const double t0 = time.value();
    const double workPerStep = module->workPerStep();
    double work = 0.0;
    SignalGuard signals;

    // Hidden leftovers of writes or purges that a kill interrupted (never listed as times).
    removeTimeDirectoryLeftovers(runCase.dir());
    removeTimeDirectoryLeftovers(runCase.dir() / lastGoodDirectory);

    // Kept over the steps, so that the loop allocates nothing once warm (docs/performance.md,
    // "Allocations in the step").
    LastGood lastGood;
    lastGood.info.application = options.application;
    std::vector<double> targets;
    targets.reserve(functions.size());
    RunState stepState = runState(false);
    log << fmt::format("\nStarting time loop (endTime {} s)\n", time.endTime());
    while (time.running()) {
        {
            // The state at the start of the step, for the crash directory: the whole state,
            // refilled into the same StateWriter, which reuses its entries (no allocation once
            // the payloads have their sizes; the file is that of a fresh writer).
            auto t = timers.scope("lastGood");
            lastGood.state.clear();
            time.writeState(lastGood.state);
            module->writeState(lastGood.state);
            lastGood.info.name.clear();
            lastGood.info.value = time.value();
            lastGood.info.index = time.timeIndex();
            lastGood.info.deltaT = time.deltaT();
        }
        targets.clear();
        for (const auto& f : functions)
            targets.push_back(f->nextTargetTime(time.value()));
        const double dt = time.nextDeltaT(module->maxDeltaT(), targets);
        try {
            auto t = timers.scope("solve");
            module->solve(time.value(), dt);
        } catch (NumericalError& e) {
            try {
                lastGood.info.name = uniqueTimeName(lastGood.info.value);
                const std::string where = writeLastGood(runCase, lastGood, e);
                const std::string saved =
                    fmt::format("the last good state (step {}, time {:.9g} s) is in {}/; ",
                                lastGood.info.index, lastGood.info.value, where);
                e.setNote(saved +
                          (isLastWritten(lastGood.info.value)
                               ? fmt::format("it equals time directory {}/, from which "
                                             "startFrom: latestTime restarts",
                                             lastWrittenName)
                               : fmt::format("the last time directory written is {}/. To "
                                             "continue from the last good state once the cause "
                                             "is fixed, copy it into the case: cp -r {} {}",
                                             lastWrittenName, where, lastGood.info.name)));
            } catch (const Error& io) {
                e.setNote("the last good state could not be written: " + io.paragraph());
            }
            log << std::flush;
            throw;
        }
        time.advance(dt);
        ++result.steps;
        work += workPerStep;

        {
            auto t = timers.scope("functionObjects");
            stepState.time = time.value();
            stepState.timeIndex = time.timeIndex();
            stepState.deltaT = time.deltaT();
            stepState.writeTime = time.writeTime();
            for (auto& f : functions)
                f->update(stepState);
        }
        if (time.writeTime())
            writeNow();

        if (result.steps % time.logInterval() == 0 || !time.running()) {
            const double wall = wallSeconds();
            std::string line = fmt::format("Time = {:<12} step {:<8} deltaT = {:<11.5g}",
                                           time.timeName(), time.timeIndex(), dt);
            const std::string summary = module->stepSummary();
            if (!summary.empty())
                line += "  " + summary;
            line += fmt::format("  wall {:.2f} s", wall);
            if (tty)
                log << "\r\033[K";
            // Flushed per line: `tail -f log.<solver>` follows a run written to a file.
            log << line << (time.writeTime() ? "  [written]" : "") << "\n" << std::flush;
            if (tty) {
                const double frac = (time.value() - t0) / std::max(time.endTime() - t0, 1e-300);
                const int width = 30;
                const int filled = static_cast<int>(std::clamp(frac, 0.0, 1.0) * width);
                const double eta = frac > 0 ? wall * (1 - frac) / frac : -1;
                log << fmt::format("[{}{}] {:5.1f}%  ETA {}", std::string(filled, '#'),
                                   std::string(width - filled, '.'), 100 * frac,
                                   formatDuration(eta))
                    << std::flush;
            }
        }

        if (options.maxSteps > 0 && result.steps >= options.maxSteps && time.running()) {
            result.stoppedByMaxSteps = true;
            if (lastWrittenValue != time.value())
                writeNow();
            if (tty)
                log << "\n";
            log << fmt::format("\nStopped after {} steps (--max-steps) at time {} s: state "
                               "written to {}/.\n",
                               result.steps, time.timeName(), lastWrittenName);
            break;
        }
        if (stopSignal != 0) {
            result.signal = stopSignal;
            if (lastWrittenValue != time.value())
                writeNow();
            if (tty)
                log << "\n";
            log << fmt::format("\nStopped by {} at time {} s: state written to {}/.\n"
                               "Restart with 'startFrom: latestTime' in system/controlDict.yaml.\n",
                               result.signal == SIGINT ? "SIGINT" : "SIGTERM", time.timeName(),
                               lastWrittenName);
            break;
        }
    }
    if (tty)
        log << "\n";
    if (result.signal == 0 && !result.stoppedByMaxSteps) {
        result.completed = true;
        if (time.writeAtEnd() && lastWrittenValue != time.value())
            writeNow();
    }
    {
        auto t = timers.scope("functionObjects");
        for (auto& f : functions)
            f->end(runState(false));
    }
    result.time = time.value();

    module->printSummary(log);
    const double wall = wallSeconds();
    log << fmt::format("\n{} steps in {:.3f} s wall time", result.steps, wall);
    if (wall > 0 && result.steps > 0)
        log << fmt::format(" ({:.4g} {}-steps per second)", work / wall, module->workUnit());
    log << "\n\nProfile:\n";
    std::ostringstream profile;
    timers.report(profile, wall);
    log << profile.str();
    if (result.completed)
        log << "\nEnd\n";
    log.flush();
    return result;
}

} // namespace fvp
