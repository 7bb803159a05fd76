// mps: the standard MPS kernel w = r_e / r - 1, with the same r < R guard as the FVP kernel.
//
// Description (METHOD §2.2, §4.2, §12 "operators = mps"; Koshizuka & Oka 1996)
//       w(r)     = r_e / rbar - 1,      rbar = max(r, R),      r < r_e
//       dw/dr(r) = -r_e / rbar^2,       rbar = max(r, 1.2 R)   (HS source only)
//       w_max    = r_e / R - 1
//   The original kernel diverges at r -> 0; saturating it at R (the FVP control-volume radius)
//   keeps every operator finite, and on a lattice (r >= dl > R) it changes nothing.
//
//   Lattice values (2D, r_e = 3.1 dl): n0 = 18.976417, lambda = 2.448472 dl^2 (28 neighbours);
//   3D, r_e = 2.1 dl: n0 = 14.418575, lambda = 1.701738 dl^2.
//
// Usage
//     kernel: { type: mps, mps: { reOverDl: 3.1 } }
//
// Parameters: Kernel::commonSchema (reOverDl, 1, default 3.1).
//
// Reference: S. Koshizuka, Y. Oka, Nucl. Sci. Eng. 123 (1996) 421-434.
#pragma once

#include "libfvp/kernel/Kernel.hpp"

namespace fvp::kernels {

class Mps final : public Kernel {
public:
    static ParameterSchema schema();
    static std::string description();

    Mps(const ModelChoice& choice, double dl);

protected:
    double profile(double rbar) const override;
    double profileDerivative(double rbar) const override;
};

} // namespace fvp::kernels
