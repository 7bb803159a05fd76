// The three run-time selectable parts of a DEM contact law (STYLE §3.7), one Factory family
// each, composed by ContactLaw:
//
//   family                 models                                  YAML key in `contact:`
//   demNormalContact       incrementalSpring, linearSpring, hertz  normal
//   demDamping             viscous, restitution                    damping
//   demTangentialContact   incrementalCoulomb, none                tangential
//
// Every model is built with the ContactSetup (reference mass, DEM step, Poisson ratio) so that
// coefficients can be derived from alpha_tm, alpha_cn, nu (eqs. 26–28, 32) or given directly;
// damping and tangential models also see the chosen normal model and check the combination
// in their constructor (once, at start-up), throwing an InputError that names the entry.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libdem/contact/ContactGeometry.hpp"

#include <optional>
#include <string>

namespace fvp::dem {

/// What coefficient derivations need besides a model's own block.
struct ContactSetup {
    double referenceMass = 0.0; ///< m of eqs. 26, 32, kg/m (contact.referenceMass or the
                                ///< smallest body mass)
    double timeStep = 0.0;      ///< nominal Delta t_DEM, s (demProperties deltaT)
    double poissonRatio = 0.3;  ///< nu (contact.poissonRatio)
};

/// Normal spring: the elastic normal force and its stiffness.
class NormalModel {
public:
    static std::string familyName() { return "demNormalContact"; }
    static std::string familyDescription() {
        return "DEM normal contact springs (contact.normal in constant/demProperties.yaml)";
    }
    using Factory = fvp::Factory<NormalModel, const ContactSetup&>;

    virtual ~NormalModel() = default;

    /// Elastic force and stiffness for this step; may update the history e_n.
    virtual NormalResponse respond(const ContactGeometry& g, double& normalHistory) const = 0;

    /// The constant stiffness k_n (N/m^2) of a linear law, or nothing (Hertz).
    virtual std::optional<double> linearStiffness() const { return std::nullopt; }

    /// One line: the law and its effective coefficients.
    virtual std::string summary() const = 0;
};

/// Normal and tangential dashpots.
class DampingModel {
public:
    static std::string familyName() { return "demDamping"; }
    static std::string familyDescription() {
        return "DEM contact damping (contact.damping in constant/demProperties.yaml)";
    }
    using Factory = fvp::Factory<DampingModel, const ContactSetup&, const NormalModel&>;

    virtual ~DampingModel() = default;

    /// c_n and c_s (N s/m^2 per unit length) for this contact; `stiffness` from the normal law.
    virtual double normalCoefficient(const ContactGeometry& g, double stiffness) const = 0;
    virtual double tangentialCoefficient(const ContactGeometry& g, double stiffness) const = 0;

    virtual std::string summary() const = 0;
};

/// Tangential force (friction).
class TangentialModel {
public:
    static std::string familyName() { return "demTangentialContact"; }
    static std::string familyDescription() {
        return "DEM tangential contact (contact.tangential in constant/demProperties.yaml)";
    }
    using Factory = fvp::Factory<TangentialModel, const ContactSetup&, const NormalModel&>;

    virtual ~TangentialModel() = default;

    /// F_eta and the new e_s. `normal` is the normal spring's response (elastic > 0), `cs` the
    /// tangential dashpot.
    virtual TangentialResult respond(const ContactGeometry& g, const NormalResponse& normal,
                                     double cs, double tangentialHistory) const = 0;

    virtual std::string summary() const = 0;
};

} // namespace fvp::dem
