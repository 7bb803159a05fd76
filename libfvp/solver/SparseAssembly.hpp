// Assembly of the two symmetric systems of the FVP step from per-pair coefficients on a
// neighbour list: the pressure Poisson equation (METHOD §4.1) and the implicit viscous solve
// (METHOD §4.3). Both have the same shape,
//
//     A_ii = diag_i + sum_{j in N_i} k_ij ,    A_ij = -k_ij  (j unknown),
//
// where neighbours that are not unknowns (Dirichlet particles: free surface in the PPE,
// prescribed wall velocities in the viscous system) keep their k_ij on the diagonal and leave
// the matrix: their column is eliminated into the right-hand side by the caller, so A stays
// symmetric (k_ij = k_ji) and, with k_ij > 0, an M-matrix [lit: PolyMPS, OpenMPS].
//
// The matrix is written straight into compressed column storage (full storage, both
// triangles; a CompressedMatrix or Eigen's SparseMatrix): count pass, prefix sum, then a fill that
// leaves each row sorted by column (the diagonal summed in the neighbour list's ascending j
// order), so the result is bitwise the same for any thread count. On one thread the fill scatters
// the rows in ascending order into their transposes, which arrive sorted (k is symmetric): sorting
// each row after filling it took most of the assembly's time in band numbering. On several threads
// each row is filled and sorted on its own (parallel); both give the same matrix bitwise.
#pragma once

#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libfvp/linear/LinearSolver.hpp"

#include <span>
#include <vector>

namespace fvp {

/// A compact numbering of the unknowns among the particles.
class UnknownMap {
public:
    /// unknown[i] = 1 for the particles that are unknowns, numbered in particle order.
    void build(std::span<const std::uint8_t> unknown);
    /// The same, numbered in the order of `order` (every particle once; SpatialOrder).
    void build(std::span<const std::uint8_t> unknown, std::span<const Label> order);
    /// Compact index of particle i, or -1.
    int index(Label i) const { return index_[static_cast<std::size_t>(i)]; }
    /// Particle of compact index k.
    Label particle(int k) const { return particle_[static_cast<std::size_t>(k)]; }
    int size() const { return static_cast<int>(particle_.size()); }
    std::span<const int> indices() const { return index_; }
    /// The particle of each compact index, in order.
    std::span<const Label> particles() const { return particle_; }

private:
    std::vector<int> index_;
    std::vector<Label> particle_;
};

/// The particles in bands across their longest extent: sorted by the cell of side h along the
/// longest axis of their bounding box (slowest), then along the other axes, then by index.
/// Numbering the PPE unknowns so keeps each matrix row's neighbours near it (cache), and makes
/// the cut between two of iccg's contiguous blocks (`blocks`) one short line across the fluid
/// instead of the whole wall, which the particle order (fluid first, walls after) gives.
/// h is at least the given band width and large enough for at most 2 N + 1000 cells. A pure
/// function of the positions: the same for any thread count and after a restart.
class SpatialOrder {
public:
    /// The order of all particles (a permutation); `positions` must be finite.
    std::span<const Label> compute(std::span<const Vector> positions, double bandWidth);
    /// The order of the last compute().
    std::span<const Label> order() const { return order_; }

private:
    CellList cells_;
    std::vector<Vector> swapped_;
    std::vector<Label> order_;
};

/// How assembleSymmetric fills the rows (the same matrix, bitwise, for symmetric k).
enum class AssemblyMethod {
    Automatic, ///< Sort when the rows are filled by several threads, else Scatter
    Scatter,   ///< rows visited in ascending order, entry (r, c) written to row c: no sort, serial
    Sort       ///< each row filled from its own pairs and sorted: parallel (the reference)
};

/// A = diag + sum k_ij (see above) for the unknowns of `map`; `k` is aligned with
/// neighbours.indices() and symmetric (k_ij = k_ji bitwise; InternalError when the counts show
/// it is not), `diag` has one entry per particle. Each column comes out in ascending row order
/// for any numbering of the map. Into a CompressedMatrix (the FVP step's), with the caller's
/// scratch (m ints, capacity reused), nothing is allocated unless the matrix is larger than any
/// before; a SparseMatrix reallocates its column starts whenever the number of unknowns changes.
void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, SparseMatrix& A);
void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, SparseMatrix& A,
                       std::vector<int>& scratch,
                       AssemblyMethod method = AssemblyMethod::Automatic);
void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, CompressedMatrix& A,
                       std::vector<int>& scratch,
                       AssemblyMethod method = AssemblyMethod::Automatic);

} // namespace fvp
