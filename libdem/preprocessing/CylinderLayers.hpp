// cylinderLayers: the paper's stack of cylinder layers (Zhang et al. 2009, §3.1; METHOD §13.2):
// hexagonally packed rows of alternately n and n − 1 touching discs, the bottom row of n on the
// floor and against the left wall, between that wall and a plate.
//
// YAML (system/particleGenDict.yaml):
//     generators:
//       stack:
//         type: cylinderLayers
//         cylinderLayers:
//           layers: 6            # rows
//           firstRow: 6          # discs in the bottom row; rows alternate n, n-1
//           diameter: 0.01       # m
//           material: 0          # index into bodies.density of demProperties
//           origin: [0, 0]       # m, the wall/floor corner the stack leans on
//           clearance: 0         # m, gap between neighbouring discs and to the walls
//
// Row k (k = 0 at the bottom) holds n − (k mod 2) discs at
//     x_i = x0 + c + D/2 + (k mod 2)(D + c)/2 + i (D + c),   y_k = y0 + c + D/2 + k (D + c) sin
//     60°.
// With c = 0 the discs touch (the stack of the paper; initial centroid in
// shared/validation/zhang2009_initial_com_geometry.csv).
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp::dem {

class CylinderLayers : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "hexagonal stack of cylinder layers (rows of n and n-1) against a wall";
    }
    CylinderLayers(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    long layers_, firstRow_;
    double diameter_;
    std::int32_t material_;
    double clearance_;
    Vector origin_;
};

} // namespace fvp::dem
