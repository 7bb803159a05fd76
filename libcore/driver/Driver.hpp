// The generic time loop shared by every solver application (fvpRun, fvpFlow, demFlow, ...):
// read system/controlDict.yaml, load `libs:`, build the solver module by name, read the start
// time directory, then loop — negotiate the step, solve, run function objects, write — with one
// log line per step (or every logInterval steps), a progress bar on a terminal, clean stops on
// SIGINT/SIGTERM (the current time is written), and a profile of named timers at the end.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

class Case;
class Dictionary;
class ParameterValues;
class Time;
struct TimeDir;

struct DriverOptions {
    std::filesystem::path caseDir = ".";
    /// When set, controlDict's `solver:` must name this module (fvpFlow runs only fvpFlow cases).
    std::string requiredSolver;
    /// Application name for the banner and messages.
    std::string application = "fvpRun";
};

struct RunResult {
    bool completed = false;  ///< reached endTime
    int signal = 0;          ///< SIGINT/SIGTERM that stopped the run, or 0
    double time = 0.0;       ///< time reached
    long steps = 0;          ///< steps taken in this run
    std::string lastWritten; ///< name of the last time directory written ("" if none)
};

// Start-up checks of runCase, shared with checkCase (CaseCheck.hpp).

/// InputError when `solver:` of the controlDict holds the module's parameters (they belong in
/// its property files, where they are read; here they would be ignored).
void checkSolverBlock(const Dictionary& controlDict);
/// The time directory a run starts from (startFrom, startTime); InputError when there is none.
const TimeDir& startDirectory(const std::vector<TimeDir>& times, const Time& time, const Case& c,
                              const ParameterValues& control);
/// InputError when endTime lies before the start time.
void checkEndTime(const Time& time, const ParameterValues& control, const std::string& startName);

/// Run a case to its endTime (or until a signal). Throws fvp::Error on bad input or failure.
RunResult runCase(const DriverOptions& options, std::ostream& log);

} // namespace fvp
