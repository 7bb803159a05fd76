// translate: a wall (or boundary particle group) at rest until `startTime`, then translating with
// a constant velocity (the plate pulled up at 2 m/s, METHOD §5.4, §10.6), optionally stopping at
// `endTime`.
//
// Description
//     displacement(t) = velocity * clamp(t - startTime, 0, endTime - startTime)
//     velocity(t)     = velocity for startTime <= t < endTime, else 0
//   For a DEM wall the velocity enters the relative contact velocity (METHOD §10.3:
//   u_jj = u_wall); FVP plate particles carry it as their prescribed u.
//
// Usage
//   DEM wall (constant/demProperties.yaml):
//     walls:
//       plate:
//         type: translate
//         start: [0.06, 0]
//         end: [0.06, 0.26]
//         translate: { velocity: [0, 2], startTime: 0 }
//   FVP boundary group (constant/fvpProperties.yaml):
//     motion:
//       plate: { type: translate, translate: { velocity: [0, 2], startTime: 0 } }
//
// Parameters
//   velocity   m/s  wall velocity (required)
//   startTime  s    start of the motion (default 0)
//   endTime    s    end of the motion (default: never); must be after startTime
#pragma once

#include "libcore/motion/PrescribedMotion.hpp"

namespace fvp::motion {

class Translate : public PrescribedMotion {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "wall at rest until 'startTime', then moving with 'velocity'";
    }
    explicit Translate(const ModelChoice& choice);

    Vector displacement(double t) const override;
    Vector velocity(double t) const override;
    double nextEvent(double t) const override;
    std::string summary() const override;

private:
    Vector velocity_; ///< m/s
    double start_;    ///< s
    double end_;      ///< s
};

} // namespace fvp::motion
