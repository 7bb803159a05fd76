// The catalogue of libcore: every model this library registers is listed here.
#include "libcore/registerCoreModels.hpp"

#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FieldMinMax.hpp"
#include "libcore/motion/Fixed.hpp"
#include "libcore/motion/RemoveAt.hpp"
#include "libcore/motion/Translate.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/selection/Registry.hpp"
#ifdef OPENFVP_WITH_VTK
#include "libcore/vtk/VtkWrite.hpp"
#endif

namespace fvp {

void registerCoreModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libcore");

    auto& functionObjects = FunctionObject::Factory::instance();
    functionObjects.add<FieldMinMax>("fieldMinMax");
#ifdef OPENFVP_WITH_VTK
    functionObjects.add<VtkWrite>("vtkWrite");
#endif

    // Prescribed motions of walls and boundary particles (a DEM wall's `type:`, an FVP
    // boundary group's `motion:`).
    auto& motions = PrescribedMotion::Factory::instance();
    motions.add<motion::Fixed>("fixed");
    motions.add<motion::RemoveAt>("removeAt");
    motions.add<motion::Translate>("translate");

    // The solver family exists even before any solver library registers into it, so that
    // `fvpInfo solver` and an unknown `solver:` give the list of names.
    (void)SolverModule::Factory::instance();
    (void)SceneGenerator::Factory::instance();
}

} // namespace fvp
