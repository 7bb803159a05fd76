// A DEM wall: a line segment with a prescribed motion and (optionally) its own contact law
// (METHOD §10.1, §10.6). Walls have infinite mass and do not rotate.
//
// Usage (constant/demProperties.yaml): one named entry per wall in `walls:`, its motion chosen
// by `type:` (family prescribedMotion, libcore/motion/PrescribedMotion.hpp), beside it the
// segment and optionally a `contact:` block of the same shape as the bodies' (ContactLaw.hpp);
// without it the wall takes the bodies' law.
//     walls:
//       left:  { type: fixed, start: [0, 0], end: [0, 0.26] }
//       plate:
//         type: removeAt
//         start: [0.06, 0]
//         end: [0.06, 0.26]
//         removeAt: { time: 0 }
//         contact: { tangential: none }
#pragma once

#include "libcore/motion/PrescribedMotion.hpp"
#include "libdem/contact/ContactLaw.hpp"

#include <algorithm>
#include <memory>
#include <string>

namespace fvp::dem {

/// Closest point to p on the segment [a, b] (its ends included; a == b is a point).
inline Vector closestPointOnSegment(const Vector& a, const Vector& b, const Vector& p) {
    const Vector ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return a + s * ab;
}

struct Wall {
    /// Entries beside `type:` in a wall block.
    static std::shared_ptr<const ParameterSchema> wrapperSchema();

    std::string name;
    Vector start = Vector::Zero(); ///< m, reference position of the first end
    Vector end = Vector::Zero();   ///< m, reference position of the second end
    std::unique_ptr<PrescribedMotion> motion;
    std::unique_ptr<ContactLaw> ownLaw; ///< owned; null: the bodies' law

    Vector startAt(double t) const { return start + motion->displacement(t); }
    Vector endAt(double t) const { return end + motion->displacement(t); }
};

} // namespace fvp::dem
