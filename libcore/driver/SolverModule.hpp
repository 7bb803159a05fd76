// A solver module: the physics of one kind of run (fvpFlow, demFlow, fvpDemFlow, ...), driven by
// the generic time loop of driver/Driver.hpp. Modules are selected by name with `solver:` in
// system/controlDict.yaml and registered in the "solver" family.
#pragma once

#include "libcore/selection/Factory.hpp"

#include <iosfwd>
#include <string>

namespace fvp {

class Case;
class CaseProblems;
class ParticleSet;
class StateReader;
class StateWriter;
class Time;
class Timers;

/// What a module may use while it runs. Owned by the driver; outlives the module.
struct RunContext {
    const Case& runCase;
    const Time& time;
    Timers& timers;
};

class SolverModule {
public:
    static std::string familyName() { return "solver"; }
    static std::string familyDescription() {
        return "solver modules: the physics advanced by the generic time loop";
    }
    using Factory = fvp::Factory<SolverModule, RunContext&>;
    // A module's registered schema() documents the parameters of its property files
    // (constant/*.yaml), for fvpInfo and the reference; the driver refuses a coefficient block
    // under `solver:` in controlDict.

    explicit SolverModule(RunContext& context) : context_(context) {}
    virtual ~SolverModule() = default;
    SolverModule(const SolverModule&) = delete;
    SolverModule& operator=(const SolverModule&) = delete;

    /// Restore the complete state from a time directory's state file (0/ included).
    virtual void readState(const StateReader& state) = 0;
    /// Save the complete state: a run restarted from it continues bitwise identically.
    virtual void writeState(StateWriter& state) const = 0;

    /// Largest step the module accepts for the next step (great when it has no limit).
    virtual double maxDeltaT() const = 0;
    /// Advance from time `t` to `t + dt`.
    virtual void solve(double t, double dt) = 0;

    /// The particles (for output and function objects).
    virtual const ParticleSet& particles() const = 0;

    /// Appended to the step's log line (what limited the step, iterations, ...).
    virtual std::string stepSummary() const { return {}; }
    /// Printed once at start-up: active modules, effective parameters.
    virtual void printSetup(std::ostream&) const {}
    /// Printed once at the end of the run, before the profile: what the whole run did that a
    /// user must not miss in the step lines (fluid that left the domain). Nothing by default.
    virtual void printSummary(std::ostream&) const {}
    /// checkCase, after readState(): add every problem of the setup that a run would meet
    /// only later or never report — overlapping particles or bodies, particles outside the
    /// domain, bodies in walls, inconsistent time steps. Problems are added, not thrown;
    /// `stateFile` names the state read ("0/state.fvp") for their locations.
    virtual void checkSetup(CaseProblems& problems, const std::string& stateFile) const;
    /// Number of work items of one step (particles, bodies) for the throughput line.
    virtual double workPerStep() const;
    virtual const char* workUnit() const { return "particle"; }

protected:
    RunContext& context() const { return context_; }

private:
    RunContext& context_;
};

} // namespace fvp
