#include "libcore/driver/SolverModule.hpp"

#include "libcore/particles/ParticleSet.hpp"

namespace fvp {

double SolverModule::workPerStep() const {
    return static_cast<double>(particles().size());
}

void SolverModule::checkSetup(CaseProblems&, const std::string&) const {}

} // namespace fvp
