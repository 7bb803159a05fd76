#include "libdem/solver/DemSolver.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/time/Time.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>

namespace fvp::dem {

DemSolver::DemSolver(const ModelChoice&, RunContext& context)
    : SolverModule(context),
      props_(DemSystem::schema().read(context.runCase.dictionary(
          "constant/demProperties.yaml", "DEM bodies' material, contact law and walls"))) {}

void DemSolver::readState(const StateReader& state) {
    system_ = std::make_unique<DemSystem>(props_, readBodies(state), &context().timers);
    system_->readState(state);
}

void DemSolver::writeState(StateWriter& state) const {
    system_->writeState(state);
}

double DemSolver::maxDeltaT() const {
    return system_->maxDeltaT(context().time.value());
}

void DemSolver::solve(double t, double dt) {
    system_->advance(t, dt, context().time.timeIndex() + 1);
}

const ParticleSet& DemSolver::particles() const {
    return system_ ? system_->bodies() : empty_;
}

std::string DemSolver::stepSummary() const {
    const auto& s = system_->lastStep();
    return fmt::format("DEM {} sub-steps, contacts {} + {} wall, max overlap/D {:.3e}", s.subSteps,
                       s.pairContacts, s.wallContacts, s.maxRelativeOverlap);
}

void DemSolver::printSetup(std::ostream& os) const {
    os << "\ndemFlow: constant/demProperties.yaml (effective values):\n";
    props_.print(os);
    os << "\nDEM setup:\n";
    system_->printSetup(os);
    os << "\n";
}

void DemSolver::checkSetup(CaseProblems& problems, const std::string& stateFile) const {
    demSystem().checkSetup(problems, stateFile, context().time.value());
    demSystem().checkStep(problems, props_, context().time);
}

double DemSolver::workPerStep() const {
    // Body DEM steps per driver step at the nominal step: the driver prints body-steps/s.
    const double k =
        std::ceil(system_->maxDeltaT(context().time.value()) / system_->timeStep() * (1.0 - 1e-9));
    return static_cast<double>(system_->size()) * std::max(1.0, k);
}

DemSystem& DemSolver::demSystem() const {
    FVP_CHECK(system_, InternalError("demFlow: the DEM system is used before readState()"));
    return *system_;
}

} // namespace fvp::dem
