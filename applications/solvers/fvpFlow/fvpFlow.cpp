// fvpFlow: runs fluid-only cases (solver: fvpFlow in system/controlDict.yaml): an incompressible
// free-surface fluid by the FVP method with wall, dummy and plate particles (METHOD §1-6).
// The same time loop as fvpRun, restricted to the fvpFlow module (libfvp/solver/FvpSolver.hpp).
#include "AppMain.hpp"

int main(int argc, char** argv) {
    return fvp::solverMain(argc, argv, "fvpFlow",
                           "Run an FVP fluid case: free-surface flow with the settings of "
                           "constant/fvpProperties.yaml and system/fvpSchemes.yaml",
                           "fvpFlow");
}
