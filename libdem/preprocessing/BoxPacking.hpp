// boxPacking: discs filling a box, on a square or hexagonal lattice or at random positions
// (random sequential addition, reproducible from a seed), never overlapping.
//
// YAML:
//     generators:
//       fill:
//         type: boxPacking
//         boxPacking:
//           min: [0, 0]             # m
//           max: [0.5, 0.5]         # m
//           diameter: 0.01          # m
//           material: 0             # index into bodies.density of demProperties
//           arrangement: hexagonal  # square | hexagonal | random
//           count: 0                # bodies (random: required; lattices: 0 = fill the box)
//           clearance: 0.0001       # m, minimum gap between discs and to the box
//           seed: 1                 # random arrangement
//           maxAttempts: 1000000    # random: tries before giving up
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp::dem {

class BoxPacking : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "discs in a box: square, hexagonal or random packing without overlaps";
    }
    BoxPacking(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    Vector min_, max_;
    double diameter_;
    std::int32_t material_;
    double clearance_;
    std::string arrangement_;
    long count_, seed_, maxAttempts_;
};

} // namespace fvp::dem
