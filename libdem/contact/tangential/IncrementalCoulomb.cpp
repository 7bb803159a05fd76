#include "libdem/contact/tangential/IncrementalCoulomb.hpp"

#include "libdem/contact/ContactKernels.hpp"

#include <fmt/format.h>

namespace fvp::dem::tangential {

ParameterSchema IncrementalCoulomb::schema() {
    ParameterSchema s("incrementalCoulomb");
    s.real("friction").defaultValue(0.3).nonNegative().doc("Coulomb friction coefficient mu_f");
    s.real("stiffness")
        .unit("N/m^2")
        .positive()
        .doc("k_s per unit length, given directly (default k_n/(2(1+nu)), eq. 27)");
    return s;
}

IncrementalCoulomb::IncrementalCoulomb(const ModelChoice& choice, const ContactSetup& setup,
                                       const NormalModel& normal)
    : mu_(choice.coeffs->real("friction")),
      stiffnessRatio_(1.0 / (2.0 * (1.0 + setup.poissonRatio))) {
    if (choice.coeffs->isSet("stiffness"))
        ks_ = choice.coeffs->real("stiffness");
    else if (const auto kn = normal.linearStiffness())
        ks_ = kernel::shearStiffness(*kn, setup.poissonRatio);
}

TangentialResult IncrementalCoulomb::respond(const ContactGeometry& g, const NormalResponse& normal,
                                             double cs, double es) const {
    const double ks = ks_ ? *ks_ : stiffnessRatio_ * normal.stiffness;
    return kernel::incrementalCoulomb(ks, cs, mu_, normal.elastic, g, es);
}

std::string IncrementalCoulomb::summary() const {
    return ks_ ? fmt::format("incrementalCoulomb: mu_f = {:g}, k_s = {:.6g} N/m^2", mu_, *ks_)
               : fmt::format("incrementalCoulomb: mu_f = {:g}, k_s = {:.4g} dF/d(delta)", mu_,
                             stiffnessRatio_);
}

} // namespace fvp::dem::tangential
