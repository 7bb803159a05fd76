// tank: the walls of a rectangular tank as layers of boundary particles, 1 wall layer and 2
// dummy layers by default (METHOD §5.3, [lit: Koshizuka & Oka 1996; PolyMPS]).
//
// YAML (system/particleGenDict.yaml):
//     spacing: 0.001                    # m, dl (top level; required when particles are made)
//     domain: { min: [-0.003, -0.003], max: [0.263, 0.263] }   # must hold the outer layers
//     generators:
//       tank:
//         type: tank
//         tank:
//           min: [0, 0]                 # m, floor line y = min.y, left wall line x = min.x
//           max: [0.26, 0.26]           # m, right wall line x = max.x, side walls up to max.y
//           wallLayers: 1               # layers of type wall (pressure unknowns)
//           dummyLayers: 2              # layers of type dummy beyond them
//           walls: [floor, left, right] # which of floor, left, right, top exist
//
// Geometry (cell-centred, METHOD §5.3): the min/max lines are the physical walls; every particle
// owns one dl x dl cell, so the lattice is that of a fluidBlock with the same min/max and layer
// k = 0, 1, ..., L-1 (L = wallLayers + dummyLayers) lies (k + 1/2) dl outside its wall line:
//     floor  y_k = min.y - (k + 1/2) dl,  x = min.x + (i + 1/2) dl,  i = 0..nx-1
//     left   x_k = min.x - (k + 1/2) dl,  y = min.y + (j + 1/2) dl,  j = 0..ny-1
//     right  x_k = max.x + (k + 1/2) dl,  same y
//     top    y_k = max.y + (k + 1/2) dl,  same x as the floor
// with n_a = (max_a - min_a) / dl whole (InputError at `max` otherwise). Layer k has type wall
// for k < wallLayers, dummy beyond. Where the floor (top) meets a side wall, the L x L corner
// block is filled and belongs to the floor (top) group; its particle (m, k) (m cells outside
// the side wall line, k outside the floor line) is in the square ring max(m, k), so the wall
// layer turns the corner as a ring of wall type and the dummy layers as rings of dummy type.
// Counts: floor L (nx + L [left] + L [right]), each side wall L ny, top like the floor.
//
// With `lattice: triangular` (particleGenDict, top level; 2D): the nodes of the triangular
// lattice (libcore/preprocessing/Scene.hpp, TriangularLattice: side a, rows h = a sqrt(3)/2)
// outside the box, in layer k = floor(distance outside the line / a) beyond a side wall (x <=
// min.x or x >= max.x: the side walls zig-zag with the rows) and k = floor(distance / h) below
// the floor (y <= min.y) or above the top (y >= max.y), ring max(m, k) at the corners, the same
// types, groups and normals as above. The fluidBlock of the same lattice fills the nodes
// strictly inside, so the two mesh for any box. The floor (top) line must lie halfway between
// two rows, y0 + k h (InputError at `min` or `max` otherwise, with the nearest such lines):
// then the first row of water is h/2 above the floor, as dl/2 on the square lattice.
//
// Groups (Scene::groups, for the force on each wall): "<instance>.floor", "<instance>.left",
// "<instance>.right", "<instance>.top" (those that exist, in this order).
//
// Reference: the paper's tank is 0.26 m x 0.26 m with an open top (Zhang et al. 2009, §3.1;
// METHOD §13.1): min [0, 0], max [0.26, 0.26], dl = 1 mm gives 798 floor, 780 + 780 side-wall
// particles, 782 of them of type wall.
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp {

class Tank : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "tank walls (floor, sides, top) as wall + dummy particle layers, cell-centred";
    }
    Tank(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    void generateTriangular(Scene& scene) const;
    /// InputError unless the line y = `line` (entry `key`) lies halfway between two rows.
    void checkRowLine(const TriangularLattice& lattice, double line, const std::string& key,
                      const char* what) const;
    Vector min_, max_;
    long wallLayers_, dummyLayers_;
    bool floor_ = false, left_ = false, right_ = false, top_ = false;
};

} // namespace fvp
