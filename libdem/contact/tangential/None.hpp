// none: no tangential force (frictionless contacts); bodies do not exchange torque.
//
// Usage (constant/demProperties.yaml)
//     contact:
//       tangential: none
#pragma once

#include "libdem/contact/ContactModels.hpp"

namespace fvp::dem::tangential {

class None : public TangentialModel {
public:
    static ParameterSchema schema() { return ParameterSchema("none"); }
    static std::string description() { return "no tangential force (frictionless)"; }
    None(const ModelChoice&, const ContactSetup&, const NormalModel&) {}

    TangentialResult respond(const ContactGeometry&, const NormalResponse&, double,
                             double) const override {
        return {};
    }
    std::string summary() const override { return "none: frictionless"; }
};

} // namespace fvp::dem::tangential
