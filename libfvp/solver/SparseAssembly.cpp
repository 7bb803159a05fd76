#include "libfvp/solver/SparseAssembly.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp {

namespace {
inline std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}
} // namespace

void UnknownMap::build(std::span<const std::uint8_t> unknown) {
    index_.assign(unknown.size(), -1);
    particle_.clear();
    for (std::size_t i = 0; i < unknown.size(); ++i)
        if (unknown[i]) {
            index_[i] = static_cast<int>(particle_.size());
            particle_.push_back(static_cast<Label>(i));
        }
}

void UnknownMap::build(std::span<const std::uint8_t> unknown, std::span<const Label> order) {
    FVP_ASSERT(order.size() == unknown.size());
    index_.assign(unknown.size(), -1);
    particle_.clear();
    for (const Label i : order)
        if (unknown[at(i)]) {
            index_[at(i)] = static_cast<int>(particle_.size());
            particle_.push_back(i);
        }
}

std::span<const Label> SpatialOrder::compute(std::span<const Vector> positions, double bandWidth) {
    const std::size_t n = positions.size();
    order_.resize(n);
    if (n == 0)
        return order_;
    Vector lo = positions[0], hi = positions[0];
    for (const Vector& x : positions) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    const Vector extent = hi - lo;
    int longest = 0;
    for (int k = 1; k < dim; ++k)
        if (extent[k] > extent[longest])
            longest = k;
    // CellList numbers cells with the last axis slowest: the longest axis goes there.
    swapped_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        swapped_[i] = positions[i];
        std::swap(swapped_[i][longest], swapped_[i][dim - 1]);
    }
    double volume = 1.0;
    for (int k = 0; k < dim; ++k)
        volume *= extent[k] + bandWidth;
    const double h =
        std::max(bandWidth, std::pow(volume / (2.0 * static_cast<double>(n) + 1000.0), 1.0 / dim));
    cells_.build(swapped_, h);
    const auto sorted = cells_.sortedIndices();
    std::copy(sorted.begin(), sorted.end(), order_.begin());
    return order_;
}

namespace {

/// Walk the pairs of matrix row r: emit(col, k_ij) for every unknown neighbour with k_ij != 0;
/// returns the diagonal diag_i + sum k_ij (Dirichlet neighbours included), summed in the
/// neighbour list's ascending j order.
template <class Emit>
double walkRow(const NeighbourList& nl, const UnknownMap& map, std::span<const double> k,
               std::span<const double> diag, int r, const Emit& emit) {
    const Label i = map.particle(r);
    const auto offsets = nl.offsets();
    const auto indices = nl.indices();
    double diagonal = diag[at(i)];
    for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q) {
        const double kij = k[at(q)];
        if (kij == 0.0)
            continue;
        diagonal += kij;
        const int col = map.index(indices[at(q)]);
        if (col >= 0)
            emit(col, kij);
    }
    return diagonal;
}

/// Row by row, each row sorted by column after its fill: correct for any k, parallel.
template <class Matrix>
void fillRowsAndSort(const NeighbourList& nl, const UnknownMap& map, std::span<const double> k,
                     std::span<const double> diag, Matrix& A, bool parallel) {
    const int m = map.size();
    const int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* value = A.valuePtr();
    parallelFor(m, parallel, [&](int r) {
        const int first = outer[r];
        int pos = first;
        const double diagonal = walkRow(nl, map, k, diag, r, [&](int col, double kij) {
            inner[pos] = col;
            value[pos++] = -kij;
        });
        inner[pos] = r;
        value[pos++] = diagonal;
        // Insertion sort by row index: a row has a few dozen entries, already ascending in the
        // particle order (only the diagonal moves), nearly so in bands.
        for (int a = first + 1; a < pos; ++a) {
            const int c = inner[a];
            const double v = value[a];
            int b = a;
            for (; b > first && inner[b - 1] > c; --b) {
                inner[b] = inner[b - 1];
                value[b] = value[b - 1];
            }
            inner[b] = c;
            value[b] = v;
        }
    });
}

