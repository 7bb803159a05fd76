#include "AppMain.hpp"

#include "libcore/driver/Driver.hpp"
#include "libcore/error/Error.hpp"
#include "libcoupling/registerAllModels.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <iostream>

namespace fvp {

int guardedMain(const std::string& application, const std::function<int()>& body) {
    try {
        registerAllModels();
        return body();
    } catch (const Error& e) {
        std::cout.flush();
        std::cerr << "\n" << application << ": " << e.paragraph() << "\n";
        return e.exitCode();
    } catch (const YAML::Exception& e) {
        std::cout.flush();
        std::cerr << "\n" << application << ": Input error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cout.flush();
        std::cerr << "\n"
                  << application
                  << ": Error: out of memory\n  fix:   reduce the number of particles or use a "
                     "machine with more memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "\n"
                  << application << ": Unexpected error: " << e.what()
                  << "\n  fix:   please report this with the case that triggers it\n";
        return 1;
    }
}

int solverMain(int argc, char** argv, const std::string& application,
               const std::string& description, const std::string& requiredSolver) {
    CLI::App app{description, application};
    DriverOptions options;
    options.application = application;
    options.requiredSolver = requiredSolver;
    std::string caseDir = ".";
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    app.add_option("--max-steps", options.maxSteps,
                   "stop after this many steps, writing the current time as SIGTERM does "
                   "(0: run to endTime); a restart from it continues bitwise")
        ->check(CLI::NonNegativeNumber);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    options.caseDir = caseDir;
    return guardedMain(application, [&] {
        const RunResult r = runCase(options, std::cout);
        return r.signal != 0 ? 128 + r.signal : 0;
    });
}

void addTimeSelectionOptions(CLI::App& app, std::string& timeSpec, bool& latestTime) {
    auto* latest = app.add_flag("--latestTime", latestTime, "only the newest time directory");
    app.add_option("--time", timeSpec,
                   "times: a range 0.1:0.5 (inclusive, either end may be open) or a list 0,0.2,1")
        ->excludes(latest);
}

} // namespace fvp
