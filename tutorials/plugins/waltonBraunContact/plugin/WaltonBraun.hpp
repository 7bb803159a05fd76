// waltonBraun: the hysteretic linear normal spring of Walton & Braun (1986), a contact law from
// a plugin — the example of docs/contactLawPlugin.md ("Write your own contact law").
//
// Description
//   Loading along the stiffness k_1, unloading (and reloading) along k_2 = k_1 / e^2 > k_1:
//       F = k_1 delta                     on first loading
//       F = k_2 (delta - delta_0)         unloading/reloading, delta_0 = delta_max (1 - k_1/k_2)
//   The dissipated energy is the area between the two lines, so no dashpot is needed: a binary
//   collision (head-on, no friction) has the restitution coefficient and contact time
//       e   = sqrt(k_1 / k_2)                               (independent of the impact speed)
//       t_c = (pi/2) sqrt(m_eff / k_1) (1 + e)              (a quarter period on each branch)
//   with m_eff = m_i m_j/(m_i + m_j) (disc–wall: m_i). Evaluated incrementally on the contact's
//   history e_n (the elastic force, N/m), like the paper's incremental spring [Z09 eq. 22]:
//       e_n <- min(e_n + k_2 Delta xi, k_1 delta),     Delta xi = v_n Delta t_DEM f
//   (f the touch fraction of a new contact, libdem/contact/ContactGeometry.hpp). The minimum is
//   the loading line; below it the spring moves along k_2. The contact ends when e_n <= 0,
//   which happens at the residual overlap delta_0 > 0; the next step starts a new contact whose
//   e_n = k_2 Delta xi < 0 while the bodies separate, so no force acts on the way out.
//   The stiffness reported to the damping and tangential models is k_1 on the loading line and
//   k_2 below it; there is no constant k_n, so damping must be given as coefficients
//   (viscous: { normalCoefficient: 0, tangentialCoefficient: 0 } for the pure law).
//
// Usage (constant/demProperties.yaml; the plugin in `libs:` of system/controlDict.yaml)
//     contact:
//       normal:
//         type: waltonBraun
//         waltonBraun: { stepsPerPeriod: 1000, restitution: 0.5 }   # or { stiffness: 1.0e7, ... }
//       damping: { type: viscous, viscous: { normalCoefficient: 0, tangentialCoefficient: 0 } }
//       tangential: { type: none }
//
// Parameters
//   stiffness       N/m^2  k_1, the loading stiffness per unit length, given directly (optional)
//   stepsPerPeriod  -      alpha_tm for k_1 as in eq. 32, k_1 = m (2 pi/(alpha_tm dt))^2 with the
//                          reference mass m; default 300; used when stiffness is not given
//   restitution     -      e in (0, 1] (required); k_2 = k_1 / e^2
//
// Reference: O. R. Walton, R. L. Braun, Viscosity, granular-temperature, and stress calculations
// for shearing assemblies of inelastic, frictional disks, J. Rheol. 30 (1986) 949–980.
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace openfvpExample {

class WaltonBraun : public fvp::dem::NormalModel {
public:
    static fvp::ParameterSchema schema();
    static std::string description() {
        return "Walton-Braun hysteretic spring: loading k_1, unloading k_2 = k_1/e^2 (plugin "
               "example)";
    }
    WaltonBraun(const fvp::ModelChoice& choice, const fvp::dem::ContactSetup& setup);

    fvp::dem::NormalResponse respond(const fvp::dem::ContactGeometry& g,
                                     double& normalHistory) const override;
    std::string summary() const override;

    /// e_n after one step: min(e_n + k_2 Delta xi, k_1 delta) (pure, for tests).
    static double elasticForce(double k1, double k2, const fvp::dem::ContactGeometry& g, double en);

private:
    double k1_; ///< loading stiffness, N/m^2
    double k2_; ///< unloading stiffness, N/m^2
    double e_;  ///< restitution coefficient
};

} // namespace openfvpExample
