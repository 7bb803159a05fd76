// plate: the paper's vertical plate that holds the water column and is withdrawn upwards at
// 2 m/s (METHOD §5.4): one layer of type plate along the wet face and co-moving dummy layers on
// the dry side, all in one boundary group. The solver moves them; particleGen only places them.
//
// YAML (system/particleGenDict.yaml):
//     spacing: 0.001          # m, dl (top level; required when particles are made)
//     generators:
//       plate:
//         type: plate
//         plate:
//           x: 0.06           # m, line of the wet face (the physical wall the fluid touches)
//           bottom: 0         # m, lower end: the tank floor line (the plate stands on it)
//           top: 0.14         # m, upper end (square: top - bottom whole spacings)
//           side: right       # right | left: on which side of x the plate's particles lie (dry)
//           wallLayers: 1     # layers of type plate
//           dummyLayers: 2    # layers of type dummy beyond them
//
// Geometry (cell-centred like the tank walls, METHOD §5.3): with s = +1 (right) or -1 (left)
// and L = wallLayers + dummyLayers, for column k = 0..L-1 and row j = 0..ny-1:
//     x_k = x + s (k + 1/2) dl,   y_j = bottom + (j + 1/2) dl,   ny = (top - bottom) / dl
// (whole within 1e-6, InputError at `top` otherwise). Column k has type plate for
// k < wallLayers, dummy beyond. The rows start dl/2 above `bottom`: with bottom = the tank's
// floor line they sit on the floor's wall row (y = bottom - dl/2) at the lattice distance dl,
// and the plate does not overlap the floor layers. A fluidBlock ending at max.x = x meets the
// plate's first column at the distance dl. Group: "<instance>".
//
// On the triangular lattice (particleGenDict `lattice: triangular`, Scene.hpp) the plate takes
// the lattice's nodes of the rows between `bottom` and `top` on its dry side, in layers of the
// lattice's side a from the wet face as the tank's side walls do: layer m holds the nodes with
// m a <= s (x_node - x) < (m + 1) a (one node per row and layer, a zig-zag face), type plate
// for m < wallLayers. A node on the face line belongs to the plate; a fluidBlock ending at
// max.x = x holds only the nodes with x_node < x, so the two meet at the lattice distance.
//
// Reference: the paper's plate stands at x = 0.06 m in the 0.26 m tank and is pulled
// vertically at 2.0 m/s (Zhang et al. 2009, §3.1; METHOD §5.4, §13.1).
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp {

class Plate : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "vertical plate: one plate layer and dummy layers on its dry side (removable dam)";
    }
    Plate(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    void generateTriangular(Scene& scene) const;

    double x_, bottom_, top_;
    double side_; ///< +1 right, -1 left
    long wallLayers_, dummyLayers_;
};

} // namespace fvp
