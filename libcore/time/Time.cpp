#include "libcore/time/Time.hpp"

#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp {

namespace {

/// More write intervals than a long can count (|q| >= 9e18), or a NaN/infinite time: the cast
/// to long would be undefined behaviour.
bool countable(double q) {
    return std::abs(q) < 9.0e18;
}

/// Whole write intervals in t (the index of the last write time at or before t).
double writeIntervalsIn(double t, double interval) {
    return std::floor(t / interval + 1e-9);
}

} // namespace

WriteControl parseWriteControl(const std::string& w) {
    if (w == "timeStep")
        return WriteControl::TimeStep;
    if (w == "runTime")
        return WriteControl::RunTime;
    return WriteControl::AdjustableRunTime;
}

ParameterSchema Time::schema() {
    ParameterSchema s("system/controlDict.yaml: run control");
    s.model("solver", "solver").required().doc("solver module run by the time loop");
    s.wordList("libs")
        .defaultValue(ParamValue(std::vector<std::string>{}))
        .doc("plugin libraries to load (paths relative to the case, or names)");
    s.word("startFrom")
        .options({"firstTime", "startTime", "latestTime"})
        .defaultValue("latestTime")
        .doc("which time directory the run starts from");
    s.real("startTime").unit("s").defaultValue(0.0).doc("start time when startFrom: startTime");
    s.real("endTime").unit("s").required().doc("time at which the run stops");
    s.real("deltaT").unit("s").required().positive().doc("first (or fixed) time step");
    s.real("maxDeltaT").unit("s").positive().doc("upper bound of the adjustable time step");
    s.boolean("adjustTimeStep")
        .defaultValue(ParamValue(true))
        .doc("let the solver module choose the time step (bounded by maxDeltaT)");
    s.word("writeControl")
        .options({"timeStep", "runTime", "adjustableRunTime"})
        .defaultValue("timeStep")
        .doc("how writeInterval is counted");
    s.real("writeInterval")
        .required()
        .positive()
        .doc("steps (timeStep) or seconds (runTime, adjustableRunTime) between writes");
    s.integer("purgeWrite")
        .defaultValue(0)
        .nonNegative()
        .doc("keep only the newest N written time directories (0 keeps all)");
    s.integer("timePrecision")
        .defaultValue(6)
        .range(1, 17)
        .doc("significant digits of time-directory names");
    s.boolean("writeAtEnd").defaultValue(ParamValue(true)).doc("always write the final time");
    s.integer("logInterval").defaultValue(1).min(1).doc("one log line every N steps");
    auto wrapper = std::make_shared<ParameterSchema>("function object write control");
    wrapper->word("writeControl")
        .options({"timeStep", "runTime", "adjustableRunTime", "writeTime"})
        .defaultValue("timeStep")
        .doc("when the function object executes");
    wrapper->real("writeInterval")
        .defaultValue(1.0)
        .positive()
        .doc("steps (timeStep), seconds (runTime, adjustableRunTime) or writes (writeTime)");
    wrapper->boolean("enabled").defaultValue(ParamValue(true)).doc("switch the object off");
    s.modelMap("functions", "functionObject")
        .wrapper(wrapper)
        .doc("function objects: output written while the solver runs");
    return s;
}

Time::Time(const ParameterValues& p)
    : startTimeSetting_(p.real("startTime")), endTime_(p.real("endTime")),
      deltaT0_(p.real("deltaT")), maxDeltaT_(p.has("maxDeltaT") ? p.real("maxDeltaT") : great),
      adjust_(p.boolean("adjustTimeStep")),
      writeControl_(parseWriteControl(p.word("writeControl"))),
      writeInterval_(p.real("writeInterval")),
      purgeWrite_(static_cast<int>(p.integer("purgeWrite"))),
      precision_(static_cast<int>(p.integer("timePrecision"))),
      writeAtEnd_(p.boolean("writeAtEnd")),
      logInterval_(static_cast<long>(p.integer("logInterval"))), deltaT_(p.real("deltaT")) {
    const std::string& sf = p.word("startFrom");
    startFrom_ = sf == "firstTime"   ? StartFrom::FirstTime
                 : sf == "startTime" ? StartFrom::StartTime
                                     : StartFrom::LatestTime;
    if (writeControl_ == WriteControl::TimeStep && std::floor(writeInterval_) != writeInterval_)
        throw p.error("writeInterval",
                      fmt::format("writeInterval {} must be a whole number of steps with "
                                  "writeControl: timeStep",
                                  writeInterval_),
                      "give an integer, or use writeControl: adjustableRunTime for seconds");
    if (writeControl_ != WriteControl::TimeStep)
        for (const char* name : {"startTime", "endTime"})
            if (!countable(writeIntervalsIn(p.real(name), writeInterval_)))
                throw p.error(name,
                              fmt::format("{} {} s is more than 9e18 write intervals of {} s", name,
                                          p.real(name), writeInterval_),
                              "choose a larger writeInterval, or a finite time of sensible size");
    if (p.has("maxDeltaT") && deltaT0_ > maxDeltaT_)
        throw p.error("deltaT",
                      fmt::format("deltaT {} is larger than maxDeltaT {}", deltaT0_, maxDeltaT_),
                      "make deltaT <= maxDeltaT");
}

