#include "libdem/contact/damping/Restitution.hpp"

#include "libdem/contact/ContactKernels.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fvp::dem::damping {

ParameterSchema Restitution::schema() {
    ParameterSchema s("restitution");
    s.real("coefficient")
        .required()
        .min(0.0, false)
        .max(1.0)
        .doc("coefficient of restitution e (contact ending at zero overlap)");
    return s;
}

Restitution::Restitution(const ModelChoice& choice, const ContactSetup& setup, const NormalModel&)
    : e_(choice.coeffs->real("coefficient")), zeta_(kernel::dampingRatioFromRestitution(e_)),
      shearFactor_(1.0 / std::sqrt(2.0 * (1.0 + setup.poissonRatio))) {}

double Restitution::normalCoefficient(const ContactGeometry& g, double stiffness) const {
    return kernel::dashpot(zeta_, g.effectiveMass, stiffness);
}

double Restitution::tangentialCoefficient(const ContactGeometry& g, double stiffness) const {
    return shearFactor_ * kernel::dashpot(zeta_, g.effectiveMass, stiffness);
}

std::string Restitution::summary() const {
    return fmt::format("restitution: e = {:g}, zeta = {:.6g}", e_, zeta_);
}

} // namespace fvp::dem::damping
