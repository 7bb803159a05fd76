// viscous: linear dashpots, the paper's damping [Z09 eqs. 26, 28; METHOD §10.5].
//
// Description
//     d_n = c_n v_n,  d_s = c_s v_t
//     c_n = alpha_cn 2 sqrt(m k_n)        (eq. 26; m the reference mass, k_n of the linear spring)
//     c_s = c_n / sqrt(2 (1 + nu))        (eq. 28)
//   or c_n, c_s given directly. With one c_n for all contacts the damping ratio differs between
//   contact types: zeta = alpha_cn sqrt(m/m_eff), i.e. alpha_cn against a wall (m_eff = m) and
//   sqrt(2) alpha_cn between two equal discs (m_eff = m/2) — e = 0.372 and 0.229 for the paper's
//   alpha_cn = 0.3 (METHOD §10.5).
//
// Usage (constant/demProperties.yaml)
//     contact:
//       damping:
//         type: viscous
//         viscous: { alphaCn: 0.3 }      # or { normalCoefficient: 2.8e3,
//         tangentialCoefficient: 1.7e3 }
//
// Parameters
//   alphaCn                -        alpha_cn, default 0.3 [Z09]
//   normalCoefficient      N s/m^2  c_n given directly (replaces alphaCn)
//   tangentialCoefficient  N s/m^2  c_s given directly (default c_n / sqrt(2 (1 + nu)))
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::damping {

class Viscous : public DampingModel {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "linear dashpots c_n = alpha_cn 2 sqrt(m k_n), c_s = c_n/sqrt(2(1+nu)) (eqs. 26, "
               "28)";
    }
    Viscous(const ModelChoice& choice, const ContactSetup& setup, const NormalModel& normal);

    double normalCoefficient(const ContactGeometry&, double) const override { return cn_; }
    double tangentialCoefficient(const ContactGeometry&, double) const override { return cs_; }
    std::string summary() const override;

private:
    double cn_; ///< N s/m^2
    double cs_; ///< N s/m^2
};

} // namespace fvp::dem::damping
