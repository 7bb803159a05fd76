// BodyGrid: the cell grid on the bodies used to find contact candidates (METHOD §10.1: "a cell
// list of size D"). Bookkeeping only; the physics never sees it.
//
// Cells are squares of side h >= the largest interaction reach (largest diameter + skin), so
// candidates of a body lie in its own and the 8 neighbouring cells. Large sets are binned by
// libcore's CellList (parallel counting sort); small sets by the same counting sort done
// serially here, because CellList always opens an OpenMP parallel region, whose fork/join
// costs more than binning a few hundred discs (and can take milliseconds on a loaded machine).
// Both give every cell's bodies in ascending index, so the candidate lists are identical. The
// grid never throws for sparse sets: when the bounding box would need more than 4N + 10^6
// cells, h is enlarged (correct, only slower). The arrays keep their capacity between builds.
#pragma once

#include "libcore/neighbour/CellList.hpp"

#include <array>
#include <span>
#include <vector>

namespace fvp::dem {

class BodyGrid {
public:
    /// Bin the centres; `minCellSize` (m) is the interaction reach, `parallel` selects CellList.
    void build(std::span<const Vector> centres, double minCellSize, bool parallel);

    Label cellsX() const { return n_[0]; }
    Label cellsY() const { return n_[1]; }
    /// Integer cell coordinates of a point (clamped to the grid).
    std::array<Label, 2> coords(const Vector& x) const;
    /// Bodies of cell (cx, cy) in ascending index.
    std::span<const Label> bodies(Label cx, Label cy) const;

private:
    bool useCellList_ = false;
    CellList cells_;
    Vector origin_ = Vector::Zero();
    double h_ = 1.0;
    std::array<Label, 2> n_{0, 0};
    std::vector<Label> start_, sorted_, cellOf_;
    std::vector<Label> fill_; ///< write cursor per cell (kept: no allocation per build)
};

} // namespace fvp::dem
