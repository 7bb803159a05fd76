// Cell-linked list: a uniform grid over the bounding box of a point cloud, with the particles
// sorted by cell (counting sort, linear in N). Bookkeeping only: physics never sees cells.
//
// Description
//   The grid starts at the lower corner xmin of the bounding box of the points and has square
//   cells of side h (the cell size). A point x lies in the cell with integer coordinates
//       c_k = min(floor((x_k - xmin_k) / h), n_k - 1),      n_k = max(1, ceil(extent_k / h)),
//   so a point exactly on a cell face belongs to the cell above the face, and the points on the
//   upper face of the box go to the last cell. Cells are numbered row-major with the x axis
//   fastest: cell = c_0 + n_0 (c_1 + n_1 c_2 ...).
//
//   Periodic axes (an optional PeriodicBox): along a periodic axis k the grid is the period
//   [box.min_k, box.max_k) itself, cut into n_k = max(1, floor(L_k / h)) cells of width
//   L_k / n_k >= h (so the cells tile the period exactly and a +/-1 cell stencil that wraps
//   around from cell n_k - 1 to cell 0 still covers the radius h). Every position must lie in
//   [box.min_k, box.max_k] on a periodic axis (wrap them first, PeriodicBox::wrap); other axes
//   use the bounding box as above.
//
//   After build(), the particles of every cell form one contiguous range of sortedIndices(),
//   ordered by original index; the whole array is the permutation that orders particles by cell
//   (sortedOrder(), newToOld for ParticleSet::reorder). Reordering the particles by cell
//   makes neighbour loops cache friendly (DESIGN "Performance principles").
//
// Usage
//   CellList cells;
//   cells.build(positions, cellSize); // cellSize >= the interaction radius
//   for (Label j : cells.particlesOf(cells.cellOf(i))) ...
//
//   Storage is reused across rebuilds: no allocation when neither N nor the number of cells
//   grows.
#pragma once

#include "libcore/neighbour/PeriodicBox.hpp"
#include "libcore/util/Types.hpp"

#include <array>
#include <span>
#include <vector>

namespace fvp {

class CellList {
public:
    /// Integer cell coordinates, one per axis.
    using CellCoords = std::array<Label, dim>;

    CellList() = default;

    /// Bin the points into cells of side `cellSize` (m, > 0 and finite). Throws fvp::Error if a
    /// position is not finite, or if the dense grid would have more than 4 N + 10^6 cells
    /// (particles spread over a domain far too large for the cell size).
    void build(std::span<const Vector> positions, double cellSize);
    /// The same with periodic axes: throws fvp::Error also if a position lies outside the box
    /// on a periodic axis.
    void build(std::span<const Vector> positions, double cellSize, const PeriodicBox& box);

    /// Number of particles binned by the last build().
    Label size() const { return static_cast<Label>(cellOfParticle_.size()); }

    /// Cell side h (m) asked for: every cell is at least this wide (exactly this on
    /// non-periodic axes, L_k / n_k >= h on periodic ones).
    double cellSize() const { return cellSize_; }

    /// Width of the cells along one axis (m).
    double cellWidth(int axis) const { return cellWidth_[static_cast<std::size_t>(axis)]; }

    /// The periodic box of the last build (no periodic axis unless one was given).
    const PeriodicBox& periodicBox() const { return box_; }

    /// Lower corner of the grid (the lower corner of the bounding box of the points), m.
    const Vector& origin() const { return origin_; }

    /// Number of cells along each axis (all zero for an empty set, >= 1 otherwise).
    const CellCoords& cellsPerAxis() const { return cellsPerAxis_; }

    /// Number of cells along one axis.
    Label cellsPerAxis(int axis) const { return cellsPerAxis_[static_cast<std::size_t>(axis)]; }

    /// Total number of cells (product of cellsPerAxis(); 0 for an empty set).
    Label numCells() const { return numCells_; }

    /// Cell of particle i.
    Label cellOf(Label i) const { return cellOfParticle_[static_cast<std::size_t>(i)]; }

    /// Cell index of every particle, in original particle order.
    std::span<const Label> cellOfParticles() const { return cellOfParticle_; }

    /// Cell containing the point x; points outside the grid are clamped to the nearest boundary
    /// cell (which keeps a +/-1 cell stencil search exact for radius <= cellSize). Requires a
    /// non-empty grid.
    Label cellOfPoint(const Vector& x) const { return cellIndex(coordsOfPoint(x)); }

    /// Integer coordinates of the cell containing x (clamped to the grid).
    CellCoords coordsOfPoint(const Vector& x) const;

    /// Continuous grid coordinate (x_k - xmin_k) / w_k of x along one axis (w_k the cell
    /// width); its floor, clamped to [0, cellsPerAxis(axis) - 1], is the cell coordinate.
    double gridCoordinate(const Vector& x, int axis) const {
        return (x[axis] - origin_[axis]) / cellWidth_[static_cast<std::size_t>(axis)];
    }

    /// Integer coordinates of a cell index.
    CellCoords cellCoords(Label cell) const {
        CellCoords c{};
        for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
            c[k] = cell % cellsPerAxis_[k];
            cell /= cellsPerAxis_[k];
        }
        return c;
    }

    /// Cell index of integer coordinates (each within [0, cellsPerAxis)).
    Label cellIndex(const CellCoords& coords) const {
        Label cell = coords[dim - 1];
        for (std::size_t k = dim - 1; k-- > 0;)
            cell = cell * cellsPerAxis_[k] + coords[k];
        return cell;
    }

    /// Particles of one cell, ascending original index (a range of sortedIndices()).
    std::span<const Label> particlesOf(Label cell) const {
        const auto c = static_cast<std::size_t>(cell);
        return std::span<const Label>(sorted_).subspan(
            static_cast<std::size_t>(cellStart_[c]),
            static_cast<std::size_t>(cellStart_[c + 1] - cellStart_[c]));
    }

    /// Particles of the cells first..last (inclusive, consecutive indices), contiguous in
    /// sortedIndices(): ordered by cell, then by original index.
    std::span<const Label> particlesOfCells(Label first, Label last) const {
        const auto b = static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(first)]);
        const auto e = static_cast<std::size_t>(cellStart_[static_cast<std::size_t>(last) + 1]);
        return std::span<const Label>(sorted_).subspan(b, e - b);
    }

    /// Offsets of the cells in sortedIndices(): cell c owns [cellStart[c], cellStart[c+1]).
    /// Size numCells() + 1.
    std::span<const Label> cellStart() const { return cellStart_; }

    /// All particle indices sorted by cell (row-major), then by original index.
    std::span<const Label> sortedIndices() const { return sorted_; }

    /// The permutation (newToOld) that orders the particles by cell, for ParticleSet::reorder:
    /// after reordering, new particle k is old particle sortedOrder()[k].
    std::vector<Label> sortedOrder() const { return sorted_; }

private:
    double cellSize_ = 1.0;               ///< m
    std::array<double, dim> cellWidth_{}; ///< m, per axis
    PeriodicBox box_;                     ///< copy of the last build's box
    Vector origin_ = Vector::Zero();      ///< m
    CellCoords cellsPerAxis_{};
    Label numCells_ = 0;

    std::vector<Label> cellOfParticle_; ///< owned; size N
    std::vector<Label> cellStart_;      ///< owned; size numCells + 1
    std::vector<Label> sorted_;         ///< owned; size N
};

} // namespace fvp
