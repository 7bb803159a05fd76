#include "libcore/neighbour/VerletNeighbourList.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvp {

namespace {

bool sameBox(const PeriodicBox& a, const PeriodicBox& b) {
    return a.periodicAxes() == b.periodicAxes() && a.min() == b.min() && a.max() == b.max();
}

/// The skin that the box allows: candidates of radius r + s need periods longer than 2 (r + s);
/// a box too short for the skin gets none (a cell search at every update).
double usableSkin(double skin, double radius, const PeriodicBox& box) {
    for (int k = 0; k < dim; ++k)
        if (box.periodic(k) && box.length(k) <= 2.0 * (radius + skin))
            return 0.0;
    return skin;
}

} // namespace

void VerletNeighbourList::setSkin(double skin) {
    FVP_CHECK(std::isfinite(skin) && skin >= 0.0,
              InternalError(fmt::format("neighbour list: the skin {} m is not a length >= 0", skin),
                            "VerletNeighbourList::setSkin", "pass a skin >= 0 (m)"));
    if (skin != skin_)
        valid_ = false;
    skin_ = skin;
}

bool VerletNeighbourList::candidatesHold(std::span<const Vector> positions, double radius,
                                         const PeriodicBox& box) const {
    if (!valid_ || positions.size() != reference_.size() || !sameBox(box, box_) ||
        candidateRadius_ != radius + usableSkin(skin_, radius, box))
        return false;
    double maxMove2 = 0.0;
    double maxCoordinate = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Vector d = box.minimumImage(positions[i] - reference_[i]);
        maxMove2 = std::max(maxMove2, d.squaredNorm());
        maxCoordinate = std::max(maxCoordinate, positions[i].cwiseAbs().maxCoeff());
    }
    if (!std::isfinite(maxMove2))
        return false;
    // Exact arithmetic needs 2 max|d| < s; the distances of both predicates carry rounding
    // errors of a few ulps of the coordinates, so keep well clear of the bound.
    const double margin = 1e3 * std::numeric_limits<double>::epsilon() * (maxCoordinate + radius);
    const double skin = candidateRadius_ - radius;
    return 2.0 * std::sqrt(maxMove2) < skin - margin;
}

const NeighbourList& VerletNeighbourList::update(std::span<const Vector> positions, double radius,
                                                 const PeriodicBox& box,
                                                 std::span<const std::uint8_t> active,
                                                 const NeighbourList::Options& options) {
    ++updates_;
    const double skin = usableSkin(skin_, radius, box);
    if (skin == 0.0) {
        // No candidates to reuse: the cell search of the list itself.
        cells_.build(positions, radius, box);
        list_.build(cells_, positions, radius, active, options);
        ++rebuilds_;
        valid_ = false;
        return list_;
    }
    if (!candidatesHold(positions, radius, box)) {
        cells_.build(positions, radius + skin, box);
        candidates_.build(cells_, positions, radius + skin, {},
                          NeighbourList::Options{false, false});
        reference_.assign(positions.begin(), positions.end());
        candidateRadius_ = radius + skin;
        box_ = box;
        valid_ = true;
        ++rebuilds_;
    }
    list_.filter(candidates_, box, positions, radius, active, options);
    return list_;
}

} // namespace fvp
