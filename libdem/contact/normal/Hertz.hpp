// hertz: Hertz normal contact with effective radius, in the form 2D DEM codes use for discs.
//
// Description
//     F = (4/3) E* sqrt(R*) delta^{3/2} / depth,     dF/d(delta) = 2 E* sqrt(R* delta) / depth
//     1/E* = (1 - nu^2)/E + (1 - nu^2)/E  =>  E* = E / (2 (1 - nu^2))   (both bodies, and the
//     walls, of the one material [Z09 §3.1: walls "set to those of aluminium"]),
//     R* = R_i R_j/(R_i + R_j); disc–wall R* = R_i.
//   2D choice, stated: two parallel cylinders pressed together (a line contact) have no
//   power-law force–approach relation (Johnson 1985, ch. 4: in plane contact the approach is only
//   defined relative to a datum and grows like P ln(1/P)). We therefore use the point-contact
//   (sphere) law of Hertz theory (Johnson 1985, ch. 4) with the discs' radii — the common
//   "Hertz with effective radius" that 2D DEM codes evaluate for discs. That law gives a force in
//   N; in our per-unit-length convention it is divided by `depth` (default 1 m, so the number is
//   the one of the point-contact formula, as in those codes). The contact ends when the overlap
//   does. Viscous damping from alpha_cn needs a constant k_n and is refused with hertz; use
//   `restitution` (c_n = 2 zeta sqrt(m_eff dF/d delta), the delta^{1/4} scaling of
//   Tsuji et al. 1992) or give viscous.normalCoefficient. The tangential spring uses
//   k_s = (dF/d delta)/(2 (1 + nu)) per contact unless its stiffness is given.
//
// Usage (constant/demProperties.yaml)
//     contact:
//       poissonRatio: 0.3
//       normal:
//         type: hertz
//         hertz: { youngsModulus: 7.0e10, depth: 1.0 }
//
// Parameters
//   youngsModulus  Pa  E of the bodies' material (required)
//   depth          m   out-of-plane length the point-contact force is spread over (default 1)
//
// References: K.L. Johnson, Contact Mechanics, Cambridge University Press (1985), ch. 4;
// Y. Tsuji, T. Tanaka, T. Ishida, Powder Technol. 71 (1992) 239–250.
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::normal {

class Hertz : public NormalModel {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "Hertz with effective radius F = 4/3 E* sqrt(R*) delta^1.5 / depth";
    }
    Hertz(const ModelChoice& choice, const ContactSetup& setup);

    NormalResponse respond(const ContactGeometry& g, double& normalHistory) const override;
    std::string summary() const override;

    double effectiveModulus() const { return effectiveModulus_; }

private:
    double effectiveModulus_; ///< E*, Pa
    double depth_;            ///< m
};

} // namespace fvp::dem::normal
