#include "libdem/contact/normal/Hertz.hpp"

#include "libdem/contact/ContactKernels.hpp"

#include <fmt/format.h>

namespace fvp::dem::normal {

ParameterSchema Hertz::schema() {
    ParameterSchema s("hertz");
    s.real("youngsModulus").unit("Pa").required().positive().doc("Young's modulus E");
    s.real("depth").unit("m").defaultValue(1.0).positive().doc(
        "out-of-plane length over which the point-contact force is spread (per unit length)");
    return s;
}

Hertz::Hertz(const ModelChoice& choice, const ContactSetup& setup)
    : effectiveModulus_(choice.coeffs->real("youngsModulus") /
                        (2.0 * (1.0 - setup.poissonRatio * setup.poissonRatio))),
      depth_(choice.coeffs->real("depth")) {}

NormalResponse Hertz::respond(const ContactGeometry& g, double&) const {
    return kernel::hertz(effectiveModulus_, depth_, g);
}

std::string Hertz::summary() const {
    return fmt::format("hertz: E* = {:.6g} Pa, depth = {:g} m", effectiveModulus_, depth_);
}

} // namespace fvp::dem::normal
