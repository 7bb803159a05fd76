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
// The matrix is written straight into Eigen's compressed column storage (full storage, both
// triangles): count pass, prefix sum, fill pass, each row in the neighbour list's ascending j
// order, so the result is bitwise the same for any thread count.
#pragma once

#include "libcore/neighbour/NeighbourList.hpp"
#include "libfvp/linear/LinearSolver.hpp"

#include <span>
#include <vector>

namespace fvp {

/// A compact numbering of the unknowns among the particles.
class UnknownMap {
public:
    /// unknown[i] = 1 for the particles that are unknowns.
    void build(std::span<const std::uint8_t> unknown);
    /// Compact index of particle i, or -1.
    int index(Label i) const { return index_[static_cast<std::size_t>(i)]; }
    /// Particle of compact index k.
    Label particle(int k) const { return particle_[static_cast<std::size_t>(k)]; }
    int size() const { return static_cast<int>(particle_.size()); }
    std::span<const int> indices() const { return index_; }

private:
    std::vector<int> index_;
    std::vector<Label> particle_;
};

/// A = diag + sum k_ij (see above) for the unknowns of `map`; `k` is aligned with
/// neighbours.indices(), `diag` has one entry per particle.
void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, SparseMatrix& A);

} // namespace fvp
