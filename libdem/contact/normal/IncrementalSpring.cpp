#include "libdem/contact/normal/IncrementalSpring.hpp"

#include "libdem/contact/ContactKernels.hpp"

#include <fmt/format.h>

namespace fvp::dem::normal {

void declareLinearStiffness(ParameterSchema& s) {
    s.real("stiffness")
        .unit("N/m^2")
        .positive()
        .doc("k_n per unit length, given directly (replaces stepsPerPeriod)");
    s.real("stepsPerPeriod")
        .defaultValue(300.0)
        .min(1.0)
        .doc("alpha_tm: DEM steps per natural period, k_n = m (2 pi/(alpha_tm dt))^2 (eq. 32)");
}

double stiffnessFromBlock(const ModelChoice& choice, const ContactSetup& setup) {
    const ParameterValues& p = *choice.coeffs;
    if (p.isSet("stiffness")) {
        if (p.isSet("stepsPerPeriod"))
            throw p.error("stepsPerPeriod",
                          "both 'stiffness' and 'stepsPerPeriod' are given for the normal spring",
                          "give k_n directly with 'stiffness', or derive it from "
                          "'stepsPerPeriod' (alpha_tm), not both");
        return p.real("stiffness");
    }
    return kernel::stiffnessFromStepsPerPeriod(setup.referenceMass, p.real("stepsPerPeriod"),
                                               setup.timeStep);
}

ParameterSchema IncrementalSpring::schema() {
    ParameterSchema s("incrementalSpring");
    declareLinearStiffness(s);
    return s;
}

IncrementalSpring::IncrementalSpring(const ModelChoice& choice, const ContactSetup& setup)
    : kn_(stiffnessFromBlock(choice, setup)) {}

NormalResponse IncrementalSpring::respond(const ContactGeometry& g, double& en) const {
    en = kernel::incrementalSpring(kn_, g, en);
    return NormalResponse{en, kn_};
}

std::string IncrementalSpring::summary() const {
    return fmt::format("incrementalSpring: k_n = {:.6g} N/m^2", kn_);
}

} // namespace fvp::dem::normal
