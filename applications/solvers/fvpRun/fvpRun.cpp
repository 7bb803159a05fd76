// fvpRun: runs any case; the solver module is chosen by `solver:` in system/controlDict.yaml
// (like OpenFOAM's foamRun). fvpFlow, demFlow and fvpDemFlow are the same loop restricted to
// one module.
#include "AppMain.hpp"

int main(int argc, char** argv) {
    return fvp::solverMain(argc, argv, "fvpRun",
                           "Run an OpenFVP case with the solver module named in "
                           "system/controlDict.yaml",
                           "");
}
