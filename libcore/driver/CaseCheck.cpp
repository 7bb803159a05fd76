#include "libcore/driver/CaseCheck.hpp"

#include "libcore/config/Parameters.hpp"
#include "libcore/driver/Case.hpp"
#include "libcore/driver/Driver.hpp"
#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/selection/Plugins.hpp"
#include "libcore/time/Time.hpp"
#include "libcore/util/Timers.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>
#include <ostream>

namespace fvp {

namespace fs = std::filesystem;

namespace {

constexpr const char* stateFileName = "state.fvp";

CaseProblems::Problem toProblem(const Error& e) {
    CaseProblems::Problem p{e.category(), e.message(), e.where(), e.hint(), std::nullopt};
    if (const auto* input = dynamic_cast<const InputError*>(&e))
        p.location = input->location();
    return p;
}

/// `inner` is `outer` or an entry inside it ("a.b" is inside "a", "a[2]" inside "a").
bool within(const std::string& inner, const std::string& outer) {
    if (inner == outer)
        return true;
    return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
           (inner[outer.size()] == '.' || inner[outer.size()] == '[');
}

/// A problem at the same entry as one recorded, or inside it, or around it: reading an entry
/// whose input was refused fails again (no value, no model chosen).
bool consequenceOf(const CaseProblems::Problem& p, const CaseProblems::Problem& earlier) {
    if (!p.location || !earlier.location || p.location->file != earlier.location->file)
        return false;
    const std::string& a = p.location->keyPath;
    const std::string& b = earlier.location->keyPath;
    if (a.empty() || b.empty())
        return a.empty() && b.empty() && p.message == earlier.message;
    return within(a, b) || within(b, a);
}

} // namespace

void CaseProblems::add(const Error& e) {
    const Problem p = toProblem(e);
    for (const Problem& q : problems_)
        if (consequenceOf(p, q))
            return;
    problems_.push_back(p);
}

void CaseProblems::addToSeries(const std::string& series, const Error& e) {
    if (listed_[series] >= maxListed) {
        ++unlisted_[series];
        return;
    }
    ++listed_[series];
    problems_.push_back(toProblem(e));
}

std::size_t CaseProblems::count() const {
    std::size_t n = problems_.size();
    for (const auto& [series, more] : unlisted_)
        n += more;
    return n;
}

namespace {

/// Runs the start-up stages, each recording its errors and letting the next ones run.
class Checker {
public:
    explicit Checker(CaseProblems& problems) : problems_(problems) {}

    /// Run `f`; an fvp::Error is recorded. False when it threw.
    template <class F> bool stage(F&& f) {
        try {
            f();
            return true;
        } catch (const Error& e) {
            problems_.add(e);
            return false;
        }
    }

    /// A stage that reads dictionaries: every faulty entry is recorded, not just the first, then
    /// whatever the stage threw (unless it is a consequence of those).
    template <class F> bool reading(F&& f) {
        CaseProblems thrown;
        bool ok = true;
        {
            InputErrorCollector collected;
            try {
                f();
            } catch (const Error& e) {
                thrown.add(e);
                ok = false;
            }
            for (const InputError& e : collected.errors())
                problems_.add(e);
        }
        for (const auto& p : thrown.problems())
            addProblem(p);
        return ok;
    }

private:
    void addProblem(const CaseProblems::Problem& p) {
        // Re-create the error so that CaseProblems::add applies its de-duplication.
        if (p.location)
            problems_.add(InputError(p.message, *p.location, p.hint));
        else
            problems_.add(GenericError(p.category, p.message, p.where, p.hint));
    }

    /// An error of a recorded category (I/O, numerical, ...) without its original class.
    class GenericError : public Error {
    public:
        GenericError(std::string category, std::string what, std::string where, std::string hint)
            : Error(std::move(what), std::move(where), std::move(hint)),
              category_(std::move(category)) {}
        const char* category() const override { return category_.c_str(); }

    private:
        std::string category_;
    };

