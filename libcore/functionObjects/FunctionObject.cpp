#include "libcore/functionObjects/FunctionObject.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fvp {

namespace fs = std::filesystem;

FunctionObject::FunctionObject(const ModelChoice& choice, const FunctionObjectContext& context)
    : name_(choice.instanceName), type_(choice.type), context_(context),
      control_(choice.wrapper ? choice.wrapper->word("writeControl") : "timeStep"),
      interval_(choice.wrapper ? choice.wrapper->real("writeInterval") : 1.0),
      enabled_(choice.wrapper ? choice.wrapper->boolean("enabled") : true) {
    if ((control_ == "timeStep" || control_ == "writeTime") && std::floor(interval_) != interval_)
        throw choice.wrapper->error("writeInterval",
                                    fmt::format("writeInterval {} of function object '{}' must be "
                                                "a whole number with writeControl: {}",
                                                interval_, name_, control_),
                                    "give an integer, or use writeControl: runTime for seconds");
}

fs::path FunctionObject::outputDir(const RunState& state) const {
    return state.runCase.postProcessingDir(name_, state.startTimeName);
}

void FunctionObject::check(const RunState&) const {}

void FunctionObject::start(const RunState& state) {
    lastTimeSlot_ = static_cast<long>(std::floor(state.time / interval_ + 1e-9));
    if (enabled_ && executeAtStart())
        execute(state);
    lastIndex_ = state.timeIndex;
}

bool FunctionObject::due(const RunState& state) {
    if (control_ == "timeStep")
        return state.timeIndex % static_cast<long>(interval_) == 0;
    if (control_ == "writeTime") {
        if (!state.writeTime)
            return false;
        return (++writeCount_ % static_cast<long>(interval_)) == 0;
    }
    // runTime / adjustableRunTime: once per interval crossed, counted from t = 0.
    const long slot = static_cast<long>(std::floor(state.time / interval_ + 1e-9));
    if (slot > lastTimeSlot_) {
        lastTimeSlot_ = slot;
        return true;
    }
    return false;
}

void FunctionObject::update(const RunState& state) {
    if (!enabled_ || state.timeIndex == lastIndex_)
        return;
    lastIndex_ = state.timeIndex;
    if (due(state))
        execute(state);
}

void FunctionObject::end(const RunState&) {}

double FunctionObject::nextTargetTime(double now) const {
    if (!enabled_ || control_ != "adjustableRunTime")
        return great;
    const double slot = std::floor(now / interval_ + 1e-9);
    return (slot + 1.0) * interval_;
}

// ---------------------------------------------------------------------------------------------

DatFile::DatFile(fs::path file, std::string title, std::vector<DatColumn> columns)
    : path_(std::move(file)), title_(std::move(title)), columns_(std::move(columns)) {}

void DatFile::open() {
    std::error_code ec;
    fs::create_directories(path_.parent_path(), ec);
    if (ec)
        throw IoError(fmt::format("cannot create directory '{}': {}", path_.parent_path().string(),
                                  ec.message()),
                      path_.string(), "check the permissions of the case directory");
    out_.open(path_, std::ios::out | std::ios::trunc);
    if (!out_)
        throw IoError(fmt::format("cannot open '{}' for writing", path_.string()), path_.string(),
                      "check the permissions and the free disk space");
    out_ << "# " << title_ << "\n";
    out_ << "# " << fmt::format("{:<22}", "Time [s]");
    for (const auto& c : columns_) {
        // At least two spaces between header columns (readers split on two or more spaces),
        // also after a name longer than the column width.
        const std::string text = c.unit.empty() ? c.name : c.name + " [" + c.unit + "]";
        out_ << " " << fmt::format("{:<22}", text) << (text.size() >= 22 ? " " : "");
    }
    out_ << "\n";
    out_.flush();
}

void DatFile::write(double time, const std::vector<double>& values) {
    if (!out_.is_open())
        open();
    FVP_CHECK(values.size() == columns_.size(),
              InternalError(fmt::format("{}: {} values for {} columns", path_.string(),
                                        values.size(), columns_.size())));
    out_ << fmt::format("  {:<22.15g}", time);
    for (double v : values)
        out_ << " " << fmt::format("{:<22.15g}", v);
    out_ << "\n";
    out_.flush();
    if (!out_)
        throw IoError(fmt::format("writing '{}' failed", path_.string()), path_.string(),
                      "check the free disk space");
}

void checkFieldNames(const ParticleSet& particles, const std::vector<std::string>& names,
                     const ParameterValues& coeffs, const std::string& key,
                     const std::string& objectName) {
    std::vector<std::string> known;
    for (const auto& g : particles.fields())
        known.push_back(g->info.name);
    for (const auto& n : names)
        if (!particles.has(n))
            throw coeffs.error(key,
                               fmt::format("function object '{}': unknown particle field '{}'.{}",
                                           objectName, n, didYouMean(n, known)),
                               "available fields: " + joinSorted(known));
}

std::vector<std::unique_ptr<FunctionObject>>
createFunctionObjects(const std::vector<ModelChoice>& choices,
                      const FunctionObjectContext& context) {
    std::vector<std::unique_ptr<FunctionObject>> out;
    for (const auto& c : choices)
        out.push_back(FunctionObject::Factory::instance().create(c, context));
    return out;
}

} // namespace fvp
