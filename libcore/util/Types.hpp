// Basic numeric types and the one place where the spatial dimension is fixed.
//
// The first release is two-dimensional (the paper is 2D). Everything that depends on the
// dimension reads `fvp::dim` or uses `fvp::Vector`, so that 3D is an addition (METHOD §11).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <limits>

namespace fvp {

inline constexpr int dim = 2;

using Scalar = double;
using Label = std::int64_t;

/// A point or vector in physical space. Unaligned so that it can live in std::vector, spans
/// and binary files without padding or alignment traps.
using Vector = Eigen::Matrix<double, dim, 1, Eigen::DontAlign>;

inline constexpr double great = std::numeric_limits<double>::max();

/// 2D cross product a x b (a scalar, the z component).
inline double cross(const Vector& a, const Vector& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// omega x q for a 2D angular velocity omega (about z).
inline Vector cross(double omega, const Vector& q) {
    return Vector(-omega * q.y(), omega * q.x());
}

} // namespace fvp
