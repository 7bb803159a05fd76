#include "libdem/contact/damping/Viscous.hpp"

#include "libdem/contact/ContactKernels.hpp"

#include <fmt/format.h>

namespace fvp::dem::damping {

ParameterSchema Viscous::schema() {
    ParameterSchema s("viscous");
    s.real("alphaCn").defaultValue(0.3).nonNegative().doc(
        "alpha_cn: c_n = alpha_cn 2 sqrt(m k_n) with the reference mass m (eq. 26)");
    s.real("normalCoefficient")
        .unit("N s/m^2")
        .nonNegative()
        .doc("c_n per unit length, given directly (replaces alphaCn)");
    s.real("tangentialCoefficient")
        .unit("N s/m^2")
        .nonNegative()
        .doc("c_s per unit length, given directly (default c_n/sqrt(2(1+nu)), eq. 28)");
    return s;
}

Viscous::Viscous(const ModelChoice& choice, const ContactSetup& setup, const NormalModel& normal)
    : cn_(0.0), cs_(0.0) {
    const ParameterValues& p = *choice.coeffs;
    if (p.isSet("normalCoefficient")) {
        if (p.isSet("alphaCn"))
            throw p.error("alphaCn", "both 'alphaCn' and 'normalCoefficient' are given",
                          "give c_n directly with 'normalCoefficient', or derive it from "
                          "'alphaCn', not both");
        cn_ = p.real("normalCoefficient");
    } else {
        const auto kn = normal.linearStiffness();
        if (!kn)
            throw p.error("alphaCn",
                          "viscous damping from alphaCn (c_n = alpha_cn 2 sqrt(m k_n), eq. 26) "
                          "needs a constant normal stiffness k_n, but the normal model '" +
                              normal.summary() + "' has none",
                          "choose 'damping: { type: restitution, restitution: { coefficient: "
                          "0.4 } }', or give 'viscous: { normalCoefficient: <c_n> }', or a "
                          "linear normal spring (incrementalSpring, linearSpring)");
        cn_ = kernel::viscousFromAlpha(p.real("alphaCn"), setup.referenceMass, *kn);
    }
    cs_ = p.isSet("tangentialCoefficient") ? p.real("tangentialCoefficient")
                                           : kernel::shearDamping(cn_, setup.poissonRatio);
}

std::string Viscous::summary() const {
    return fmt::format("viscous: c_n = {:.6g} N s/m^2, c_s = {:.6g} N s/m^2", cn_, cs_);
}

} // namespace fvp::dem::damping
