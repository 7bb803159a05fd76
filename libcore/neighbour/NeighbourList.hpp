// Neighbour list in compressed sparse row (CSR) form, built from a CellList.
//
// Description
//   For every particle i the list holds N_i = { j != i : |x_j - x_i| < r_e } (METHOD §0), with
//   j ascending, in one array `indices`; particle i owns indices[offsets[i] .. offsets[i+1]).
//   The distance test is on the stored distance: j is a neighbour of i iff
//   r_ij = sqrt((x_j - x_i) . (x_j - x_i)) < radius in floating point (strictly less), so pairs
//   at exactly r_e are excluded, coincident points (r_ij = 0) are neighbours of each other, the
//   relation is symmetric and every stored r_ij is < radius.
//
//   Periodic axes (the CellList's PeriodicBox): x_j - x_i is the minimum image (each periodic
//   component shifted by a whole period into [-L/2, L/2]) everywhere above, so a particle near
//   one side of the box has its neighbours across the opposite side; the period must exceed
//   2 radius on every periodic axis (fvp::Error otherwise) so that image is unique.
//
//   Optionally the list stores, per pair, r_ij (m) and the vector r_ij = x_j - x_i (m), aligned
//   with `indices`, so physics kernels need not recompute them.
//
//   An optional activity mask (one byte per particle, nonzero = active) removes particles:
//   an inactive particle has no neighbours and is nobody's neighbour.
//
//   The build copies the positions into cell order (so that the candidates of a stencil row are
//   contiguous in memory), then makes two passes over the particles (count, then fill),
//   parallelised with OpenMP.
//   Each particle's entries depend only on that particle, so the arrays are bitwise identical for
//   any thread count. Storage is reused across rebuilds: no allocation unless N, the number of
//   pairs (pair storage grows with 1/8 slack) or maxNeighbours() x threads (scratch) grows.
//   Memory: 32 bytes per stored pair with distances and separations (8 without), plus
//   about 40 bytes per particle.
//
// Usage
//   CellList cells;             cells.build(x, re);
//   NeighbourList neighbours;   neighbours.build(cells, x, re);
//   for (Label j : neighbours.neighbours(i)) ...
//
//   The cell size must be >= the radius (cellSize == radius is the usual choice). The
//   candidate search is the +/-1 cell stencil, widened by one cell for the rare particles that
//   lie within rounding distance of a cell face, so the list is exact for any positions.
#pragma once

#include "libcore/neighbour/CellList.hpp"
#include "libcore/util/Types.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fvp {

class NeighbourList {
public:
    /// What build() stores besides the indices.
    struct Options {
        bool storeDistances = true;   ///< per-pair r_ij (m)
        bool storeSeparations = true; ///< per-pair vector r_ij = x_j - x_i (m)
    };

    NeighbourList() = default;

    /// Build the list for `positions` (the same points `cells` was built from) and `radius`
    /// (m, > 0, <= cells.cellSize()). `active` is empty (all active) or one byte per particle.
    void build(const CellList& cells, std::span<const Vector> positions, double radius,
               std::span<const std::uint8_t> active = {});
    void build(const CellList& cells, std::span<const Vector> positions, double radius,
               std::span<const std::uint8_t> active, const Options& options);

    /// The same list as build() would give for `positions`, `radius`, `active` and `options`,
    /// bitwise, found among the neighbours of `candidates`: a list (without mask) of a larger
    /// radius R at earlier positions, from which no particle has moved more than (R - radius)/2
    /// (minimum image on the periodic axes of `box`, the box the candidates were built in).
    /// The caller guarantees the displacement bound (VerletNeighbourList does); the cost is
    /// one pass over the candidates instead of a cell search.
    void filter(const NeighbourList& candidates, const PeriodicBox& box,
                std::span<const Vector> positions, double radius,
                std::span<const std::uint8_t> active, const Options& options);

    /// Number of particles of the last build.
    Label size() const { return static_cast<Label>(offsets_.size()) - 1; }

    /// Radius of the last build (m).
    double radius() const { return radius_; }

    /// Neighbours of particle i, ascending.
    std::span<const Label> neighbours(Label i) const { return range(indices_, i); }

    /// Number of neighbours of particle i.
    Label count(Label i) const {
        return offsets_[static_cast<std::size_t>(i) + 1] - offsets_[static_cast<std::size_t>(i)];
    }

    /// Distances r_ij (m) of particle i's neighbours, aligned with neighbours(i). Empty unless
    /// the build stored distances.
    std::span<const double> distances(Label i) const {
        return hasDistances_ ? range(distances_, i) : std::span<const double>{};
    }

    /// Vectors r_ij = x_j - x_i (m) of particle i's neighbours, aligned with neighbours(i).
    /// Empty unless the build stored separations.
    std::span<const Vector> separations(Label i) const {
        return hasSeparations_ ? range(separations_, i) : std::span<const Vector>{};
    }

    /// CSR offsets, size N + 1 (offsets[0] = 0, offsets[N] = totalPairs()).
    std::span<const Label> offsets() const { return offsets_; }

    /// CSR column indices, size totalPairs().
    std::span<const Label> indices() const {
        return std::span<const Label>(indices_).first(static_cast<std::size_t>(totalPairs()));
    }

    /// All r_ij, aligned with indices() (empty unless stored).
    std::span<const double> distances() const {
        return hasDistances_ ? std::span<const double>(distances_).first(indices().size())
                             : std::span<const double>{};
    }

    /// All vectors r_ij = x_j - x_i, aligned with indices() (empty unless stored).
    std::span<const Vector> separations() const {
        return hasSeparations_ ? std::span<const Vector>(separations_).first(indices().size())
                               : std::span<const Vector>{};
    }

    bool hasDistances() const { return hasDistances_; }
    bool hasSeparations() const { return hasSeparations_; }

    /// Largest neighbour count of any particle.
    Label maxNeighbours() const { return maxNeighbours_; }

    /// Number of stored (directed) pairs: every unordered pair {i, j} appears twice.
    Label totalPairs() const { return offsets_.back(); }

private:
    /// Make the pair arrays hold at least `total` entries.
    void reservePairs(std::size_t total);

    template <class T> std::span<const T> range(const std::vector<T>& data, Label i) const {
        const auto b = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i)]);
        const auto e = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i) + 1]);
        return std::span<const T>(data).subspan(b, e - b);
    }

    double radius_ = 0.0; ///< m
    Label maxNeighbours_ = 0;
    bool hasDistances_ = false;
    bool hasSeparations_ = false;

    // All owned. The pair arrays may be longer than totalPairs() (storage kept for reuse).
    std::vector<Label> offsets_{0}; ///< size N + 1
    std::vector<Label> indices_;
    std::vector<double> distances_;   ///< m
    std::vector<Vector> separations_; ///< m

    // Scratch, owned: positions and activity in cell order (contiguous candidate loads).
    std::vector<Vector> sortedPositions_; ///< m
    std::vector<std::uint8_t> sortedActive_;
    std::vector<Label> scratch_; ///< per-thread candidate buffers, maxNeighbours each
};

} // namespace fvp
