// centroidProbe: the centroid series of the bodies [Z09 eq. 48] on the saved times of a DEM or
// coupled case — fvpPostProcess with the `centroid` function object preset:
//
//   centroidProbe                       the centroid entries of controlDict (any name), all times
//   centroidProbe --length 0.26         a centroid with L = 0.26 m (and --origin x,y)
//   centroidProbe --latestTime | --time 0:0.5 | --overwrite     as fvpPostProcess
//
// Output: postProcessing/<name>/<firstTime>/centroid.dat (x_aver/L, y_aver/L), printed too.
#include "AppMain.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/driver/PostProcess.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

/// Whether system/controlDict.yaml has a function object of type centroid (a missing or
/// unreadable case is left for postProcessCase to report).
bool hasCentroidEntry(const std::filesystem::path& caseDir) {
    fvp::Case c(caseDir);
    if (!c.hasFile("system/controlDict.yaml"))
        return true;
    const fvp::Dictionary functions = c.dictionary("system/controlDict.yaml").optional("functions");
    if (!functions.isMap())
        return true;
    for (const auto& name : functions.keys()) {
        const fvp::Dictionary entry = functions.at(name);
        if (entry.isMap() && entry.has("type") && entry.get<std::string>("type") == "centroid")
            return true;
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The centroid series (x_aver/L, y_aver/L, eq. 48) of the bodies on the saved "
                 "times of a DEM or coupled case",
                 "centroidProbe"};
    fvp::PostProcessOptions options;
    options.application = "centroidProbe";
    options.function = "centroid";
    std::string caseDir = ".";
    double length = 0.0;
    std::vector<double> origin;
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    fvp::addTimeSelectionOptions(app, options.timeSpec, options.latestTime);
    auto* lengthOption =
        app.add_option("--length", length,
                       "L in m (default: the centroid entries of system/controlDict.yaml)")
            ->check(CLI::PositiveNumber);
    app.add_option("--origin", origin, "point the centres are measured from, x,y in m")
        ->delimiter(',')
        ->expected(2)
        ->needs(lengthOption);
    app.add_flag("--overwrite", options.overwrite,
                 "replace an existing postProcessing/<name>/<firstTime>/");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    options.caseDir = caseDir;
    if (length > 0.0)
        options.coefficients = origin.empty()
                                   ? fmt::format("{{length: {:.17g}}}", length)
                                   : fmt::format("{{length: {:.17g}, origin: [{:.17g}, {:.17g}]}}",
                                                 length, origin[0], origin[1]);
    return fvp::guardedMain("centroidProbe", [&] {
        if (length <= 0.0 && std::filesystem::is_directory(caseDir) && !hasCentroidEntry(caseDir))
            throw fvp::InputError("system/controlDict.yaml has no centroid function object, so "
                                  "the normalising length L is not known",
                                  fvp::InputLocation{"command line", "--length", -1, -1},
                                  "give it with --length L (m), e.g. the tank length");
        const fvp::PostProcessResult r = fvp::postProcessCase(options, std::cout);
        for (const auto& dir : r.outputDirs) {
            std::ifstream in(dir / "centroid.dat");
            std::cout << "\n" << (dir / "centroid.dat").string() << ":\n" << in.rdbuf();
        }
        return 0;
    });
}
