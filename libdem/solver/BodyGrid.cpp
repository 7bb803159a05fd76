#include "libdem/solver/BodyGrid.hpp"

#include "libcore/util/WorkArrays.hpp"

#include <algorithm>
#include <cmath>

namespace fvp::dem {

void BodyGrid::build(std::span<const Vector> x, double minCellSize, bool parallel) {
    const std::size_t n = x.size();
    n_ = {0, 0};
    if (n == 0)
        return;
    Vector lo = x[0], hi = x[0];
    for (const Vector& p : x) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    // Keep the dense grid bounded (CellList refuses more than 4 N + 10^6 cells).
    const double limit = 4.0 * static_cast<double>(n) + 1e6;
    const Vector ext = hi - lo;
    h_ = std::max({minCellSize, std::sqrt(ext.x() * ext.y() / (0.25 * limit)),
                   std::max(ext.x(), ext.y()) / (0.25 * limit)});
    useCellList_ = parallel;
    if (useCellList_) {
        cells_.build(x, h_);
        n_ = {cells_.cellsPerAxis(0), cells_.cellsPerAxis(1)};
        return;
    }
    origin_ = lo;
    for (int k = 0; k < 2; ++k)
        n_[static_cast<std::size_t>(k)] =
            std::max<Label>(1, static_cast<Label>(std::ceil(ext[k] / h_)));
    const auto cells = static_cast<std::size_t>(n_[0] * n_[1]);
    assignWithSlack(start_, cells + 1, Label{0});
    cellOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = coords(x[i]);
        cellOf_[i] = c[0] + n_[0] * c[1];
        ++start_[static_cast<std::size_t>(cellOf_[i]) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
        start_[c + 1] += start_[c];
    sorted_.resize(n);
    assignWithSlack(fill_, start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) // ascending i: each cell stays sorted
        sorted_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(cellOf_[i])]++)] =
            static_cast<Label>(i);
}

std::array<Label, 2> BodyGrid::coords(const Vector& x) const {
    if (useCellList_) {
        const auto c = cells_.coordsOfPoint(x);
        return {c[0], c[1]};
    }
    std::array<Label, 2> c{};
    for (std::size_t k = 0; k < 2; ++k) {
        const double t = (x[static_cast<int>(k)] - origin_[static_cast<int>(k)]) / h_;
        c[k] = !(t > 0.0) ? 0 : std::min(static_cast<Label>(t), n_[k] - 1);
    }
    return c;
}

std::span<const Label> BodyGrid::bodies(Label cx, Label cy) const {
    if (useCellList_)
        return cells_.particlesOf(cells_.cellIndex({cx, cy}));
    const auto c = static_cast<std::size_t>(cx + n_[0] * cy);
    return std::span<const Label>(sorted_).subspan(
        static_cast<std::size_t>(start_[c]), static_cast<std::size_t>(start_[c + 1] - start_[c]));
}

} // namespace fvp::dem
