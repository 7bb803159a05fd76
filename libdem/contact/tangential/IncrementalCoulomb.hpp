// incrementalCoulomb: the paper's incremental tangential spring with a Coulomb slider
// [Z09 eqs. 23, 25, 27; METHOD §10.4; Cundall & Strack 1979].
//
// Description
//     e_s <- e_s + k_s Delta eta,   Delta eta = v_t Delta t_DEM
//     |e_s| > mu_f e_n:  e_s = mu_f e_n sign(e_s),  F_eta = e_s     (sliding: no dashpot, and the
//                        spring itself is capped, so it unloads at once when the slip reverses)
//     otherwise:         F_eta = e_s + c_s v_t
//     k_s = k_n / (2 (1 + nu))   (eq. 27, the shear-modulus ratio; k_n of the normal law at this
//                                 contact) unless `stiffness` is given.
//   A tangential spring gives true static friction: the three-disc pyramid holds at mu = 0.28
//   (dem_static_friction_thresholds.csv). The history is reset with the normal one when the
//   contact ends. Torques T_i = -R_i F_eta, T_j = -R_j F_eta (METHOD §10.4).
//
// Usage (constant/demProperties.yaml)
//     contact:
//       tangential:
//         type: incrementalCoulomb
//         incrementalCoulomb: { friction: 0.3 }    # optional: stiffness: <k_s>
//
// Parameters
//   friction   -      mu_f, default 0.3 [Z09]
//   stiffness  N/m^2  k_s given directly (default k_n/(2(1+nu)))
#pragma once

#include "libdem/contact/ContactModels.hpp"

#include <optional>

namespace fvp::dem::tangential {

class IncrementalCoulomb : public TangentialModel {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "incremental tangential spring with Coulomb slider (eqs. 23, 25, 27)";
    }
    IncrementalCoulomb(const ModelChoice& choice, const ContactSetup& setup,
                       const NormalModel& normal);

    TangentialResult respond(const ContactGeometry& g, const NormalResponse& normal, double cs,
                             double tangentialHistory) const override;
    std::string summary() const override;

    double friction() const { return mu_; }

private:
    double mu_;
    std::optional<double> ks_; ///< N/m^2, constant k_s when known
    double stiffnessRatio_;    ///< 1 / (2 (1 + nu))
};

} // namespace fvp::dem::tangential
