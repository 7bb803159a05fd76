// Run time control from system/controlDict.yaml, in the manner of OpenFOAM's Time.
//
// YAML (system/controlDict.yaml):
//     solver: fvpFlow              # solver module (fvpInfo solver)
//     libs: []                     # plugin libraries to load
//     startFrom: latestTime        # firstTime | startTime | latestTime
//     startTime: 0                 # s, used with startFrom: startTime
//     endTime: 1.0                 # s
//     deltaT: 1.0e-4               # s, first (or fixed) time step
//     maxDeltaT: 1.0e-4            # s, upper bound of the adjustable step
//     adjustTimeStep: true         # let the solver module choose the step (<= maxDeltaT)
//     writeControl: adjustableRunTime  # timeStep | runTime | adjustableRunTime
//     writeInterval: 0.01          # steps (timeStep) or s
//     purgeWrite: 0                # keep only the newest N time directories (0 = all)
//     timePrecision: 6             # significant digits of time-directory names
//     writeAtEnd: true             # always write the final time
//     logInterval: 1               # one log line every N steps
//     functions: {}                # function objects (fvpInfo functionObject)
//
// Write times are multiples of writeInterval counted from t = 0, so a restarted run writes at the
// same times as an unbroken one.
#pragma once

#include "libcore/config/Parameters.hpp"

#include <string>
#include <vector>

namespace fvp {

class StateWriter;
class StateReader;

enum class WriteControl { TimeStep, RunTime, AdjustableRunTime };
enum class StartFrom { FirstTime, StartTime, LatestTime };

WriteControl parseWriteControl(const std::string& word);

class Time {
public:
    static ParameterSchema schema();

    explicit Time(const ParameterValues& controlDict);

    // -- settings
    // ----------------------------------------------------------------------------------
    StartFrom startFrom() const { return startFrom_; }
    double startTimeSetting() const { return startTimeSetting_; }
    double endTime() const { return endTime_; }
    double deltaTSetting() const { return deltaT0_; }
    double maxDeltaT() const { return maxDeltaT_; }
    bool adjustTimeStep() const { return adjust_; }
    WriteControl writeControl() const { return writeControl_; }
    double writeInterval() const { return writeInterval_; }
    int purgeWrite() const { return purgeWrite_; }
    int precision() const { return precision_; }
    bool writeAtEnd() const { return writeAtEnd_; }
    long logInterval() const { return logInterval_; }

    // -- state
    // ---------------------------------------------------------------------------------------
    double value() const { return value_; }
    long timeIndex() const { return index_; }
    double deltaT() const { return deltaT_; }
    std::string timeName() const; ///< OpenFOAM-style name of the current time
    std::string timeName(double t) const;

    /// Set the time the run starts from (called once by the driver after reading the start
    /// directory; restores the write bookkeeping so a restart continues as an unbroken run).
    void setStart(double t, long index);

    /// Choose the next step: the module's stable step (when adjustTimeStep), capped by
    /// maxDeltaT, shortened to land exactly on the next write time (adjustableRunTime), on the
    /// extra `targets` (function objects with adjustableRunTime), and on endTime.
    double nextDeltaT(double moduleMaxDeltaT, const std::vector<double>& targets = {});

    /// Advance by the step chosen by nextDeltaT(). Snaps onto write/end times hit within
    /// rounding.
    void advance(double dt);

    bool running() const;   ///< current time is before endTime
    bool writeTime() const; ///< the step just taken ends on a write time
    /// Time of the next adjustable write (adjustableRunTime) or great.
    double nextWriteTime() const;

    void writeState(StateWriter& state) const;
    void readState(const StateReader& state);

private:
    double tolerance() const;

    StartFrom startFrom_;
    double startTimeSetting_;
    double endTime_;
    double deltaT0_;
    double maxDeltaT_;
    bool adjust_;
    WriteControl writeControl_;
    double writeInterval_;
    int purgeWrite_;
    int precision_;
    bool writeAtEnd_;
    long logInterval_;

    double value_ = 0.0;
    long index_ = 0;
    double deltaT_;
    long writeIndex_ = 0; ///< number of write intervals completed (runTime/adjustableRunTime)
    bool writeTime_ = false;
};

} // namespace fvp
