// wallArrival: the first time any body's surface reaches a named wall, or the line x = X
// (the paper: the first cylinder reaching the right wall, METHOD §13.3 item 5).
//
// Description
//   Evaluated by the DEM after every sub-step (so the time is exact to one DEM step, whatever
//   the write control): arrival when  min_i (dist(r_i, wall) - R_i) <= tolerance  at a time
//   >= startTime (the settling phase, t < 0, is ignored by default). The time and the body are
//   written once per run and kept in the restart state, so a restarted run reports the arrival
//   of the earlier part.
//
// Usage (system/controlDict.yaml)
//     functions:
//       arrival:
//         type: wallArrival
//         wallArrival: { wall: right, tolerance: 1.0e-4 }     # or { x: 0.26 }
//
// Output: postProcessing/<name>/<startTime>/wallArrival.dat: one line, the arrival time and the
// bodyId (nothing while no body has arrived).
//
// Runs only while a solver runs: fvpPostProcess refuses it on saved times and says why
// (savedTimesLimitation() below).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"
#include "libdem/solver/DemSystem.hpp"

#include <memory>

namespace fvp::dem {

class WallArrival : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "first time a body reaches a wall or a line x = X (kept in the restart state)";
    }
    WallArrival(const ModelChoice& choice, const FunctionObjectContext& context);

    void start(const RunState& state) override;
    void end(const RunState& state) override;
    std::string savedTimesLimitation() const override {
        return "the arrival is detected after every DEM sub-step, far finer than the saved "
               "times (a run's arrival is kept in its state files: dem.arrival)";
    }

protected:
    void execute(const RunState& state) override;

private:
    ArrivalSpec spec_;
    DemSystem* dem_ = nullptr; ///< borrowed from the module, set by start()
    std::size_t monitor_ = 0;
    bool written_ = false;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::dem
