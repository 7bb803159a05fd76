#include "libfvp/solver/SparseAssembly.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"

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

void assembleSymmetric(const NeighbourList& nl, const UnknownMap& map, std::span<const double> k,
                       std::span<const double> diag, SparseMatrix& A) {
    FVP_ASSERT(k.size() == static_cast<std::size_t>(nl.totalPairs()));
    const int m = map.size();
    const auto offsets = nl.offsets();
    const auto indices = nl.indices();
    std::vector<int> counts(static_cast<std::size_t>(m) + 1, 0);
    const bool fvpParallel = useThreads(m);
    FVP_OMP_PARALLEL_FOR
    for (int r = 0; r < m; ++r) {
        const Label i = map.particle(r);
        int c = 1; // the diagonal
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q)
            c += (map.index(indices[at(q)]) >= 0 && k[at(q)] != 0.0) ? 1 : 0;
        counts[static_cast<std::size_t>(r) + 1] = c;
    }
    for (int r = 0; r < m; ++r)
        counts[static_cast<std::size_t>(r) + 1] += counts[static_cast<std::size_t>(r)];
    const int nnz = counts[static_cast<std::size_t>(m)];

    A.resize(m, m);
    A.resizeNonZeros(nnz);
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* value = A.valuePtr();
    for (int r = 0; r <= m; ++r)
        outer[r] = counts[static_cast<std::size_t>(r)];
    FVP_OMP_PARALLEL_FOR
    for (int r = 0; r < m; ++r) {
        const Label i = map.particle(r);
        int pos = outer[r];
        double diagonal = diag[at(i)];
        int diagPos = -1;
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q) {
            const double kij = k[at(q)];
            if (kij == 0.0)
                continue;
            diagonal += kij;
            const int col = map.index(indices[at(q)]);
            if (col < 0)
                continue;
            if (diagPos < 0 && col > r) {
                diagPos = pos;
                inner[pos++] = r;
            }
            inner[pos] = col;
            value[pos++] = -kij;
        }
        if (diagPos < 0) {
            diagPos = pos;
            inner[pos++] = r;
        }
        value[diagPos] = diagonal;
    }
}

} // namespace fvp
