// fvpAsin: the FVP kernel of [Z09] eq. 11, with the r < R guard.
//
// Description (METHOD §2.1, §4.2)
//   asin(R / r) is the half-angle under which the control circle of radius R of a neighbour at
//   distance r is seen from the centre of i; 2 R asin(R / r) is the arc of i's control surface
//   it covers. Subtracting the value at r_e makes w continuous there:
//
//       w(r)     = asin(R / rbar) - asin(R / r_e),       rbar = max(r, R),  r < r_e
//       dw/dr(r) = -R / (rbar^2 sqrt(1 - R^2 / rbar^2)), rbar = max(r, 1.2 R)  (HS source only)
//       w_max    = pi/2 - asin(R / r_e)                   (= 1.387780 at r_e = 3.1 dl)
//
//   In 3D the same formula is METHOD §11.1's "kernel3d = asin" alternative (n0 = 11.501218);
//   the 3D default is the solid-angle kernel fvpSolidAngle.
//
//   Lattice values (2D, r_e = 3.1 dl): w(dl) = 0.416435, w(sqrt2 dl) = 0.227346,
//   w(2 dl) = 0.102960, n0 = 3.659293 (28 neighbours); r_e = 2.1 dl: n0 = 1.919125.
//
// Usage
//     kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1 } }
//
// Parameters: Kernel::commonSchema (reOverDl, 1, default 3.1).
//
// Reference: S. Zhang et al., J. Comput. Phys. 228 (2009) 2552-2565, eq. 11.
#pragma once

#include "libfvp/kernel/Kernel.hpp"

namespace fvp::kernels {

class FvpAsin final : public Kernel {
public:
    static ParameterSchema schema();
    static std::string description();

    FvpAsin(const ModelChoice& choice, double dl);

protected:
    double profile(double rbar) const override;
    double profileDerivative(double rbar) const override;

private:
    double asinAtCutoff_; ///< asin(R / r_e), 1
};

} // namespace fvp::kernels