std::string Time::timeName() const {
    return fvp::timeName(value_, precision_);
}
std::string Time::timeName(double t) const {
    return fvp::timeName(t, precision_);
}

double Time::tolerance() const {
    return 1e-9 * std::max(deltaT_, 1e-300);
}

void Time::setStart(double t, long index) {
    if (writeControl_ != WriteControl::TimeStep) {
        const double q = writeIntervalsIn(t, writeInterval_);
        if (!countable(q))
            throw IoError(fmt::format("start time {} s is more than 9e18 write intervals of {} s",
                                      t, writeInterval_),
                          "start time directory " + fvp::timeName(t, precision_),
                          "start from a time directory of sensible size, or choose a larger "
                          "writeInterval");
        writeIndex_ = static_cast<long>(q);
    }
    value_ = t;
    index_ = index;
    writeTime_ = false;
}

double Time::nextWriteTime() const {
    if (writeControl_ != WriteControl::AdjustableRunTime)
        return great;
    return static_cast<double>(writeIndex_ + 1) * writeInterval_;
}

double Time::nextDeltaT(double moduleMaxDeltaT, const std::vector<double>& targets) {
    double dt = adjust_ ? std::min({moduleMaxDeltaT, maxDeltaT_}) : deltaT0_;
    if (!(dt > 0) || !std::isfinite(dt))
        dt = std::min(deltaT0_, maxDeltaT_);

    // Land exactly on write times and function-object targets with equal steps no longer
    // than dt (OpenFOAM's rule). endTime only clips the last step, so that a run ending at a
    // write time and restarted follows the unbroken run's steps exactly. The targets, then the
    // next write time (no copy of the list: the step allocates nothing).
    const auto landOn = [&](double target) {
        const double remaining = target - value_;
        if (!(remaining > 0) || target >= great)
            return;
        const double nSteps = remaining / dt;
        if (nSteps < 1.0 + 1e-9)
            dt = remaining;
        else if (adjust_)
            dt = std::min(dt, remaining / std::ceil(nSteps - 1e-6));
    };
    for (const double target : targets)
        landOn(target);
    landOn(nextWriteTime());
    const double toEnd = endTime_ - value_;
    if (toEnd > 0 && toEnd < dt * (1.0 + 1e-9))
        dt = toEnd;
    deltaT_ = dt;
    return dt;
}

void Time::advance(double dt) {
    deltaT_ = dt;
    value_ += dt;
    ++index_;
    const double tol = 1e-9 * dt;
    // Snap onto the targets hit within rounding, so names and write decisions are exact.
    if (std::abs(value_ - endTime_) <= tol)
        value_ = endTime_;
    writeTime_ = false;
    switch (writeControl_) {
    case WriteControl::TimeStep:
        writeTime_ = index_ % static_cast<long>(writeInterval_) == 0;
        break;
    case WriteControl::AdjustableRunTime: {
        const double next = nextWriteTime();
        if (std::abs(value_ - next) <= tol)
            value_ = next;
        [[fallthrough]];
    }
    case WriteControl::RunTime: {
        const long idx = static_cast<long>(std::floor(value_ / writeInterval_ + 1e-9));
        if (idx > writeIndex_) {
            writeIndex_ = idx;
            writeTime_ = true;
        }
        break;
    }
    }
}

bool Time::running() const {
    return value_ < endTime_ - 1e-12 * std::max(1.0, std::abs(endTime_));
}

bool Time::writeTime() const {
    return writeTime_;
}

void Time::writeState(StateWriter& state) const {
    state.put("time.value", value_);
    state.put("time.index", static_cast<std::int64_t>(index_));
    state.put("time.deltaT", deltaT_);
    state.put("time.writeIndex", static_cast<std::int64_t>(writeIndex_));
}

void Time::readState(const StateReader& state) {
    const double value = state.getReal("time.value");
    const std::int64_t index = state.getInt("time.index");
    const double deltaT = state.has("time.deltaT") ? state.getReal("time.deltaT") : deltaT_;
    const char* corrupt = "the state file is damaged or was not written by OpenFVP; restart from "
                          "another time directory";
    auto fail = [&](const std::string& what) {
        throw IoError(what, state.file().string(), corrupt);
    };
    if (!std::isfinite(value))
        fail(fmt::format("state file entry 'time.value' is {}, not a finite time", value));
    if (index < 0)
        fail(fmt::format("state file entry 'time.index' is {}, a negative step count", index));
    if (!(deltaT > 0.0) || !std::isfinite(deltaT))
        fail(fmt::format("state file entry 'time.deltaT' is {}, not a positive time step", deltaT));
    // Write times are multiples of the *current* writeInterval, so a restart that changes it
    // writes on the new multiples; for an unchanged interval this equals the stored count.
    if (writeControl_ != WriteControl::TimeStep) {
        const double q = writeIntervalsIn(value, writeInterval_);
        if (!countable(q))
            throw IoError(fmt::format("the state's time {} s is more than 9e18 write intervals of "
                                      "{} s",
                                      value, writeInterval_),
                          state.file().string(),
                          "choose a larger writeInterval, or restart from another time directory");
        writeIndex_ = static_cast<long>(q);
    }
    value_ = value;
    index_ = static_cast<long>(index);
    deltaT_ = deltaT;
    writeTime_ = false;
}

} // namespace fvp
