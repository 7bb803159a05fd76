#include "libdem/contact/ContactLaw.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <ostream>

namespace fvp::dem {

std::shared_ptr<const ParameterSchema> ContactLaw::schema() {
    auto s = std::make_shared<ParameterSchema>("contact law (normal, damping, tangential)");
    s->real("poissonRatio")
        .defaultValue(0.3)
        .min(0.0)
        .max(0.5, false)
        .doc("nu: k_s = k_n/(2(1+nu)) (eq. 27), c_s = c_n/sqrt(2(1+nu)) (eq. 28), E* of hertz");
    s->real("referenceMass")
        .unit("kg/m")
        .positive()
        .doc("m of eqs. 26 and 32 (default: the smallest body mass)");
    s->boolean("noTension")
        .defaultValue(false)
        .doc("clamp the normal force at zero when the dashpot would make it attractive");
    s->model("normal", NormalModel::familyName())
        .defaultModel("incrementalSpring")
        .doc("normal spring");
    s->model("damping", DampingModel::familyName()).defaultModel("viscous").doc("dashpots");
    s->model("tangential", TangentialModel::familyName())
        .defaultModel("incrementalCoulomb")
        .doc("tangential spring / friction");
    return s;
}

ContactLaw::ContactLaw(const ParameterValues& p, double defaultReferenceMass, double timeStep)
    : setup_{p.isSet("referenceMass") ? p.real("referenceMass") : defaultReferenceMass, timeStep,
             p.real("poissonRatio")},
      noTension_(p.boolean("noTension")) {
    normal_ = NormalModel::Factory::instance().create(p.model("normal"), setup_);
    damping_ = DampingModel::Factory::instance().create(p.model("damping"), setup_, *normal_);
    tangential_ =
        TangentialModel::Factory::instance().create(p.model("tangential"), setup_, *normal_);
}

std::optional<ContactLaw::LinearResponse> ContactLaw::linearResponse(double mEff) const {
    const auto k = normal_->linearStiffness();
    if (!k)
        return std::nullopt;
    ContactGeometry g;
    g.effectiveMass = mEff;
    const double c = damping_->normalCoefficient(g, *k);
    const double w0 = std::sqrt(*k / mEff);
    const double zeta = c / (2.0 * std::sqrt(*k * mEff));
    if (zeta >= 1.0)
        return LinearResponse{zeta, 0.0, great, great};
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
    const double tc = std::numbers::pi / wd;
    return LinearResponse{zeta, std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta)), tc,
                          tc / setup_.timeStep};
}

void ContactLaw::print(std::ostream& os, const std::string& indent, double mass) const {
    os << indent << normal_->summary() << "\n"
       << indent << damping_->summary() << "\n"
       << indent << tangential_->summary() << "\n"
       << indent
       << fmt::format("poissonRatio = {:g}, referenceMass = {:.6g} kg/m, noTension = {}\n",
                      setup_.poissonRatio, setup_.referenceMass, noTension_);
    for (const auto& [what, mEff] : {std::pair<const char*, double>{"disc-disc", 0.5 * mass},
                                     std::pair<const char*, double>{"disc-wall", mass}}) {
        if (const auto r = linearResponse(mEff))
            os << indent
               << fmt::format("{} (m = {:.4g} kg/m): zeta = {:.4g}, e = {:.4g}{}, contact time "
                              "{:.4g} s = {:.1f} DEM steps\n",
                              what, mass, r->zeta, r->restitution,
                              noTension_ ? " (zero-overlap end; noTension raises it)" : "",
                              r->contactTime, r->stepsPerContact);
    }
}

} // namespace fvp::dem
