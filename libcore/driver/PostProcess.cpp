#include "libcore/driver/PostProcess.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/selection/Plugins.hpp"
#include "libcore/time/Time.hpp"
#include "libcore/util/Strings.hpp"
#include "libcore/util/Timers.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <ostream>

namespace fvp {

namespace fs = std::filesystem;

namespace {

const InputLocation funcOption{"command line", "--func", -1, -1};
const InputLocation coeffsOption{"command line", "--coeffs", -1, -1};

/// The `functions:` block of one object built from the command line: type `type`, instance
/// `name`, coefficients `coefficients` (YAML map text, may be empty).
std::vector<ModelChoice> commandLineChoices(const std::string& name, const std::string& type,
                                            const std::string& coefficients) {
    YAML::Node entry;
    entry["type"] = type;
    if (!coefficients.empty()) {
        YAML::Node coeffs;
        try {
            coeffs = YAML::Load(coefficients);
        } catch (const YAML::Exception& e) {
            throw InputError(
                fmt::format("--coeffs '{}' is not valid YAML: {}", coefficients, e.msg),
                coeffsOption,
                "write a YAML map, e.g. --coeffs '{length: 0.26}' (a space after "
                "each colon)");
        }
        if (!coeffs.IsMap())
            throw InputError(fmt::format("--coeffs '{}' is not a YAML map", coefficients),
                             coeffsOption,
                             "write the coefficients as a map, e.g. --coeffs '{length: 0.26}'");
        entry[type] = coeffs;
    }
    YAML::Node root;
    root["functions"][name] = entry;
    YAML::Emitter out;
    out << root;
    ParameterSchema schema("function object from the command line");
    schema.modelMap("functions", FunctionObject::familyName());
    return schema.read(Dictionary::fromString(out.c_str(), "command line (--func, --coeffs)"))
        .models("functions");
}

/// The objects to run, as ModelChoices, and whether the user named them (--func).
std::vector<ModelChoice> chooseFunctions(const PostProcessOptions& o,
                                         const std::vector<ModelChoice>& entries) {
    if (o.function.empty()) {
        if (!o.coefficients.empty())
            throw InputError("--coeffs needs --func", coeffsOption,
                             "name the function object the coefficients are for with --func");
        if (entries.empty())
            throw InputError("system/controlDict.yaml has no function objects (functions:)",
                             InputLocation{"system/controlDict.yaml", "functions", -1, -1},
                             "add them to functions:, or name one with --func (fvpInfo "
                             "functionObject lists the types)");
        return entries;
    }
    std::vector<ModelChoice> chosen;
    for (const auto& c : entries)
        if (c.instanceName == o.function)
            chosen.push_back(c);
    if (chosen.empty())
        for (const auto& c : entries)
            if (c.type == o.function)
                chosen.push_back(c);
    if (chosen.empty()) {
        const auto& factory = FunctionObject::Factory::instance();
        if (!factory.has(o.function)) {
            std::vector<std::string> names, candidates = factory.names();
            for (const auto& c : entries) {
                names.push_back(c.instanceName);
                candidates.push_back(c.instanceName);
            }
            throw InputError(
                fmt::format("unknown function object '{}': neither an entry of functions: in "
                            "system/controlDict.yaml{} nor a registered type.{}",
                            o.function, names.empty() ? "" : " (" + join(names) + ")",
                            didYouMean(o.function, candidates)),
                funcOption,
                "give an entry name or a type; types: " + join(factory.names()) +
                    " (fvpInfo functionObject <type> lists the coefficients)");
        }
        return commandLineChoices(o.function, o.function, o.coefficients);
    }
    if (o.coefficients.empty())
        return chosen;
    std::vector<ModelChoice> replaced;
    for (const auto& c : chosen)
        for (auto& r : commandLineChoices(c.instanceName, c.type, o.coefficients))
            replaced.push_back(std::move(r));
    return replaced;
}

} // namespace

PostProcessResult postProcessCase(const PostProcessOptions& o, std::ostream& log) {
    if (!fs::is_directory(o.caseDir))
        throw InputError(fmt::format("case directory '{}' does not exist", o.caseDir.string()),
                         InputLocation{"command line", "--case", -1, -1},
                         "give an existing case directory with --case, or run from inside it");
    Case runCase(o.caseDir);
    const Dictionary controlDict =
        runCase.dictionary("system/controlDict.yaml", "run control: solver, times, output");
    loadPlugins(controlDict.optional("libs"), runCase.dir());
    const ParameterValues control = Time::schema().read(controlDict);
    Time time(control);
    Timers timers;

    const auto all = listTimeDirectories(runCase.dir());
    if (all.empty())
        throw InputError(
            fmt::format("no time directories with state files in '{}'", runCase.dir().string()),
            InputLocation{runCase.dir().string(), {}, -1, -1},
            "run the solver first (particleGen writes the initial 0/ or startTime directory)");
    const auto times = selectTimeDirectories(all, o.timeSpec, o.latestTime);
    const TimeDir& first = times.front();

    const bool named = !o.function.empty();
    const auto choices = chooseFunctions(o, control.models("functions"));
    const FunctionObjectContext foContext{runCase, first.name, first.value};
    PostProcessResult result;
    std::vector<std::unique_ptr<FunctionObject>> functions;
    for (auto& f : createFunctionObjects(choices, foContext)) {
        const std::string why = f->savedTimesLimitation();
        if (!why.empty() && named)
            throw InputError(fmt::format("function object '{}' ({}) cannot run on saved time "
                                         "directories: {}",
                                         f->name(), f->type(), why),
                             funcOption,
                             "run it while the solver runs (functions: in "
                             "system/controlDict.yaml)");
        if (!why.empty())
            result.skipped.push_back(fmt::format("{} ({}): {}", f->name(), f->type(), why));
        else if (!f->enabled() && !named)
            result.skipped.push_back(fmt::format("{} ({}): enabled: false", f->name(), f->type()));
        else
            functions.push_back(std::move(f));
    }

    log << fmt::format("{} — OpenFVP\nCase: {}\nTimes: {} ({} to {})\n", o.application,
                       runCase.dir().string(), times.size(), first.name, times.back().name);
    for (const auto& s : result.skipped)
        log << "Skipped " << s << "\n";
    if (functions.empty())
        throw InputError("none of the function objects of system/controlDict.yaml can run on "
                         "saved time directories",
                         InputLocation{"system/controlDict.yaml", "functions", -1, -1},
                         "name one that can with --func (the skipped ones are listed above)");

    // The output rule: refuse before anything is written.
    std::vector<fs::path> existing;
    for (const auto& f : functions) {
        const fs::path dir = runCase.postProcessingDir(f->name(), first.name);
        result.outputDirs.push_back(dir);
        if (fs::exists(dir))
            existing.push_back(dir);
    }
    if (!existing.empty() && !o.overwrite) {
        std::vector<std::string> names;
        for (const auto& d : existing)
            names.push_back(fs::relative(d, runCase.dir()).string());
        const bool one = names.size() == 1;
        // Where the first time came from: the option that chose it, or the default selection.
        const InputLocation selectionLocation =
            !o.timeSpec.empty() ? InputLocation{"command line", "--time", -1, -1}
            : o.latestTime
                ? InputLocation{"command line", "--latestTime", -1, -1}
                : InputLocation{fmt::format("command line (no --time: every saved time, from {})",
                                            first.name),
                                "", -1, -1};
        throw InputError(fmt::format("the output {} {} {} already (a run starting at time {} "
                                     "writes there)",
                                     one ? "directory" : "directories", join(names),
                                     one ? "exists" : "exist", first.name),
                         selectionLocation,
                         fmt::format("start the selection at a later time (--time <t>:), move "
                                     "{} away, or replace {} with --overwrite",
                                     one ? "it" : "them", one ? "it" : "them"));
    }

    const ModelChoice& solverChoice = control.model("solver");
    RunContext context{runCase, time, timers};
    std::unique_ptr<SolverModule> module =
        SolverModule::Factory::instance().create(solverChoice, context);
    log << fmt::format("Solver module: {}\nFunction objects:", solverChoice.type);
    for (const auto& f : functions)
        log << " " << f->name() << " (" << f->type() << ")";
    log << "\n\n";

    for (std::size_t k = 0; k < times.size(); ++k) {
        const StateReader state = StateReader::read(times[k].path / "state.fvp");
        if (state.has("time.value"))
            time.readState(state);
        else
            time.setStart(times[k].value, 0);
        module->readState(state);
        const RunState runState{runCase,       *module,    time.value(), time.timeIndex(),
                                time.deltaT(), first.name, true,         true};
        if (k == 0) {
            for (const auto& f : functions)
                f->check(runState);
            for (const auto& d : existing)
                fs::remove_all(d);
        }
        for (const auto& f : functions)
            f->executeNow(runState);
        log << fmt::format("Time = {}\n", times[k].name) << std::flush;
        ++result.times;
    }
    for (const auto& f : functions) {
        f->end(RunState{runCase, *module, time.value(), time.timeIndex(), time.deltaT(), first.name,
                        false, true});
        result.executed.push_back(f->name());
    }
    log << "\nOutput:\n";
    for (const auto& d : result.outputDirs)
        log << "  " << fs::relative(d, runCase.dir()).string() << "/\n";
    log << "\nEnd\n";
    return result;
}

} // namespace fvp
