#include "libcoupling/solver/CoupledSolver.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/time/Time.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/solver/FvpSolver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

namespace fvp::coupling {

CoupledSolver::CoupledSolver(const ModelChoice&, RunContext& context)
    : SolverModule(context), coupling_(CouplingSettings::read(context.runCase)),
      fvp_(FvpSettings::read(context.runCase)) {}

CoupledSolver::~CoupledSolver() = default;

void CoupledSolver::readState(const StateReader& state) {
    const Time& time = context().time;
    FluidState fluid = readFluidState(state);
    const bool bodies = state.has(std::string(dem::bodiesPrefix) + "@count") &&
                        state.getInt(std::string(dem::bodiesPrefix) + "@count") > 0;
    if (!bodies) {
        const auto& type = fluid.particles.get<std::int32_t>(field::type);
        const auto solid = static_cast<std::int32_t>(ParticleType::Solid);
        if (std::find(type.begin(), type.end(), solid) != type.end())
            throw IoError("the state has solid particles but no bodies", state.file().string(),
                          "make the bodies with particleGen (e.g. cylinderLayers) before "
                          "bodyParticles");
        fluidOnly_ = std::make_unique<FvpSystem>(fvp_, std::move(fluid), time.maxDeltaT(),
                                                 &context().timers);
        fluidOnly_->readState(state, time.deltaTSetting());
        return;
    }
    // Only a scene with bodies needs the DEM's dictionary.
    demProperties_ = dem::DemSystem::schema().read(context().runCase.dictionary(
        "constant/demProperties.yaml", "the bodies' material, contact law and walls"));
    // The DEM sub-cycles inside a fluid step; its nominal step sets the contact stiffness, so a
    // DEM step longer than the fluid's would silently give a softer contact than asked for.
    const double dtDem = demProperties_.real("deltaT");
    if (coupling_.collisions && dtDem > time.maxDeltaT())
        throw demProperties_.error(
            "deltaT",
            fmt::format("the DEM step deltaT {:g} s is larger than the fluid step maxDeltaT "
                        "{:g} s of system/controlDict.yaml",
                        dtDem, time.maxDeltaT()),
            fmt::format("the DEM sub-cycles within each fluid step: set deltaT <= {:g} s (the "
                        "paper: 1e-6 s), or raise maxDeltaT",
                        time.maxDeltaT()));
    coupled_ = std::make_unique<CoupledSystem>(coupling_, fvp_, std::move(fluid), demProperties_,
                                               dem::readBodies(state), time.maxDeltaT(),
                                               &context().timers);
    coupled_->readState(state, time.deltaTSetting());
}

void CoupledSolver::writeState(StateWriter& state) const {
    if (coupled_)
        coupled_->writeState(state);
    else
        fluid().writeState(state);
}

double CoupledSolver::maxDeltaT() const {
    const double t = context().time.value();
    return coupled_ ? coupled_->maxDeltaT(t) : fluid().maxDeltaT(t);
}

void CoupledSolver::solve(double t, double dt) {
    const long step = context().time.timeIndex() + 1;
    if (coupled_)
        coupled_->advance(t, dt, step);
    else
        fluid().advance(t, dt, step);
}

const ParticleSet& CoupledSolver::particles() const {
    if (coupled_)
        return coupled_->fluid().particles();
    return fluidOnly_ ? fluidOnly_->particles() : empty_;
}

std::string CoupledSolver::stepSummary() const {
    std::string s = formatStepReport(fluid().lastStep());
    if (coupled_ && coupling_.collisions) {
        const auto& d = coupled_->dem().lastStep();
        s += fmt::format("; DEM {} sub-steps, contacts {} + {} wall, max overlap/D {:.2e}",
                         d.subSteps, d.pairContacts, d.wallContacts, d.maxRelativeOverlap);
    } else if (coupled_ && coupled_->bodyWallGuardsTotal() > 0) {
        s += fmt::format("; body wall guard {} (total {})", coupled_->bodyWallGuards(),
                         coupled_->bodyWallGuardsTotal());
    }
    return s;
}

void CoupledSolver::printSummary(std::ostream& os) const {
    printFluidSummary(os, fluid());
}

void CoupledSolver::printSetup(std::ostream& os) const {
    printFluidDictionaries(os, fvp_, "fvpDemFlow");
    if (!coupled_) {
        os << "\nSetup (modules: fluid; the scene has no bodies, so no PMS and no DEM):\n";
        fluid().printSetup(os);
        os << "\n";
        return;
    }
    os << "\nconstant/couplingProperties.yaml (effective values):\n";
    coupling_.values.print(os);
    os << "\nconstant/demProperties.yaml (effective values):\n";
    demProperties_.print(os);
    os << fmt::format("\nSetup (modules: fluid, PMS{}):\n",
                      coupling_.collisions ? ", DEM (collisions on)" : "; collisions off, no DEM");
    coupled_->printSetup(os);
    os << "\n";
}

void CoupledSolver::checkSetup(CaseProblems& problems, const std::string& stateFile) const {
    fluid().checkSetup(problems, stateFile);
    if (!coupled_)
        return;
    coupled_->dem().checkSetup(problems, stateFile, context().time.value());
    // Without collisions the DEM step is not used.
    if (coupling_.collisions)
        coupled_->dem().checkStep(problems, demProperties_, context().time);
}

double CoupledSolver::workPerStep() const {
    return static_cast<double>(fluid().size());
}

const FluidConstants& CoupledSolver::fluidConstants() const {
    return fluid().constants();
}

const std::vector<std::string>& CoupledSolver::groupNames() const {
    return fluid().groups();
}

std::span<const BoundaryForce> CoupledSolver::boundaryForces() const {
    return fluid().boundaryForces();
}

dem::DemSystem& CoupledSolver::demSystem() const {
    if (!coupled_)
        throw InputError("the case has no bodies, so there is no DEM for this function object",
                         InputLocation{"system/controlDict.yaml", "functions", -1, -1},
                         "remove the body function objects, or add bodies with particleGen");
    return coupled_->dem();
}

CoupledSystem& CoupledSolver::coupled() const {
    FVP_CHECK(coupled_, InternalError("fvpDemFlow: no coupled system (no bodies)"));
    return *coupled_;
}

FvpSystem& CoupledSolver::fluid() const {
    if (coupled_)
        return coupled_->fluid();
    FVP_CHECK(fluidOnly_, InternalError("fvpDemFlow: the system is used before readState()"));
    return *fluidOnly_;
}

} // namespace fvp::coupling
