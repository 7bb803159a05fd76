// removeAt: a wall (or boundary particle group) at rest until a given time, then removed (the
// paper's plate, withdrawn at t = 0 after the stack settled from t = -1 s [Z09 §3.1]).
//
// Description
//     present(t) = t < time;  velocity 0
//   nextEvent() returns `time`, so that a solver lands a step on it and the removal happens
//   exactly there.
//
// Usage
//   DEM wall (constant/demProperties.yaml):
//     walls:
//       plate:
//         type: removeAt
//         start: [0.06, 0]
//         end: [0.06, 0.26]
//         removeAt: { time: 0 }
//   FVP boundary group (constant/fvpProperties.yaml):
//     motion:
//       plate: { type: removeAt, removeAt: { time: 0 } }
//
// Parameters
//   time  s  removal time (default 0)
#pragma once

#include "libcore/motion/PrescribedMotion.hpp"

namespace fvp::motion {

class RemoveAt : public PrescribedMotion {
public:
    static ParameterSchema schema();
    static std::string description() { return "wall at rest until 'time', then removed"; }
    explicit RemoveAt(const ModelChoice& choice);

    bool present(double t) const override { return t < time_; }
    double nextEvent(double t) const override { return t < time_ ? time_ : great; }
    std::string summary() const override;

private:
    double time_; ///< s
};

} // namespace fvp::motion
