// demFlow: the pure-DEM solver module (METHOD §10.7 pure-DEM mode: gravity in the DEM loop, no
// fluid). Selected with `solver: demFlow` in system/controlDict.yaml; run with the demFlow (or
// fvpRun) application. The physics is DemSystem (DemSystem.hpp); this module reads the case's
// constant/demProperties.yaml, restores and saves the state, and reports to the log.
//
// Time stepping. The driver step dt is split into K = ceil(dt / deltaT - 1e-9) DEM sub-steps of
// dt/K (deltaT from constant/demProperties.yaml), so the driver's step, log and write interval
// can be much larger than the DEM step. maxDeltaT() = maxSubSteps * deltaT (1 ms with the
// defaults), shortened so that a step ends exactly on a wall event (plate removal or start of
// its motion). system/controlDict.yaml's maxDeltaT caps it further. Negative times are fine:
// the cylinder collapse settles from t = -1 s (0/ written as the time directory "-1") and
// removes the plate at t = 0.
//
// Initial state 0/state.fvp (or any <t>/state.fvp), written with StateWriter — this is what
// pre-processing (particleGen) must produce:
//   "time.value"  Real   the start time in s (e.g. -1.0; optional, default: the directory name)
//   "time.index"  Int    0 (optional)
//   putParticles("bodies", set) of a ParticleSet with one entry per disc:
//     position         vector (2 Reals per body, x y interleaved)  m      required
//     diameter         real                                       m      required, > 0
//     velocity         vector                                     m/s    optional, default 0
//     angle            real                                       rad    optional, default 0
//     angularVelocity  real                                       rad/s  optional, default 0
//     bodyId           int64 (int32 accepted)                     -      optional, default the
//                                                                        index; must be unique
//     material         int32 (int64 accepted)                     -      optional, default 0,
//                                                                        index into bodies.density
//   i.e. the entries "bodies@count" (Int), "bodies@dim" (Int, 2), "bodies@fields" (String),
//   "bodies/<field>" (Reals / Ints / Int32s), "bodies/<field>@type" ("vector", "real", "int64",
//   "int32") and "bodies/<field>@unit". Other fields are carried along and written back.
//   Mass and inertia are derived from bodies.density and the mass model (Bodies.hpp), never
//   read. Written times add the contact history and arrival records:
//   "dem.walls" String (wall names, '\n'-separated), "dem.contacts.pairs.{bodyId (2 per
//   contact), normal, tangential}", "dem.contacts.walls.{bodyId, wall, normal, tangential}",
//   "dem.arrival.{names, time, bodyId}".
//
// Log: one line per driver step with the DEM sub-steps, the contacts (body pairs + walls) and
// the largest overlap / D over the sub-steps.
#pragma once

#include "libcore/driver/SolverModule.hpp"
#include "libdem/solver/DemSystem.hpp"

#include <memory>

namespace fvp::dem {

class DemSolver : public SolverModule, public DemProvider {
public:
    /// The parameters of constant/demProperties.yaml (documentation for fvpInfo; the driver
    /// refuses a `demFlow:` block in controlDict).
    static ParameterSchema schema() { return DemSystem::schema(); }
    static std::string description() {
        return "rigid discs and wall segments with the DEM (reads constant/demProperties.yaml)";
    }
    DemSolver(const ModelChoice& choice, RunContext& context);

    void readState(const StateReader& state) override;
    void writeState(StateWriter& state) const override;
    double maxDeltaT() const override;
    void solve(double t, double dt) override;
    const ParticleSet& particles() const override;
    std::string stepSummary() const override;
    void printSetup(std::ostream& os) const override;
    void checkSetup(CaseProblems& problems, const std::string& stateFile) const override;
    double workPerStep() const override;
    const char* workUnit() const override { return "body"; }

    DemSystem& demSystem() const override;

private:
    ParameterValues props_;
    std::unique_ptr<DemSystem> system_; ///< owned; built by readState
    ParticleSet empty_;
};

} // namespace fvp::dem
