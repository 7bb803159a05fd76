#include "libdem/contact/normal/LinearSpring.hpp"

#include "libdem/contact/ContactKernels.hpp"
#include "libdem/contact/normal/IncrementalSpring.hpp"

#include <fmt/format.h>

namespace fvp::dem::normal {

ParameterSchema LinearSpring::schema() {
    ParameterSchema s("linearSpring");
    declareLinearStiffness(s);
    return s;
}

LinearSpring::LinearSpring(const ModelChoice& choice, const ContactSetup& setup)
    : kn_(stiffnessFromBlock(choice, setup)) {}

NormalResponse LinearSpring::respond(const ContactGeometry& g, double&) const {
    return NormalResponse{kernel::linearSpring(kn_, g), kn_};
}

std::string LinearSpring::summary() const {
    return fmt::format("linearSpring: k_n = {:.6g} N/m^2", kn_);
}

} // namespace fvp::dem::normal
