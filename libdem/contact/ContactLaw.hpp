// ContactLaw: one DEM contact law composed from a normal spring, a damping and a tangential
// model (STYLE §3.7), each chosen by name, plus an optional no-tension clamp (METHOD §10.4).
//
// Description (one evaluation, METHOD §10.4 / [Z09] eqs. 22–25)
//     (F_el, k) = normal(g, e_n)                       e.g. e_n += k_n Delta xi
//     F_el <= 0:  contact ends, e_n = e_s = 0, no force                      (eq. 24 + reset)
//     F_xi  = F_el + f c_n v_n                 (noTension: F_xi = max(F_xi, 0))
//     F_eta = tangential(g, F_el, c_s, e_s)    e.g. Coulomb-capped incremental spring (eq. 25)
//   f = touchFraction (1 except in the first step of a new contact, ContactGeometry.hpp), which
//   also holds the geometry conventions and how forces and torques are applied.
//
// Usage: the `contact:` block of constant/demProperties.yaml (and optionally of a wall):
//     contact:
//       poissonRatio: 0.3           # nu: k_s = k_n/(2(1+nu)), c_s = c_n/sqrt(2(1+nu)), E* of hertz
//       referenceMass: 0.2121       # kg/m, m of eqs. 26, 32 (default: the smallest body mass)
//       noTension: false            # clamp F_xi >= 0 while the dashpot pulls
//       normal:     { type: incrementalSpring, incrementalSpring: { stepsPerPeriod: 300 } }
//       damping:    { type: viscous, viscous: { alphaCn: 0.3 } }
//       tangential: { type: incrementalCoulomb, incrementalCoulomb: { friction: 0.3 } }
//   Every block may be left out (the defaults are the paper's law).
//   Incompatible choices are refused when the law is built: e.g. viscous damping from alphaCn
//   with a Hertz spring (no constant k_n).
#pragma once

#include "libdem/contact/ContactModels.hpp"

#include <iosfwd>
#include <memory>

namespace fvp::dem {

class ContactLaw {
public:
    /// Schema of a `contact:` block.
    static std::shared_ptr<const ParameterSchema> schema();

    /// Build from a validated `contact:` block. `defaultReferenceMass` (kg/m) is used unless the
    /// block sets referenceMass; `timeStep` is the nominal Delta t_DEM (s).
    ContactLaw(const ParameterValues& block, double defaultReferenceMass, double timeStep);

    /// One contact, one step: forces, and the updated history.
    ContactForce evaluate(const ContactGeometry& g, ContactHistory& history) const {
        NormalResponse n = normal_->respond(g, history.normal);
        if (!(n.elastic > 0.0)) {
            history = ContactHistory{};
            return ContactForce{};
        }
        ContactForce f;
        f.active = true;
        f.normal = n.elastic +
                   damping_->normalCoefficient(g, n.stiffness) * g.touchFraction * g.normalVelocity;
        if (noTension_ && f.normal < 0.0)
            f.normal = 0.0;
        const TangentialResult t = tangential_->respond(
            g, n, damping_->tangentialCoefficient(g, n.stiffness), history.tangential);
        history.tangential = t.history;
        f.tangential = t.force;
        f.sliding = t.sliding;
        return f;
    }

    const ContactSetup& setup() const { return setup_; }
    const NormalModel& normal() const { return *normal_; }
    const DampingModel& damping() const { return *damping_; }
    const TangentialModel& tangential() const { return *tangential_; }
    bool noTension() const { return noTension_; }

    /// Normal damping ratio zeta and restitution/contact time of a head-on impact for a linear
    /// spring at effective mass mEff (kg/m); nothing for a non-linear spring.
    struct LinearResponse {
        double zeta, restitution, contactTime, stepsPerContact;
    };
    std::optional<LinearResponse> linearResponse(double mEff) const;

    /// Print the models and derived coefficients; `mass` (kg/m) gives the disc–disc and
    /// disc–wall restitution of equal bodies.
    void print(std::ostream& os, const std::string& indent, double mass) const;

private:
    ContactSetup setup_;
    bool noTension_;
    std::unique_ptr<NormalModel> normal_;
    std::unique_ptr<DampingModel> damping_;
    std::unique_ptr<TangentialModel> tangential_;
};

} // namespace fvp::dem
