#include "libfvp/solver/FvpSolver.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/time/Time.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

namespace fvp {

FvpSolver::FvpSolver(const ModelChoice&, RunContext& context)
    : SolverModule(context), settings_(FvpSettings::read(context.runCase)) {}

void FvpSolver::readState(const StateReader& state) {
    const Time& time = context().time;
    system_ = std::make_unique<FvpSystem>(settings_, readFluidState(state), time.maxDeltaT(),
                                          &context().timers);
    system_->readState(state, time.deltaTSetting());
}

void FvpSolver::writeState(StateWriter& state) const {
    system().writeState(state);
}

double FvpSolver::maxDeltaT() const {
    return system().maxDeltaT(context().time.value());
}

void FvpSolver::solve(double t, double dt) {
    system().advance(t, dt, context().time.timeIndex() + 1);
}

const ParticleSet& FvpSolver::particles() const {
    return system_ ? system_->particles() : empty_;
}

std::string formatStepReport(const FvpStepReport& r) {
    std::string ppe;
    for (std::size_t k = 0; k < r.pressureIterations.size(); ++k)
        ppe += fmt::format("{}{}", k ? "/" : "", r.pressureIterations[k]);
    const double res = r.pressureResiduals.empty() ? 0.0
                                                   : *std::max_element(r.pressureResiduals.begin(),
                                                                       r.pressureResiduals.end());
    return fmt::format(
        "Co {:.3f} (next: {}), PPE {} unknowns, iters {} res {:.1e}, visc iters "
        "{}, surface {}, |u|max {:.3g} m/s at ({:.4g}, {:.4g}){}{}{}{}{}",
        r.courant, r.limitedBy, r.unknowns, ppe, res, r.viscousIterations, r.surfaceParticles,
        r.maxSpeed, r.maxSpeedAt.x(), r.maxSpeedAt.y(),
        r.collisions ? fmt::format(", collisions {}", r.collisions) : "",
        r.wallGuards ? fmt::format(", wall guard {}", r.wallGuards) : "",
        r.shifted ? fmt::format(", shifted {} (max {:.2e} m)", r.shifted, r.maxShift) : "",
        r.stabilized ? fmt::format(", stabilized {}", r.stabilized) : "",
        r.removedTotal ? fmt::format(", left the domain {} (total {}{})", r.removed, r.removedTotal,
                                     r.removed ? fmt::format(", last at ({:.4g}, {:.4g})",
                                                             r.removedAt.x(), r.removedAt.y())
                                               : "")
                       : "");
}

void printFluidDictionaries(std::ostream& os, const FvpSettings& settings, const char* solver) {
    os << "\n" << solver << ": constant/fvpProperties.yaml (effective values):\n";
    settings.properties.print(os);
    os << "\nsystem/fvpSchemes.yaml (effective values):\n";
    settings.schemes.print(os);
    os << "\nsystem/fvpSolution.yaml (effective values):\n";
    settings.solution.print(os);
}

void printFluidSummary(std::ostream& os, const FvpSystem& fluid) {
    if (fluid.removedFluid() == 0)
        return;
    os << fmt::format("\nFluid that left the domain: {} particles ({:.3g} % of the fluid), "
                      "removed (constant/fvpProperties.yaml leavingDomain)\n",
                      fluid.removedFluid(), 100.0 * fluid.removedFluidFraction());
}

void FvpSolver::printSummary(std::ostream& os) const {
    printFluidSummary(os, system());
}

std::string FvpSolver::stepSummary() const {
    return formatStepReport(system().lastStep());
}

void FvpSolver::printSetup(std::ostream& os) const {
    printFluidDictionaries(os, settings_, "fvpFlow");
    os << "\nFVP setup (modules: fluid; no bodies, no DEM):\n";
    system().printSetup(os);
    os << "\n";
}

void FvpSolver::checkSetup(CaseProblems& problems, const std::string& stateFile) const {
    system().checkSetup(problems, stateFile);
}

double FvpSolver::workPerStep() const {
    return static_cast<double>(system().size());
}

const FluidConstants& FvpSolver::fluidConstants() const {
    return system().constants();
}

const std::vector<std::string>& FvpSolver::groupNames() const {
    return system().groups();
}

std::span<const BoundaryForce> FvpSolver::boundaryForces() const {
    return system().boundaryForces();
}

FvpSystem& FvpSolver::system() const {
    FVP_CHECK(system_, InternalError("fvpFlow: the FVP system is used before readState()"));
    return *system_;
}

} // namespace fvp
