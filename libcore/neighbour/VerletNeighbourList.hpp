// Exact neighbour lists for positions that change a little between builds: a Verlet list.
//
// Description
//   A particle method rebuilds its neighbour list N_i = { j != i : r_ij < r_e } several times
//   per step (MPS/FVP: after every PISO correction), while the particles move only a fraction of
//   dl in a step. This list keeps candidates: a NeighbourList of radius r_e + s (the skin s)
//   built from a cell search at reference positions x^ref. As long as every particle is within
//   s/2 of its reference position (minimum image on periodic axes),
//       |x_j - x_i| < r_e  implies  |x_j^ref - x_i^ref| < r_e + s,
//   so the exact list is found by filtering the candidates (NeighbourList::filter): the same
//   indices, distances and separations as a fresh cell search, bitwise. When a particle has
//   moved further, the candidates are rebuilt at the current positions.
//
//   The skin trades the cost of a rebuild (cell binning, a 3x3-cell search of area 9 r_e^2)
//   against that of a filter (a pass over pi (r_e + s)^2 candidates); s = 0 rebuilds every time
//   and makes the filter a copy. Results never depend on s.
//
// Usage
//   VerletNeighbourList list;
//   list.setSkin(0.5 * dl);
//   const NeighbourList& nl = list.update(x, re, box, active);   // after every position update
#pragma once

#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/neighbour/PeriodicBox.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fvp {

class VerletNeighbourList {
public:
    /// Skin s >= 0 (m) added to the radius for the candidates.
    void setSkin(double skin);
    double skin() const { return skin_; }

    /// The exact neighbour list of `positions` within `radius` (m), without the particles whose
    /// `active` byte is 0 (empty: all active), geometry stored as in `options`.
    const NeighbourList& update(std::span<const Vector> positions, double radius,
                                const PeriodicBox& box, std::span<const std::uint8_t> active,
                                const NeighbourList::Options& options = {});

    const NeighbourList& list() const { return list_; }

    /// Number of cell searches (candidate rebuilds) and of updates so far.
    long rebuilds() const { return rebuilds_; }
    long updates() const { return updates_; }

    /// Forget the candidates: the next update() makes a cell search.
    void invalidate() { valid_ = false; }

private:
    /// True when every particle is within skin/2 of its reference position, with a margin for
    /// the rounding of the distances.
    bool candidatesHold(std::span<const Vector> positions, double radius,
                        const PeriodicBox& box) const;

    double skin_ = 0.0; ///< m
    bool valid_ = false;
    double candidateRadius_ = 0.0; ///< m, radius + skin at the last rebuild
    PeriodicBox box_;
    long rebuilds_ = 0;
    long updates_ = 0;

    CellList cells_;
    NeighbourList candidates_;
    NeighbourList list_;
    std::vector<Vector> reference_; ///< positions of the last rebuild (m)
};

} // namespace fvp
