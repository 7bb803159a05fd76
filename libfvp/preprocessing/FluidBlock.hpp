// fluidBlock: a rectangle of fluid particles on the cell-centred lattice of spacing dl
// (METHOD §0, §5.3): every particle owns one dl x dl cell, the box is tiled by whole cells.
//
// YAML (system/particleGenDict.yaml):
//     spacing: 0.001                 # m, dl (top level; required when particles are made)
//     generators:
//       water:
//         type: fluidBlock
//         fluidBlock:
//           min: [0, 0]              # m, lower left corner of the box
//           max: [0.06, 0.12]        # m, upper right corner
//           velocity: [0, 0]         # m/s, initial velocity of every particle
//
// Particles (type fluid, no group, bodyId -1), for i = 0..nx-1, j = 0..ny-1 (j outer):
//     x_ij = min + ((i + 1/2) dl, (j + 1/2) dl),   n_a = (max_a - min_a) / dl.
// n_a must be a whole number within 1e-6 and at least 1 (InputError at `max` otherwise, saying
// along which axis and by how much). With the tank of the same min/max the box's edges are the
// physical walls (the tank's wall layer lies dl/2 outside them).
//
// Reference: the paper's water column is 0.06 x 0.12 m at dl = 1 mm, 60 x 120 = 7200 particles
// (Zhang et al. 2009, §3.1; METHOD §13.1).
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp {

class FluidBlock : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "fluid particles filling a box on the cell-centred lattice of the spacing";
    }
    FluidBlock(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    Vector min_, max_, velocity_;
};

} // namespace fvp
