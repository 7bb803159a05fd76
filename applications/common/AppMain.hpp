// What every OpenFVP main does: register the built-in models, run, and turn an exception into
// one paragraph on stderr and an exit code (library code never exits).
//
// Exit codes: 0 success; 1 other error; 2 input error; 3 numerical error; 4 I/O error;
// 70 internal error (a bug); 128 + signal when stopped by SIGINT/SIGTERM (state written).
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace fvp {

/// Run `body` with the built-in models registered; map exceptions to messages and exit codes.
int guardedMain(const std::string& application, const std::function<int()>& body);

/// The main of a solver application: `app [--case DIR]`. `requiredSolver` (may be empty) is the
/// only solver module the application accepts.
int solverMain(int argc, char** argv, const std::string& application,
               const std::string& description, const std::string& requiredSolver);

/// The time selection of the utilities that work on saved time directories (fvpToVTK,
/// fvpPostProcess, centroidProbe): --latestTime, or --time with a range 0.1:0.5 or a list
/// 0,0.2,1 (see selectTimeDirectories in libcore/io/TimeDirectories.hpp).
void addTimeSelectionOptions(CLI::App& app, std::string& timeSpec, bool& latestTime);

} // namespace fvp
