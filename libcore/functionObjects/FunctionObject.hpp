// Function objects: everything a run writes besides its state (VTU files, probes, time series).
// They are configured in `functions:` of system/controlDict.yaml, one named entry each:
//
//     functions:
//       minMax:                    # instance name: output in postProcessing/minMax/<t0>/
//         type: fieldMinMax
//         writeControl: timeStep   # timeStep | runTime | adjustableRunTime | writeTime
//         writeInterval: 10        # steps, seconds or writes
//         fieldMinMax: { fields: [pressure, velocity] }
//
// The base class owns the write control, so every object gets the same options.
//
// The same objects run on saved time directories (fvpPostProcess): the solver module reads each
// time's state and the object executes once per time, whatever its write control. An object that
// needs what the state files do not hold (forces of the last step, every DEM sub-step) says so
// in savedTimesLimitation() and is not run there.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libcore/time/Time.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace fvp {

class Case;
class ParticleSet;
class SolverModule;

/// What a function object sees when it executes.
struct RunState {
    const Case& runCase;
    const SolverModule& module;
    double time;
    long timeIndex;
    double deltaT;
    std::string startTimeName; ///< name of the time the run started from (output directory)
    bool writeTime;            ///< the solver writes its state at this time
    /// The module read this state from a time directory (fvpPostProcess) instead of computing
    /// it in a step: particle fields without FieldFlags::restart hold no computed values.
    bool savedState = false;
};

/// Context given to a function object's constructor.
struct FunctionObjectContext {
    const Case& runCase;
    std::string startTimeName;
    double startTime;
};

class FunctionObject {
public:
    static std::string familyName() { return "functionObject"; }
    static std::string familyDescription() {
        return "function objects: output and monitoring while a solver runs, or on saved times";
    }
    using Factory = fvp::Factory<FunctionObject, const FunctionObjectContext&>;

    FunctionObject(const ModelChoice& choice, const FunctionObjectContext& context);
    virtual ~FunctionObject() = default;

    const std::string& name() const { return name_; }
    const std::string& type() const { return type_; }
    bool enabled() const { return enabled_; }

    /// Called for every object before any of them runs: validate the inputs that depend on the
    /// solver (field names, bodies) and throw InputError, so a bad entry writes nothing.
    virtual void check(const RunState& state) const;
    /// Called once before the first step, with the start state.
    virtual void start(const RunState& state);
    /// Called after every step; executes when the write control says so.
    void update(const RunState& state);
    /// Called once at the end of the run.
    virtual void end(const RunState& state);
    /// Next time this object must run exactly (adjustableRunTime), or great.
    double nextTargetTime(double now) const;

    /// Why this object cannot run on saved time directories (fvpPostProcess): what it needs that
    /// the state files do not hold. Empty when it can.
    virtual std::string savedTimesLimitation() const { return {}; }
    /// Execute once now, whatever the write control (fvpPostProcess, on each saved time).
    void executeNow(const RunState& state) { execute(state); }

protected:
    /// Do the work (write a line, a file).
    virtual void execute(const RunState& state) = 0;
    /// Whether start() executes once for the start time (default: yes).
    virtual bool executeAtStart() const { return true; }

    const FunctionObjectContext& context() const { return context_; }
    std::filesystem::path outputDir(const RunState& state) const;

private:
    bool due(const RunState& state);

    std::string name_;
    std::string type_;
    FunctionObjectContext context_;
    std::string control_;
    double interval_;
    bool enabled_;
    long lastIndex_ = -1;
    long writeCount_ = 0;
    long lastTimeSlot_ = -1;
};

/// A column of a .dat time series.
struct DatColumn {
    std::string name;
    std::string unit;
};

/// postProcessing/<object>/<startTime>/<file>.dat: a header naming the columns with units, then
/// one line per execution, flushed at once (a crash loses no written line).
class DatFile {
public:
    DatFile(std::filesystem::path file, std::string title, std::vector<DatColumn> columns);
    void write(double time, const std::vector<double>& values);
    const std::filesystem::path& path() const { return path_; }

private:
    void open();
    std::filesystem::path path_;
    std::string title_;
    std::vector<DatColumn> columns_;
    std::ofstream out_;
};

/// InputError at `coeffs.key` unless every name is a field of `particles`.
void checkFieldNames(const ParticleSet& particles, const std::vector<std::string>& names,
                     const ParameterValues& coeffs, const std::string& key,
                     const std::string& objectName);

/// Build the function objects of a `functions:` block.
std::vector<std::unique_ptr<FunctionObject>>
createFunctionObjects(const std::vector<ModelChoice>& choices,
                      const FunctionObjectContext& context);

} // namespace fvp
