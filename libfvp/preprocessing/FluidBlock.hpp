// fluidBlock: a rectangle of fluid particles on the cell-centred lattice of spacing dl
// (METHOD §0, §5.3): every particle owns one dl x dl cell, the box is tiled by whole cells.
// Optionally the top is a free-surface elevation profile instead of the line y = max.y (the
// initial shape of a standing or progressive wave).
//
// YAML (system/particleGenDict.yaml):
//     spacing: 0.001                 # m, dl (top level; required when particles are made)
//     generators:
//       water:
//         type: fluidBlock
//         fluidBlock:
//           min: [0, 0]              # m, lower left corner of the box
//           max: [0.06, 0.12]        # m, upper right corner (max.y: the mean surface level)
//           velocity: [0, 0]         # m/s, initial velocity of every particle
//           surface:                 # optional: the top follows an elevation profile
//             amplitude: 0.005       # A, m (0 <= A < (max.y - min.y)/2)
//             wavelength: 0.52       # lambda, m (> 0)
//             phase: 0               # phi, rad (default 0)
//
// Particles (type fluid, no group, bodyId -1), for i = 0..nx-1, j = 0, 1, ... (j outer):
//     x_ij = min + ((i + 1/2) dl, (j + 1/2) dl),   n_x = (max.x - min.x) / dl,
// every cell of the columns i whose centre lies strictly below the top
//     without surface:  y_top = max.y                          (n_y = (max.y - min.y) / dl rows)
//     with surface:     y_top(x) = max.y + A cos(2 pi (x - min.x) / lambda + phi)
// evaluated at the cell centre x = x_i. The cells stay on the lattice of the box: with a
// surface, columns reach up to max.y + A (crests) or stop above max.y - A (troughs), i.e. the
// profile is represented to within dl/2 and the volume to O(dl) per column. A = 0 gives the
// plain box. n_a = (max_a - min_a) / dl must be a whole number within 1e-6 and at least 1
// (InputError at `max` otherwise, saying along which axis and by how much); an amplitude of
// half the depth or more, or a wavelength <= 0, is an InputError at the entry. With the tank
// of the same min/max the box's edges are the physical walls (the tank's wall layer lies dl/2
// outside them).
//
// With `lattice: triangular` (particleGenDict, top level; 2D) the particles are instead the nodes
// of the triangular lattice of area dl^2 per node (libcore/preprocessing/Scene.hpp,
// TriangularLattice, anchored at `latticeOrigin`) strictly inside the box and below the top:
// min.x < x < max.x, min.y < y < y_top(x); the box need not be whole cells (its volume is N dl^2
// to O(dl) per edge). Rows from the lowest, x ascending.
//
// Example: the first sloshing mode of a tank of length L = max.x - min.x has lambda = 2 L,
// phase 0: a crest at the left wall, a trough at the right one (tutorials/fvp/standingWave).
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
        return "fluid particles filling a box on the cell-centred lattice of the spacing, "
               "optionally below a cosine free-surface profile";
    }
    FluidBlock(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

    /// y_top(x) = max.y + A cos(2 pi (x - min.x) / lambda + phi) (max.y without surface).
    double surfaceElevation(double x) const;

private:
    void generateTriangular(Scene& scene) const;
    Vector min_, max_, velocity_;
    bool hasSurface_ = false;
    double amplitude_ = 0.0;  ///< A, m
    double wavelength_ = 0.0; ///< lambda, m
    double phase_ = 0.0;      ///< phi, rad
};

} // namespace fvp
