// checkCase: validates a case without running it and without writing into it — every
// dictionary its solver reads, against the declared parameters (unknown and missing entries,
// types, ranges, unknown models), the start-up checks of a run (plugins, time control, the
// state of the start time, function objects), and the geometry of the initial state
// (overlapping particles or bodies, particles outside the domain, bodies in walls) and the
// consistency of the time steps. It reports every problem found, each with its file and key
// path (or particle/body index), and exits with 2 when there is any (libcore/driver/
// CaseCheck.hpp). The initial state is checked when it exists (after particleGen).
//
//   checkCase [--case DIR]
#include "AppMain.hpp"

#include "libcore/driver/CaseCheck.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"Check a case without running it: its dictionaries against the declared "
                 "parameters, the initial state's geometry and the time steps; every problem is "
                 "reported (exit 2 when there is any)",
                 "checkCase"};
    std::string caseDir = ".";
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    return fvp::guardedMain("checkCase", [&] {
        const fvp::CaseProblems problems = fvp::checkCase(caseDir, std::cout);
        std::cout.flush();
        for (const auto& p : problems.problems()) {
            std::cerr << fmt::format("\ncheckCase: {}: {}", p.category, p.message);
            if (!p.where.empty())
                std::cerr << fmt::format("\n  where: {}", p.where);
            if (!p.hint.empty())
                std::cerr << fmt::format("\n  fix:   {}", p.hint);
            std::cerr << "\n";
        }
        for (const auto& [series, more] : problems.unlisted())
            std::cerr << fmt::format("\ncheckCase: ... and {} more {}\n", more, series);
        if (problems.empty()) {
            std::cout << "\ncheckCase: no problems found\n";
            return 0;
        }
        std::cerr << fmt::format("\ncheckCase: {} problem{} found in {}\n", problems.count(),
                                 problems.count() == 1 ? "" : "s", caseDir);
        return 2;
    });
}
