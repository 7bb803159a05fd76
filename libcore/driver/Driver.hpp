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
    /// When > 0, stop after this many steps as a SIGTERM would: write the current time and
    /// return (a run to a mid time whose restart continues bitwise, since the step sequence is
    /// not shortened to land on an end time).
    long maxSteps = 0;
};

struct RunResult {
    bool completed = false;         ///< reached endTime
    int signal = 0;                 ///< SIGINT/SIGTERM that stopped the run, or 0
    bool stoppedByMaxSteps = false; ///< DriverOptions::maxSteps reached before endTime
    double time = 0.0;              ///< time reached
    long steps = 0;                 ///< steps taken in this run
    std::string lastWritten;        ///< name of the last time directory written ("" if none)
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
/// A NumericalError of a step is rethrown after the state at the start of that step (the last
/// good state) has been written to <case>/crash/<time>/ (lastGoodDirectory), with a note that
/// says where; no time directory is written or changed then.
RunResult runCase(const DriverOptions& options, std::ostream& log);

/// Directory, relative to the case, that holds the last good states of failed runs. Its
/// sub-directories are named like time directories but are never listed as times: a restart
/// does not start from them unless the user copies one into the case.
inline constexpr const char* lastGoodDirectory = "crash";

} // namespace fvp
