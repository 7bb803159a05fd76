// What the FVP discretisation needs to know about the spatial dimension, in one place
// (DESIGN "Dimension"): the control-volume constants V, R, S and the perfect lattice that the
// lattice reference values (n0, lambda, kappa_L) are summed over.
//
// Description (METHOD §1, [Z09] eq. 3; 3D: METHOD §11.1)
//   Every particle owns a ball of the volume of one lattice cell:
//       2D:  V = dl^2,  pi R^2 = V      ->  R = dl / sqrt(pi)          = 0.564190 dl,
//                       S = 2 pi R       = 3.544908 dl
//       3D:  V = dl^3,  (4/3) pi R^3 = V ->  R = (3 / (4 pi))^(1/3) dl = 0.620350 dl,
//                       S = 4 pi R^2     = 4.835976 dl^2
//   S R / V = d for any d-ball; it is what makes the FVP gradient exact on a lattice (§3.1).
//
//   The perfect lattice is the set of nodes k dl, k in Z^d, |k_a| <= h for every axis a, without
//   the centre node; METHOD uses h = 6 (enough for every r_e <= 7 dl).
//
// Adding 3D: the constants below already cover d = 3; perfectLattice() follows fvp::dim.
#pragma once

#include "libcore/util/Types.hpp"

#include <vector>

namespace fvp {

/// The FVP control volume of one particle (METHOD §1).
struct ControlVolume {
    int dimension = dim;  ///< d (2 or 3)
    double spacing = 0.0; ///< initial particle spacing dl, m
    double volume = 0.0;  ///< V = dl^d, m^d
    double radius = 0.0;  ///< R (V = volume of the d-ball of radius R), m
    double surface = 0.0; ///< S (surface of that ball), m^(d-1)
};

/// Control volume of a particle of spacing `dl` (m, > 0) in `d` dimensions (2 or 3). Throws
/// fvp::Error for any other d or a non-positive spacing.
ControlVolume controlVolume(int d, double dl);

/// Control volume in the dimension of this build (fvp::dim).
inline ControlVolume controlVolume(double dl) {
    return controlVolume(dim, dl);
}

/// Half-width h of the perfect lattice that contains every node closer than reOverDl * dl:
/// max(6, ceil(reOverDl)), so that METHOD's |k| <= 6 is used for every r_e it tabulates.
int latticeHalfWidth(double reOverDl);

/// The nodes k dl of the perfect lattice in fvp::dim dimensions with |k_a| <= halfWidth on
/// every axis, without the centre node, as offsets (m) from the centre. Order: lexicographic in
/// k with the last axis fastest (fixed, so that sums over it are reproducible).
std::vector<Vector> perfectLattice(double dl, int halfWidth);

/// The nodes of the triangular lattice with the same area per node as the square lattice of
/// spacing dl (nearest neighbours a = dl (4/3)^(1/4), rows a sqrt(3)/2 apart along y, odd rows
/// shifted by a/2 along x), rows |j| <= halfWidth + 2 and |i| <= halfWidth + 2 nodes along
/// each row, without the centre node. 2D only. Order: row by row from the lowest, x ascending.
std::vector<Vector> triangularLattice(double dl, int halfWidth);

} // namespace fvp
