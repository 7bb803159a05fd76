// Pairs of points closer than a distance, for the geometry checks (checkCase: overlapping
// particles and bodies). A hashed cell grid of that cell size: linear in the number of points,
// wherever they are spread.
#pragma once

#include "libcore/util/Types.hpp"

#include <cstddef>
#include <functional>
#include <span>

namespace fvp {

/// Call `f(i, j, d)` for every pair i < j whose distance d is below `distance` (i ascending).
/// Stops early when `f` returns false. Nothing happens for distance <= 0.
void forEachClosePair(std::span<const Vector> points, double distance,
                      const std::function<bool(std::size_t, std::size_t, double)>& f);

} // namespace fvp
