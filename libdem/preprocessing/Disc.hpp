// disc: one rigid disc (a cylinder of unit length) placed by its centre.
//
// YAML (system/particleGenDict.yaml):
//     generators:
//       log:
//         type: disc
//         disc:
//           centre: [0.05, 0.06]   # m
//           diameter: 0.02         # m
//           material: 0            # index into bodies.density of demProperties
//           velocity: [0, 0]       # m/s
//           angle: 0               # rad
//           angularVelocity: 0     # rad/s
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp::dem {

class Disc : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() { return "one disc placed by its centre"; }
    Disc(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    BodySpec body_;
};

} // namespace fvp::dem
