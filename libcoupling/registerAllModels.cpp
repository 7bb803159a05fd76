// The catalogue of libcoupling, and the one call that registers every built-in model.
#include "libcoupling/registerAllModels.hpp"

#include "libcore/driver/SolverModule.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libcore/selection/Registry.hpp"
#include "libcoupling/preprocessing/BodyParticles.hpp"
#include "libcoupling/solver/CoupledSolver.hpp"
#include "libdem/registerDemModels.hpp"
#include "libfvp/registerFvpModels.hpp"

namespace fvp {

void registerCouplingModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libcoupling");
    // The coupled solver module (PMS + sub-cycled DEM, METHOD §7-10.7).
    SolverModule::Factory::instance().add<coupling::CoupledSolver>("fvpDemFlow");
    // particleGen geometry: the solid particles of the bodies.
    SceneGenerator::Factory::instance().add<coupling::BodyParticles>("bodyParticles");
}

void registerAllModels() {
    registerCoreModels();
    registerFvpModels();
    registerDemModels();
    registerCouplingModels();
}

} // namespace fvp
