// fixed: a wall that never moves (tank walls).
//
// Usage (constant/demProperties.yaml)
//     walls:
//       floor: { type: fixed, start: [0, 0], end: [0.26, 0] }
#pragma once

#include "libdem/walls/WallMotion.hpp"

namespace fvp::dem::wallMotion {

class Fixed : public WallMotion {
public:
    static ParameterSchema schema() { return ParameterSchema("fixed"); }
    static std::string description() { return "wall at rest for the whole run"; }
    explicit Fixed(const ModelChoice&) {}
    std::string summary() const override { return "fixed"; }
};

} // namespace fvp::dem::wallMotion
