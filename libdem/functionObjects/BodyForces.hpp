// bodyForces: contact force and torque on every body (or on chosen bodies), as a long table.
//
// Description
//   The contact force F (N/m) and torque T (N) of the last DEM sub-step of each driver step
//   (the fields `force` and `torque`; gravity not included). Long table: one line per body and
//   execution, the time repeated, so that any number of bodies fits one file and tools can
//   filter by bodyId (e.g. awk '$2 == 12').
//
// Usage (system/controlDict.yaml)
//     functions:
//       forces:
//         type: bodyForces
//         writeControl: runTime
//         writeInterval: 0.01
//         bodyForces: { bodies: [0, 12] }      # bodyIds; default all bodies
//
// Output: postProcessing/<name>/<startTime>/bodyForces.dat, columns bodyId, Fx, Fy (N/m),
// torque (N). In the coupled solver (fvpDemFlow) also the split of the step's forces (METHOD §7,
// libcoupling/solver/CoupledSystem.hpp): pressureFx/Fy and viscousFx/Fy of the fluid,
// contactMeanFx/Fy (the DEM impulse of the step / dt), gravityFx/Fy (M g), fluidTorque and
// contactMeanTorque.
//
// Runs only while a solver runs: fvpPostProcess refuses it on saved times and says why
// (savedTimesLimitation() below).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>

namespace fvp::dem {

class BodyForces : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "contact force and torque per body (long table: time, bodyId, Fx, Fy, torque)";
    }
    BodyForces(const ModelChoice& choice, const FunctionObjectContext& context);

    std::string savedTimesLimitation() const override {
        return "the contact forces (and the coupled solver's force split) are those of the last "
               "DEM sub-step and fluid step, which the state files do not hold";
    }

protected:
    void execute(const RunState& state) override;

private:
    std::vector<double> ids_; ///< chosen bodyIds (empty: all)
    std::vector<std::size_t> index_;
    std::unique_ptr<DatFile> file_;
    bool split_ = false; ///< the coupled solver's force split is available
};

} // namespace fvp::dem
