// linearSpring: linear normal spring on the overlap (METHOD §10.4 option `overlap`).
//
// Description
//     F = k_n delta,   delta = R_i + R_j - |r_j - r_i|  (wall: R_i - distance)
//   Drift-free for long-lasting contacts (a settled pile), unlike the incremental form whose
//   e_n integrates the approach velocity. k_n given directly or from alpha_tm as for
//   incrementalSpring (eq. 32).
//
// Usage (constant/demProperties.yaml)
//     contact:
//       normal:
//         type: linearSpring
//         linearSpring: { stiffness: 9.3e7 }   # or { stepsPerPeriod: 300 }
//
// Parameters
//   stiffness       N/m^2  k_n per unit length, given directly (optional)
//   stepsPerPeriod  -      alpha_tm, default 300; used when stiffness is not given
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::normal {

class LinearSpring : public NormalModel {
public:
    static ParameterSchema schema();
    static std::string description() { return "linear spring on the overlap F = k_n delta"; }
    LinearSpring(const ModelChoice& choice, const ContactSetup& setup);

    NormalResponse respond(const ContactGeometry& g, double& normalHistory) const override;
    std::optional<double> linearStiffness() const override { return kn_; }
    std::string summary() const override;

private:
    double kn_; ///< N/m^2
};

} // namespace fvp::dem::normal
