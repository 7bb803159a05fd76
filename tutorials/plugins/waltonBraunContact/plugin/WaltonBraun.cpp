#include "WaltonBraun.hpp"

#include "libcore/selection/Plugins.hpp"
#include "libdem/contact/normal/IncrementalSpring.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace openfvpExample {

fvp::ParameterSchema WaltonBraun::schema() {
    fvp::ParameterSchema s("waltonBraun");
    // k_1 is declared and derived exactly as the built-in linear springs' k_n.
    fvp::dem::normal::declareLinearStiffness(s);
    s.real("restitution")
        .required()
        .min(0.0, false)
        .max(1.0)
        .doc("restitution coefficient e of a binary collision; unloading stiffness k_1/e^2");
    return s;
}

WaltonBraun::WaltonBraun(const fvp::ModelChoice& choice, const fvp::dem::ContactSetup& setup)
    : k1_(fvp::dem::normal::stiffnessFromBlock(choice, setup)),
      k2_(k1_ / (choice.coeffs->real("restitution") * choice.coeffs->real("restitution"))),
      e_(choice.coeffs->real("restitution")) {}

double WaltonBraun::elasticForce(double k1, double k2, const fvp::dem::ContactGeometry& g,
                                 double en) {
    const double dXi = g.normalVelocity * g.timeStep * g.touchFraction;
    return std::min(en + k2 * dXi, k1 * g.overlap);
}

fvp::dem::NormalResponse WaltonBraun::respond(const fvp::dem::ContactGeometry& g,
                                              double& en) const {
    en = elasticForce(k1_, k2_, g, en);
    const bool loading = en >= k1_ * g.overlap * (1.0 - 1e-12);
    return fvp::dem::NormalResponse{en, loading ? k1_ : k2_};
}

std::string WaltonBraun::summary() const {
    return fmt::format("waltonBraun (plugin): k_1 = {:.6g} N/m^2 loading, k_2 = {:.6g} N/m^2 "
                       "unloading, e = sqrt(k_1/k_2) = {:g}",
                       k1_, k2_, e_);
}

} // namespace openfvpExample

OPENFVP_PLUGIN_REGISTER {
    fvp::dem::NormalModel::Factory::instance().add<openfvpExample::WaltonBraun>("waltonBraun");
}
