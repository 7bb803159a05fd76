// demFlow: runs pure-DEM cases (solver: demFlow in system/controlDict.yaml): rigid discs and
// wall segments under gravity, contact laws from constant/demProperties.yaml (METHOD §10).
// The same time loop as fvpRun, restricted to the demFlow module (libdem/solver/DemSolver.hpp).
#include "AppMain.hpp"

int main(int argc, char** argv) {
    return fvp::solverMain(argc, argv, "demFlow",
                           "Run a DEM case: rigid discs and walls with the contact law of "
                           "constant/demProperties.yaml",
                           "demFlow");
}
