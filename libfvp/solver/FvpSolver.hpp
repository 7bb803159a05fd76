// fvpFlow: the FVP fluid solver module (METHOD §1-6): an incompressible fluid with free surface,
// walls of wall + dummy particle layers and boundary groups with a prescribed motion (the
// plate). Selected with `solver: fvpFlow` in system/controlDict.yaml; run with the fvpFlow (or
// fvpRun) application. The physics is FvpSystem (FvpSystem.hpp); this module reads the case's
// dictionaries (FvpSettings.hpp: constant/fvpProperties.yaml, system/fvpSchemes.yaml,
// system/fvpSolution.yaml), restores and saves the state, and reports to the log.
//
// Time stepping: the driver's step is the FVP step. maxDeltaT() is the CFL controller's step
// (eq. 21, halving and recovery, METHOD §6.2), never above controlDict's maxDeltaT, shortened so
// that a step ends on a boundary motion event (the plate starting at t = 0).
//
// Initial state 0/state.fvp (or any <t>/state.fvp), as particleGen writes it (layout in
// libfvp/preprocessing/InitialParticles.hpp): "particles@..." with position and type (required),
// velocity, pressure, group, bodyId (optional), "particles.spacing", "particles.groups" and
// optionally "particles.domain.min/max". Written times add the controller state
// ("fvp.timeStep.*") and the unclipped pressure (field pressureGuess, the next warm start).
//
// Log: one line per step with the Courant number, what limits the next step, the PPE
// iterations and residual of each PISO corrector, the viscous iterations and the free-surface
// count.
#pragma once

#include "libcore/driver/SolverModule.hpp"
#include "libfvp/solver/FvpProvider.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include <iosfwd>
#include <memory>

namespace fvp {

class FvpSolver : public SolverModule, public FvpProvider {
public:
    static ParameterSchema schema() { return FvpSettings::propertiesSchema(); }
    static std::string description() {
        return "incompressible free-surface fluid by the FVP method (reads "
               "constant/fvpProperties.yaml, system/fvpSchemes.yaml, system/fvpSolution.yaml)";
    }
    FvpSolver(const ModelChoice& choice, RunContext& context);

    void readState(const StateReader& state) override;
    void writeState(StateWriter& state) const override;
    double maxDeltaT() const override;
    void solve(double t, double dt) override;
    const ParticleSet& particles() const override;
    std::string stepSummary() const override;
    void printSetup(std::ostream& os) const override;
    void printSummary(std::ostream& os) const override;
    void checkSetup(CaseProblems& problems, const std::string& stateFile) const override;
    double workPerStep() const override;

    // FvpProvider
    const ParticleSet& fluidParticles() const override { return particles(); }
    const FluidConstants& fluidConstants() const override;
    const std::vector<std::string>& groupNames() const override;
    std::span<const BoundaryForce> boundaryForces() const override;

    FvpSystem& system() const;

private:
    FvpSettings settings_;
    std::unique_ptr<FvpSystem> system_;
    ParticleSet empty_;
};

/// The effective values of the fluid's three dictionaries, for a solver's start-up print
/// (shared with the coupled solver).
void printFluidDictionaries(std::ostream& os, const FvpSettings& settings, const char* solver);

/// One-line summary of a step report (shared with the coupled solver).
std::string formatStepReport(const FvpStepReport& r);

/// The fluid's end-of-run lines: fluid removed because it left the domain (nothing if none;
/// shared with the coupled solver).
void printFluidSummary(std::ostream& os, const FvpSystem& fluid);

} // namespace fvp
