// The catalogue of libfvp: every model this library registers is listed here.
#include "libfvp/registerFvpModels.hpp"

#include "libcore/selection/CaseDictionaries.hpp"
#include "libcore/selection/Registry.hpp"
#include "libfvp/functionObjects/ColumnHeight.hpp"
#include "libfvp/functionObjects/FluidStatistics.hpp"
#include "libfvp/functionObjects/PressureProbes.hpp"
#include "libfvp/functionObjects/SurfaceElevation.hpp"
#include "libfvp/functionObjects/SurgeFront.hpp"
#include "libfvp/functionObjects/VelocityProfile.hpp"
#include "libfvp/functionObjects/WallForces.hpp"
#include "libfvp/kernel/FvpAsin.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/kernel/Mps.hpp"
#include "libfvp/linear/Iccg.hpp"
#include "libfvp/linear/JacobiCg.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#ifdef OPENFVP_HAVE_CHOLMOD
#include "libfvp/linear/Cholmod.hpp"
#endif
#ifdef OPENFVP_HAVE_HYPRE
#include "libfvp/linear/BoomerAmg.hpp"
#endif
#include "libfvp/preprocessing/FluidBlock.hpp"
#include "libfvp/preprocessing/Plate.hpp"
#include "libfvp/preprocessing/Tank.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/FvpSolver.hpp"

namespace fvp {

void registerFvpModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libfvp");

    // Kernels (family fvpKernel, METHOD §2, §11.1). A 3D build adds fvpSolidAngle here.
    auto& kernelFactory = KernelFactory::instance();
    kernelFactory.add<kernels::FvpAsin>("fvpAsin");
    kernelFactory.add<kernels::Mps>("mps");

    // Linear solvers (family fvpLinearSolver, METHOD §4.1, §4.3). cholmod only in a build with
    // OPENFVP_WITH_SUITESPARSE=ON, boomerAMG only in one with hypre (OPENFVP_WITH_HYPRE).
    auto& linearSolverFactory = LinearSolverFactory::instance();
    linearSolverFactory.add<linearSolvers::Iccg>("iccg");
    linearSolverFactory.add<linearSolvers::JacobiCg>("jacobiCG");
#ifdef OPENFVP_HAVE_CHOLMOD
    linearSolverFactory.add<linearSolvers::Cholmod>("cholmod");
#endif
#ifdef OPENFVP_HAVE_HYPRE
    linearSolverFactory.add<linearSolvers::BoomerAmg>("boomerAMG");
#endif

    // The fluid solver module (family solver, METHOD §6).
    SolverModule::Factory::instance().add<FvpSolver>("fvpFlow");
    // Its other two dictionaries (the properties file is the module's own schema), read by
    // fvpFlow and by every coupled solver with a fluid.
    auto& dictionaries = CaseDictionaries::instance();
    dictionaries.add("system/fvpSchemes.yaml",
                     "the fluid's discretisation (fvpFlow, fvpDemFlow; every entry optional)",
                     &FvpSettings::schemesSchema);
    dictionaries.add("system/fvpSolution.yaml",
                     "the fluid's linear solvers and neighbour search (fvpFlow, fvpDemFlow; every "
                     "entry optional)",
                     &FvpSettings::solutionSchema);

    // Function objects (family functionObject) of the FVP fluid, reached through FvpProvider.
    auto& fluidFunctions = FunctionObject::Factory::instance();
    fluidFunctions.add<functionObjects::SurgeFront>("surgeFront");
    fluidFunctions.add<functionObjects::ColumnHeight>("columnHeight");
    fluidFunctions.add<functionObjects::PressureProbes>("pressureProbes");
    fluidFunctions.add<functionObjects::WallForces>("wallForces");
    fluidFunctions.add<functionObjects::FluidStatistics>("fluidStatistics");
    fluidFunctions.add<functionObjects::SurfaceElevation>("surfaceElevation");
    fluidFunctions.add<functionObjects::VelocityProfile>("velocityProfile");

    // particleGen generators (family particleGenerator, METHOD §5.3, §5.4).
    auto& generators = SceneGenerator::Factory::instance();
    generators.add<FluidBlock>("fluidBlock");
    generators.add<Tank>("tank");
    generators.add<Plate>("plate");
}

} // namespace fvp