    CaseProblems& problems_;
};

bool wholeMultiple(double interval, double step) {
    const double n = interval / step;
    return std::abs(n - std::round(n)) <= 1e-6 * std::max(1.0, n) && std::round(n) >= 1;
}

/// With a fixed step, output on a time interval that is not a whole number of steps falls at
/// uneven times (or shortens steps to reach them).
void checkTimeControl(const ParameterValues& control, const Time& time, CaseProblems& problems) {
    if (time.adjustTimeStep())
        return;
    const double dt = time.deltaTSetting();
    if (time.writeControl() != WriteControl::TimeStep && !wholeMultiple(time.writeInterval(), dt))
        problems.add(control.error(
            "writeInterval",
            fmt::format("writeInterval {} s is not a whole number of steps of deltaT {} s "
                        "(adjustTimeStep: false)",
                        time.writeInterval(), dt),
            "make writeInterval a multiple of deltaT, or write every N steps with writeControl: "
            "timeStep"));
    for (const ModelChoice& f : control.models("functions")) {
        if (!f.wrapper)
            continue;
        const std::string& wc = f.wrapper->word("writeControl");
        const double interval = f.wrapper->real("writeInterval");
        if ((wc == "runTime" || wc == "adjustableRunTime") && !wholeMultiple(interval, dt))
            problems.add(f.wrapper->error(
                "writeInterval",
                fmt::format("writeInterval {} s of function object '{}' is not a whole number of "
                            "steps of deltaT {} s (adjustTimeStep: false)",
                            interval, f.instanceName, dt),
                "make it a multiple of deltaT, or use writeControl: timeStep"));
    }
}

} // namespace

CaseProblems checkCase(const fs::path& caseDir, std::ostream& log) {
    if (!fs::is_directory(caseDir))
        throw InputError(fmt::format("case directory '{}' does not exist", caseDir.string()),
                         InputLocation{caseDir.string(), {}, -1, -1},
                         "give the case directory with --case, or run from inside it");
    CaseProblems problems;
    Checker check(problems);
    const Case c(caseDir);
    log << fmt::format("Checking case {}\n", c.dir().string());

    std::optional<Dictionary> controlDict;
    check.stage([&] {
        controlDict = c.dictionary("system/controlDict.yaml", "run control: solver, times, output");
    });
    if (!controlDict)
        return problems;
    log << "  system/controlDict.yaml\n";
    check.stage([&] { loadPlugins(controlDict->optional("libs"), c.dir()); });
    check.stage([&] { checkSolverBlock(*controlDict); });
    std::optional<ParameterValues> control;
    std::optional<Time> time;
    std::string solverType;
    check.reading([&] {
        control = Time::schema().read(*controlDict);
        solverType = control->model("solver").type;
        time.emplace(*control);
    });
    if (solverType.empty())
        return problems; // without a solver nothing else is known to be read

    // Without valid time settings the module still reads (and so checks) its dictionaries,
    // on stand-in times; its state is not read.
    const bool standIn = !time.has_value();
    std::optional<ParameterValues> standInControl;
    if (standIn) {
        InputErrorCollector ignored;
        standInControl = Time::schema().read(Dictionary::fromString(
            fmt::format("solver: {}\nendTime: 1\ndeltaT: 1\nwriteInterval: 1\n", solverType),
            "system/controlDict.yaml", c.roots()));
        time.emplace(*standInControl);
    } else {
        checkTimeControl(*control, *time, problems);
    }
    const ParameterValues& effectiveControl = standIn ? *standInControl : *control;

    Timers timers;
    RunContext context{c, *time, timers};
    std::unique_ptr<SolverModule> module;
    log << fmt::format("  the dictionaries of solver {}\n", solverType);
    check.reading([&] {
        module =
            SolverModule::Factory::instance().create(effectiveControl.model("solver"), context);
    });

    // The start state, when the pre-processing has written one.
    const auto times = listTimeDirectories(c.dir(), stateFileName);
    if (times.empty()) {
        log << fmt::format("  no time directory with a {} yet: the initial state is not checked "
                           "(write it with particleGen)\n",
                           stateFileName);
        return problems;
    }
    if (standIn)
        return problems;
    const TimeDir* start = nullptr;
    std::optional<StateReader> state;
    check.stage([&] {
        start = &startDirectory(times, *time, c, *control);
        state.emplace(StateReader::read(start->path / stateFileName));
        if (state->has("time.value"))
            time->readState(*state);
        else
            time->setStart(start->value, 0);
        log << fmt::format("  the state of time {} ({}/{})\n", start->name, start->name,
                           stateFileName);
        checkEndTime(*time, *control, start->name);
    });
    if (!state || !module)
        return problems;
    bool stateRead = check.reading([&] { module->readState(*state); });
    if (!stateRead)
        return problems;
    check.stage([&] { module->checkSetup(problems, start->name + "/" + stateFileName); });

    const FunctionObjectContext foContext{c, start->name, time->value()};
    std::vector<std::unique_ptr<FunctionObject>> functions;
    check.reading(
        [&] { functions = createFunctionObjects(control->models("functions"), foContext); });
    const RunState runState{c,           *module, time->value(), time->timeIndex(), time->deltaT(),
                            start->name, false};
    for (const auto& f : functions)
        check.stage([&] { f->check(runState); });
    if (!functions.empty())
        log << fmt::format("  {} function object(s)\n", functions.size());
    return problems;
}

} // namespace fvp
