// Periodic box: the geometry of periodic boundaries by minimum image. Bookkeeping only.
//
// Description
//   A box [min, max) with a periodic flag per axis. Along a periodic axis k of period
//   L_k = max_k - min_k, a point x and x + m L_k e_k (m integer) are the same point, and
//       minimum image   d_k <- d_k - L_k nearbyint(d_k / L_k)     (|d_k| <= L_k / 2 after)
//       wrap            x_k <- the representative of x_k in [min_k, max_k)
//   Non-periodic axes are left alone (the box bounds mean nothing there). A default box has no
//   periodic axis: minimumImage() and wrap() are the identity, bitwise.
//
//   The minimum image is the separation of the nearest image only when it is unique, i.e. for
//   pairs closer than L_k / 2; a neighbour search of radius r on a periodic axis therefore
//   needs L_k > 2 r (NeighbourList checks it; FvpSystem asks 2 r_e + one cell).
//
// Usage
//   PeriodicBox box(Vector(0, 0), Vector(1e-3, 1e-3), {true, false});
//   cells.build(x, re, box);                    // the cell list wraps cells on periodic axes
//   Vector rij = box.minimumImage(x[j] - x[i]); // wherever a separation is computed
//   x[i] = box.wrap(x[i]);                      // after every position update
#pragma once

#include "libcore/util/Types.hpp"

#include <array>
#include <cmath>

namespace fvp {

class PeriodicBox {
public:
    /// No periodic axis.
    PeriodicBox() = default;

    /// Box [min, max) (m, min < max on every periodic axis) with one flag per axis.
    PeriodicBox(const Vector& min, const Vector& max, const std::array<bool, dim>& periodic);

    /// True when at least one axis is periodic.
    bool any() const { return any_; }
    /// True when axis k is periodic.
    bool periodic(int k) const { return periodic_[static_cast<std::size_t>(k)]; }
    const std::array<bool, dim>& periodicAxes() const { return periodic_; }

    const Vector& min() const { return min_; }
    const Vector& max() const { return max_; }
    /// Period max_k - min_k along axis k (m).
    double length(int k) const { return max_[k] - min_[k]; }

    /// Minimum image of the separation d = x_j - x_i (m): on every periodic axis the
    /// component is shifted by a whole number of periods into [-L/2, L/2].
    Vector minimumImage(Vector d) const {
        if (!any_)
            return d;
        for (int k = 0; k < dim; ++k)
            if (periodic_[static_cast<std::size_t>(k)]) {
                const double L = max_[k] - min_[k];
                d[k] -= L * std::nearbyint(d[k] / L);
            }
        return d;
    }

    /// The representative of x in the box on every periodic axis, [min_k, max_k). A component
    /// already inside is returned unchanged (bitwise).
    Vector wrap(Vector x) const {
        if (!any_)
            return x;
        for (int k = 0; k < dim; ++k)
            if (periodic_[static_cast<std::size_t>(k)])
                x[k] = wrapCoordinate(x[k], k);
        return x;
    }

    /// True when x lies in the box, [min_k, max_k], on every periodic axis (other axes are not
    /// tested).
    bool holds(const Vector& x) const;

private:
    double wrapCoordinate(double x, int k) const;

    Vector min_ = Vector::Zero(); ///< m
    Vector max_ = Vector::Zero(); ///< m
    std::array<bool, dim> periodic_{};
    bool any_ = false;
};

} // namespace fvp
