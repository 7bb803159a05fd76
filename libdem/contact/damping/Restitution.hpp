// restitution: dashpots from a coefficient of restitution e, the same e for every contact.
//
// Description
//     zeta = -ln e / sqrt(pi^2 + ln^2 e)
//     c_n  = 2 zeta sqrt(m_eff k),   k = dF/d(delta) of the normal law at this contact
//     c_s  = c_n / sqrt(2 (1 + nu))                                         (as eq. 28)
//   For a linear spring this gives exactly the restitution e of a contact that ends at zero
//   overlap (tension allowed; validation CSV dem_linear_spring_dashpot_restitution.csv, column
//   e_overlap), for disc–disc (m_eff = m_i m_j/(m_i+m_j)) and disc–wall (m_eff = m_i) alike and
//   independent of the impact speed. With `noTension: true` the contact releases when the force
//   reaches zero and the restitution is the e_forcecut column instead. With hertz the dashpot
//   scales as delta^{1/4} (Tsuji et al. 1992); the restitution is then speed independent but
//   only approximately e.
//
// Usage (constant/demProperties.yaml)
//     contact:
//       damping:
//         type: restitution
//         restitution: { coefficient: 0.372 }
//
// Parameters
//   coefficient  -  e in (0, 1] (required)
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::damping {

class Restitution : public DampingModel {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "dashpots from a restitution coefficient: c_n = 2 zeta sqrt(m_eff k)";
    }
    Restitution(const ModelChoice& choice, const ContactSetup& setup, const NormalModel& normal);

    double normalCoefficient(const ContactGeometry& g, double stiffness) const override;
    double tangentialCoefficient(const ContactGeometry& g, double stiffness) const override;
    std::string summary() const override;

    double dampingRatio() const { return zeta_; }

private:
    double e_;
    double zeta_;
    double shearFactor_; ///< 1 / sqrt(2 (1 + nu))
};

} // namespace fvp::dem::damping
