// Shared pieces of the allocation tests' cases.
#pragma once

#include "libcore/particles/ParticleSet.hpp"
#include "libdem/bodies/Bodies.hpp"

#include <cstdint>
#include <vector>

namespace fvp::test {

/// Ten discs of about 1 cm in four staggered rows (3, 2, 3, 2) against the left wall of a
/// 4 cm wide box, diameters a hair apart so that contacts form and break: the small DEM
/// collapse of the allocation tests.
inline ParticleSet staggeredDiscPile() {
    ParticleSet bodies;
    dem::BodyFields f = dem::BodyFields::add(bodies);
    std::vector<Vector> xs;
    for (int row = 0; row < 4; ++row)
        for (int k = 0; k < (row % 2 ? 2 : 3); ++k)
            xs.emplace_back(0.005 + 0.01 * k + (row % 2 ? 0.005 : 0.0),
                            0.005 + 0.00866 * row + 1e-5 * row);
    bodies.resize(static_cast<Label>(xs.size()));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        f.position[i] = xs[i];
        f.diameter[i] = 0.01 - 1e-6 * static_cast<double>(i % 3);
        f.bodyId[i] = static_cast<std::int64_t>(i);
    }
    return bodies;
}

} // namespace fvp::test
