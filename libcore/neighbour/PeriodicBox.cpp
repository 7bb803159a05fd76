#include "libcore/neighbour/PeriodicBox.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

namespace fvp {

PeriodicBox::PeriodicBox(const Vector& min, const Vector& max,
                         const std::array<bool, dim>& periodic)
    : min_(min), max_(max), periodic_(periodic) {
    for (int k = 0; k < dim; ++k) {
        if (!periodic_[static_cast<std::size_t>(k)])
            continue;
        any_ = true;
        FVP_CHECK(std::isfinite(min[k]) && std::isfinite(max[k]) && min[k] < max[k],
                  InternalError(fmt::format("periodic box: axis {} runs from {} to {} m, not a "
                                            "positive finite period",
                                            k, min[k], max[k]),
                                "PeriodicBox", "give min < max on every periodic axis"));
    }
}

bool PeriodicBox::holds(const Vector& x) const {
    for (int k = 0; k < dim; ++k)
        if (periodic_[static_cast<std::size_t>(k)] && !(x[k] >= min_[k] && x[k] <= max_[k]))
            return false;
    return true;
}

double PeriodicBox::wrapCoordinate(double x, int k) const {
    const double lo = min_[k];
    const double hi = max_[k];
    if (x >= lo && x < hi)
        return x;
    if (!std::isfinite(x))
        return x; // left for the caller's finiteness check
    const double L = hi - lo;
    double t = x - lo;
    t -= L * std::floor(t / L); // in [0, L] up to rounding
    double y = lo + t;
    // Rounding can land exactly on (or a hair beyond) either face: both are the point lo.
    if (!(y >= lo && y < hi))
        y = lo;
    return y;
}

} // namespace fvp
