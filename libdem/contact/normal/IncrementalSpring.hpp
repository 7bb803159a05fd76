// incrementalSpring: the paper's incremental linear normal spring [Z09 eq. 22; METHOD §10.4].
//
// Description
//     e_n <- e_n + k_n Delta xi,   Delta xi = v_n Delta t_DEM,   elastic force F = e_n
//   The history e_n starts at 0 when the contact forms and the contact ends (history reset) when
//   e_n <= 0 (eq. 24). k_n is given directly or derived from alpha_tm, the number of DEM steps
//   per natural period 2 pi sqrt(m/k_n) [Z09 eq. 32 inverted]:
//     k_n = m (2 pi / (alpha_tm Delta t_DEM))^2,
//   m the reference mass (contact.referenceMass, default the smallest body mass) and
//   Delta t_DEM the nominal DEM step (demProperties deltaT; a shorter sub-step keeps k_n,
//   METHOD §6.2 item 4).
//
// Usage (constant/demProperties.yaml)
//     contact:
//       normal:
//         type: incrementalSpring
//         incrementalSpring: { stepsPerPeriod: 300 }   # or { stiffness: 8.17e7 }
//
// Parameters
//   stiffness       N/m^2  k_n per unit length, given directly (optional)
//   stepsPerPeriod  -      alpha_tm, default 300 [Z09]; used when stiffness is not given
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::normal {

/// k_n from a linear spring's block: `stiffness`, or derived from `stepsPerPeriod`.
double stiffnessFromBlock(const ModelChoice& choice, const ContactSetup& setup);
/// The schema entries shared by the linear springs.
void declareLinearStiffness(ParameterSchema& s);

class IncrementalSpring : public NormalModel {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "incremental linear spring e_n += k_n v_n dt (the paper's, eq. 22)";
    }
    IncrementalSpring(const ModelChoice& choice, const ContactSetup& setup);

    NormalResponse respond(const ContactGeometry& g, double& normalHistory) const override;
    std::optional<double> linearStiffness() const override { return kn_; }
    std::string summary() const override;

private:
    double kn_; ///< N/m^2
};

} // namespace fvp::dem::normal
