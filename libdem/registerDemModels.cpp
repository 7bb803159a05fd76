// The catalogue of libdem: every model this library registers is listed here.
#include "libdem/registerDemModels.hpp"

#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/selection/Registry.hpp"
#include "libdem/contact/damping/Restitution.hpp"
#include "libdem/contact/damping/Viscous.hpp"
#include "libdem/contact/normal/Hertz.hpp"
#include "libdem/contact/normal/IncrementalSpring.hpp"
#include "libdem/contact/normal/LinearSpring.hpp"
#include "libdem/contact/tangential/IncrementalCoulomb.hpp"
#include "libdem/contact/tangential/None.hpp"
#include "libdem/functionObjects/BodyForces.hpp"
#include "libdem/functionObjects/Centroid.hpp"
#include "libdem/functionObjects/KineticEnergy.hpp"
#include "libdem/functionObjects/OverlapStats.hpp"
#include "libdem/functionObjects/WallArrival.hpp"
#include "libdem/preprocessing/BoxPacking.hpp"
#include "libdem/preprocessing/CylinderLayers.hpp"
#include "libdem/preprocessing/Disc.hpp"
#include "libdem/solver/DemSolver.hpp"

namespace fvp {

void registerDemModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libdem");

    // Contact laws: normal spring, damping, tangential (composed by dem::ContactLaw).
    auto& normal = dem::NormalModel::Factory::instance();
    normal.add<dem::normal::IncrementalSpring>("incrementalSpring");
    normal.add<dem::normal::LinearSpring>("linearSpring");
    normal.add<dem::normal::Hertz>("hertz");

    auto& damping = dem::DampingModel::Factory::instance();
    damping.add<dem::damping::Viscous>("viscous");
    damping.add<dem::damping::Restitution>("restitution");

    auto& tangential = dem::TangentialModel::Factory::instance();
    tangential.add<dem::tangential::IncrementalCoulomb>("incrementalCoulomb");
    tangential.add<dem::tangential::None>("none");

    // Wall motions (the wall's `type:`) are the prescribedMotion family of libcore
    // (libcore/motion/, registered by registerCoreModels()).

    // The pure-DEM solver module.
    SolverModule::Factory::instance().add<dem::DemSolver>("demFlow");

    // Function objects.
    auto& functionObjects = FunctionObject::Factory::instance();
    functionObjects.add<dem::Centroid>("centroid");
    functionObjects.add<dem::WallArrival>("wallArrival");
    functionObjects.add<dem::OverlapStats>("overlapStats");
    functionObjects.add<dem::KineticEnergy>("kineticEnergy");
    functionObjects.add<dem::BodyForces>("bodyForces");

    // particleGen geometry.
    auto& generators = SceneGenerator::Factory::instance();
    generators.add<dem::CylinderLayers>("cylinderLayers");
    generators.add<dem::BoxPacking>("boxPacking");
    generators.add<dem::Disc>("disc");
}

} // namespace fvp
