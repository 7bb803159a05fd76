// kineticEnergy: translational and rotational kinetic energy of the bodies, per unit length.
//
// Description
//     E_t = sum_i m_i |u_i|^2 / 2,   E_r = sum_i I_i omega_i^2 / 2   (J/m), and max_i |u_i|
//
// Usage (system/controlDict.yaml)
//     functions:
//       energy: { type: kineticEnergy }
//
// Output: postProcessing/<name>/<startTime>/kineticEnergy.dat, columns translational,
// rotational, total (J/m), maxSpeed (m/s).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>

namespace fvp::dem {

struct BodyFields;

class KineticEnergy : public FunctionObject {
public:
    static ParameterSchema schema() { return ParameterSchema("kineticEnergy"); }
    static std::string description() {
        return "translational and rotational kinetic energy of the bodies (J/m)";
    }
    KineticEnergy(const ModelChoice& choice, const FunctionObjectContext& context);
    /// The case must have bodies (refused before anything is written).
    void check(const RunState& state) const override;

    struct Energy {
        double translational = 0.0, rotational = 0.0, maxSpeed = 0.0;
    };
    /// Sums in body order (deterministic).
    static Energy of(const BodyFields& bodies);

protected:
    void execute(const RunState& state) override;

private:
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::dem