/// The same matrix without sorting, for symmetric k (k_ij = k_ji bitwise, as the PPE and
/// viscous coefficients are): the rows are visited in ascending order and each entry (r, c) is
/// written into row c as (c, r), so every row receives its columns in ascending order and its
/// diagonal on its own turn. Serial. Throws InternalError when the counts show that k is not
/// symmetric (a row would overflow or stay short).
template <class Matrix>
void scatterSymmetric(const NeighbourList& nl, const UnknownMap& map, std::span<const double> k,
                      std::span<const double> diag, Matrix& A, std::vector<int>& cursor) {
    const int m = map.size();
    const int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* value = A.valuePtr();
    assignWithSlack(cursor, outer, outer + m);
    const auto asymmetric = [](int row) {
        return InternalError(fmt::format("assembleSymmetric: the pair coefficients of matrix row "
                                         "{} are not symmetric (k_ij != k_ji)",
                                         row));
    };
    for (int r = 0; r < m; ++r) {
        const double diagonal = walkRow(nl, map, k, diag, r, [&](int col, double kij) {
            int& next = cursor[static_cast<std::size_t>(col)];
            if (next >= outer[col + 1])
                throw asymmetric(col);
            inner[next] = r;
            value[next++] = -kij;
        });
        int& own = cursor[static_cast<std::size_t>(r)];
        if (own >= outer[r + 1])
            throw asymmetric(r);
        inner[own] = r;
        value[own++] = diagonal;
    }
    for (int r = 0; r < m; ++r)
        if (cursor[static_cast<std::size_t>(r)] != outer[r + 1])
            throw asymmetric(r);
}

/// assembleSymmetric into a SparseMatrix or a CompressedMatrix (the same calls on both).
template <class Matrix>
void assemble(const NeighbourList& nl, const UnknownMap& map, std::span<const double> k,
              std::span<const double> diag, Matrix& A, std::vector<int>& scratch,
              AssemblyMethod method) {
    FVP_ASSERT(k.size() == static_cast<std::size_t>(nl.totalPairs()));
    const int m = map.size();
    const auto offsets = nl.offsets();
    const auto indices = nl.indices();
    // The entries per column are counted into the column starts themselves (no work array).
    A.resize(m, m);
    int* outer = A.outerIndexPtr();
    const bool fvpParallel = useThreads(m);
    parallelFor(m, fvpParallel, [&](int r) {
        const Label i = map.particle(r);
        int c = 1; // the diagonal
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q)
            c += (map.index(indices[at(q)]) >= 0 && k[at(q)] != 0.0) ? 1 : 0;
        outer[r + 1] = c;
    });
    for (int r = 0; r < m; ++r)
        outer[r + 1] += outer[r];
    A.resizeNonZeros(outer[m]);
    if (method == AssemblyMethod::Automatic)
        method = enterParallelRegion(fvpParallel) ? AssemblyMethod::Sort : AssemblyMethod::Scatter;
    if (method == AssemblyMethod::Scatter)
        scatterSymmetric(nl, map, k, diag, A, scratch);
    else
        fillRowsAndSort(nl, map, k, diag, A, fvpParallel);
}

} // namespace

void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, SparseMatrix& A) {
    std::vector<int> scratch;
    assemble(neighbours, map, k, diag, A, scratch, AssemblyMethod::Automatic);
}

void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, SparseMatrix& A,
                       std::vector<int>& scratch, AssemblyMethod method) {
    assemble(neighbours, map, k, diag, A, scratch, method);
}

void assembleSymmetric(const NeighbourList& neighbours, const UnknownMap& map,
                       std::span<const double> k, std::span<const double> diag, CompressedMatrix& A,
                       std::vector<int>& scratch, AssemblyMethod method) {
    assemble(neighbours, map, k, diag, A, scratch, method);
}

} // namespace fvp
