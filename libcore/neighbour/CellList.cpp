#include "libcore/neighbour/CellList.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

namespace fvp {

namespace {

std::string formatPoint(const Vector& x) {
    std::string s = "(";
    for (int k = 0; k < dim; ++k)
        s += fmt::format("{}{:.9g}", k == 0 ? "" : ", ", x[k]);
    return s + ")";
}

} // namespace

CellList::CellCoords CellList::coordsOfPoint(const Vector& x) const {
    CellCoords c{};
    for (int k = 0; k < dim; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        const Label n = cellsPerAxis_[ku];
        const double t = gridCoordinate(x, k);
        if (!(t > 0.0)) // below the grid, or NaN
            c[ku] = 0;
        else if (t >= static_cast<double>(n))
            c[ku] = n - 1; // on the upper face of the box, or above the grid
        else
            c[ku] = std::min(static_cast<Label>(t), n - 1); // t > 0: truncation is floor
    }
    return c;
}

void CellList::build(std::span<const Vector> positions, double cellSize) {
    build(positions, cellSize, PeriodicBox{});
}

void CellList::build(std::span<const Vector> positions, double cellSize, const PeriodicBox& box) {
    FVP_CHECK(std::isfinite(cellSize) && cellSize > 0.0,
              Error(fmt::format("cell list: the cell size {} m is not a positive finite length",
                                cellSize),
                    "CellList::build",
                    "pass a cell size at least as large as the interaction radius, e.g. r_e"));

    const std::size_t n = positions.size();
    cellSize_ = cellSize;
    box_ = box;
    cellWidth_.fill(cellSize);
    cellOfParticle_.resize(n);
    sorted_.resize(n);

    if (n == 0) {
        origin_ = Vector::Zero();
        cellsPerAxis_ = {};
        numCells_ = 0;
        cellStart_.assign(1, 0);
        return;
    }

    // 1. Bounding box (exact min/max, so independent of the evaluation order).
    Vector lo = positions[0];
    Vector hi = positions[0];
    for (std::size_t i = 0; i < n; ++i) {
        const Vector& x = positions[i];
        for (int k = 0; k < dim; ++k) {
            if (!std::isfinite(x[k])) [[unlikely]]
                throw Error(fmt::format("cell list: particle {} has the non-finite position {}", i,
                                        formatPoint(x)),
                            "CellList::build",
                            "the run has probably diverged: reduce the time step or check the "
                            "initial state for NaN");
            lo[k] = std::min(lo[k], x[k]);
            hi[k] = std::max(hi[k], x[k]);
        }
        if (box.any() && !box.holds(x)) [[unlikely]]
            throw Error(fmt::format("cell list: particle {} at {} lies outside the periodic box "
                                    "{} to {}",
                                    i, formatPoint(x), formatPoint(box.min()),
                                    formatPoint(box.max())),
                        "CellList::build",
                        "wrap positions into the box on periodic axes (PeriodicBox::wrap) "
                        "before building the cell list");
    }
    // Periodic axes: the grid is the period itself, whole cells of width L / n >= h.
    std::array<bool, dim> periodicAxis{};
    for (int k = 0; k < dim; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        if (!box.periodic(k))
            continue;
        periodicAxis[ku] = true;
        lo[k] = box.min()[k];
        hi[k] = box.max()[k];
    }

    // 2. Grid dimensions, checked in floating point before anything can overflow.
    const double maxCells = 4.0 * static_cast<double>(n) + 1.0e6;
    double totalCells = 1.0;
    std::array<double, dim> perAxis{};
    for (int k = 0; k < dim; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        const double extent = hi[k] - lo[k];
        const double cells = periodicAxis[ku] ? std::max(1.0, std::floor(extent / cellSize))
                                              : std::max(1.0, std::ceil(extent / cellSize));
        perAxis[ku] = cells;
        totalCells *= cells;
    }
    if (!(totalCells <= maxCells)) {
        throw Error(fmt::format("cell list: {} particles span the box {} to {}, which needs "
                                "{:.3g} cells of size {:.6g} m (at most {:.3g} allowed)",
                                n, formatPoint(lo), formatPoint(hi), totalCells, cellSize,
                                maxCells),
                    "CellList::build",
                    "particles spread over a domain too large for the cell size: check for "
                    "particles that escaped the domain (a missing wall, a diverged step) or "
                    "remove them before building neighbour lists");
    }
    origin_ = lo;
    numCells_ = 1;
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
        cellsPerAxis_[k] = static_cast<Label>(perAxis[k]);
        numCells_ *= cellsPerAxis_[k];
        if (periodicAxis[k])
            cellWidth_[k] = (hi[static_cast<int>(k)] - lo[static_cast<int>(k)]) / perAxis[k];
    }

    // 3. Cell of every particle (independent per particle).
    const auto nl = static_cast<Label>(n);
    parallelFor(nl, useThreads(nl), [&](Label i) {
        cellOfParticle_[static_cast<std::size_t>(i)] =
            cellIndex(coordsOfPoint(positions[static_cast<std::size_t>(i)]));
    });

    // 4. Counting sort by cell; the scatter walks particles in index order, so each cell's
    //    range is ascending. cellStart_[c] is used as the write cursor of cell c and shifted
    //    back afterwards.
    const auto nc = static_cast<std::size_t>(numCells_);
    assignWithSlack(cellStart_, nc + 1, Label{0});
    for (std::size_t i = 0; i < n; ++i)
        ++cellStart_[static_cast<std::size_t>(cellOfParticle_[i]) + 1];
    for (std::size_t c = 0; c < nc; ++c)
        cellStart_[c + 1] += cellStart_[c];
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = static_cast<std::size_t>(cellOfParticle_[i]);
        sorted_[static_cast<std::size_t>(cellStart_[c]++)] = static_cast<Label>(i);
    }
    for (std::size_t c = nc; c > 0; --c)
        cellStart_[c] = cellStart_[c - 1];
    cellStart_[0] = 0;
}

} // namespace fvp
