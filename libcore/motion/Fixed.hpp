// fixed: a wall (or boundary particle group) that never moves (tank walls).
//
// Usage
//   DEM wall (constant/demProperties.yaml):
//     walls:
//       floor: { type: fixed, start: [0, 0], end: [0.26, 0] }
//   FVP boundary group (constant/fvpProperties.yaml; the default of a group not listed):
//     motion:
//       plate: { type: fixed }   # a plate that stays in place
#pragma once

#include "libcore/motion/PrescribedMotion.hpp"

namespace fvp::motion {

class Fixed : public PrescribedMotion {
public:
    static ParameterSchema schema() { return ParameterSchema("fixed"); }
    static std::string description() { return "wall at rest for the whole run"; }
    explicit Fixed(const ModelChoice&) {}
    std::string summary() const override { return "fixed"; }
};

} // namespace fvp::motion
