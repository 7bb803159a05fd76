// fvpDemFlow: the coupled solid–fluid solver module (METHOD §6-10; [Z09]): the FVP fluid with
// rigid bodies made of SOLID particles, coupled by the PMS projection, and DEM contacts between
// the bodies and with the walls sub-cycled inside every fluid step (CoupledSystem.hpp). Selected
// with `solver: fvpDemFlow` in system/controlDict.yaml; run with the fvpDemFlow application.
//
// Dictionaries: constant/fvpProperties.yaml, system/fvpSchemes.yaml, system/fvpSolution.yaml
// (the fluid, FvpSettings.hpp), constant/demProperties.yaml (bodies' material, contact law,
// walls, DemSystem.hpp) and constant/couplingProperties.yaml (optional, CouplingSettings.hpp).
//
// A scene without bodies runs the fluid alone: no PMS or DEM code (constant/demProperties.yaml
// is not read), bitwise the same as fvpFlow, and the log says so.
//
// Initial state: the fluid's particle set (InitialParticles.hpp) with SOLID particles carrying
// their body's bodyId, and the DEM body set "bodies@..." (particleGen: a body generator such as
// cylinderLayers, then bodyParticles). Written times add the body-frame offsets (field
// bodyOffset), the DEM contact history and the controllers' state.
#pragma once

#include "libcore/driver/SolverModule.hpp"
#include "libcoupling/solver/CoupledSystem.hpp"
#include "libdem/solver/DemSystem.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <memory>

namespace fvp::coupling {

class CoupledSolver : public SolverModule, public FvpProvider, public dem::DemProvider {
public:
    static ParameterSchema schema() { return CouplingSettings::schema(); }
    static std::string description() {
        return "FVP fluid with rigid bodies: PMS coupling and sub-cycled DEM contacts (reads "
               "constant/fvpProperties.yaml, constant/demProperties.yaml, "
               "constant/couplingProperties.yaml, system/fvpSchemes.yaml, "
               "system/fvpSolution.yaml)";
    }
    CoupledSolver(const ModelChoice& choice, RunContext& context);
    ~CoupledSolver() override;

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

    // DemProvider
    dem::DemSystem& demSystem() const override;

    bool hasBodies() const { return coupled_ != nullptr; }
    CoupledSystem& coupled() const;

private:
    FvpSystem& fluid() const;

    CouplingSettings coupling_;
    FvpSettings fvp_;
    ParameterValues demProperties_;
    std::unique_ptr<CoupledSystem> coupled_; ///< with bodies
    std::unique_ptr<FvpSystem> fluidOnly_;   ///< without bodies
    ParticleSet empty_;
};

} // namespace fvp::coupling
