// fvpPostProcess: run function objects on saved time directories, as OpenFOAM's
// `postProcess -func`. The rules (which objects, where the output goes) are in
// libcore/driver/PostProcess.hpp.
//
//   fvpPostProcess                                every function object of controlDict, all times
//   fvpPostProcess --latestTime                   the newest time only
//   fvpPostProcess --time 0.1:0.5                 a range (inclusive); --time 0,0.2,1 a list
//   fvpPostProcess --func front                   one entry of functions: (or every entry of a
//                                                 type, or a type with its defaults)
//   fvpPostProcess --func centroid --coeffs '{length: 0.26}'   a type with these coefficients
//   fvpPostProcess --overwrite                    replace postProcessing/<name>/<firstTime>/
#include "AppMain.hpp"

#include "libcore/driver/PostProcess.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"Run OpenFVP function objects on saved time directories; output in "
                 "postProcessing/<name>/<firstTime>/",
                 "fvpPostProcess"};
    fvp::PostProcessOptions options;
    std::string caseDir = ".";
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    fvp::addTimeSelectionOptions(app, options.timeSpec, options.latestTime);
    app.add_option("--func", options.function,
                   "run only this function object: an entry of functions: in "
                   "system/controlDict.yaml, or a type (fvpInfo functionObject)");
    app.add_option("--coeffs", options.coefficients,
                   "coefficients of --func as a YAML map, e.g. '{length: 0.26}'");
    app.add_flag("--overwrite", options.overwrite,
                 "replace an existing postProcessing/<name>/<firstTime>/ (e.g. the run's own)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    options.caseDir = caseDir;
    return fvp::guardedMain("fvpPostProcess", [&] {
        fvp::postProcessCase(options, std::cout);
        return 0;
    });
}
