// fvpDemFlow: runs solid–fluid cases (solver: fvpDemFlow in system/controlDict.yaml): the FVP
// fluid with rigid bodies of solid particles, coupled by the PMS projection, with DEM contacts
// sub-cycled in every fluid step (METHOD §6-10; libcoupling/solver/CoupledSolver.hpp).
#include "AppMain.hpp"

int main(int argc, char** argv) {
    return fvp::solverMain(argc, argv, "fvpDemFlow",
                           "Run a solid-fluid case: FVP fluid, rigid bodies by PMS and DEM "
                           "(constant/fvpProperties.yaml, demProperties.yaml, "
                           "couplingProperties.yaml)",
                           "fvpDemFlow");
}
