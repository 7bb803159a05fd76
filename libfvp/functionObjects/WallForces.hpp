// wallForces: the force of the fluid on each group of boundary particles (the walls and the
// plate of a tank, named after their particleGen generators, e.g. "tank.left").
//
// Description
//   For every chosen group g, the pressure and viscous parts of the force of the fluid on the
//   group during the last step and their sum, per unit depth in 2D (N/m):
//       F_g = F_g^p + F_g^v,  F_g^{p,v} = - (momentum the group's pair terms gave the fluid)
//   as the solver accumulates them (FvpProvider::boundaryForces(); the groups hold the wall,
//   dummy and plate particles of one generator). Zero before the first step.
//
// Usage (system/controlDict.yaml)
//     functions:
//       walls:
//         type: wallForces
//         wallForces: { groups: [tank.left, plate] }     # default: every group
//
// Output: postProcessing/<name>/<startTime>/wallForces.dat, per group the columns
// <group>.pressure.Fx, <group>.pressure.Fy, <group>.viscous.Fx, <group>.viscous.Fy,
// <group>.total.Fx, <group>.total.Fy (N/m in 2D), groups in the order given (default: the
// solver's order of groupNames()).
//
// Runs only while a solver runs: fvpPostProcess refuses it on saved times and says why
// (savedTimesLimitation() below).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>
#include <span>

namespace fvp {
struct BoundaryForce;
}

namespace fvp::functionObjects {

class WallForces : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "pressure, viscous and total force of the fluid on boundary groups (N/m)";
    }
    WallForces(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;
    std::string savedTimesLimitation() const override {
        return "the forces are summed over the pair terms of the last step, which the state "
               "files do not hold";
    }

    /// Indices into `known` of the `wanted` group names (all of `known` when `wanted` is
    /// empty); InputError at `coeffs.groups` with a did-you-mean for an unknown name.
    static std::vector<std::size_t> selectGroups(const std::vector<std::string>& wanted,
                                                 const std::vector<std::string>& known,
                                                 const ParameterValues& coeffs,
                                                 const std::string& objectName);
    /// The 6 values of one group: pressure, viscous, total (x, y each).
    static std::vector<double> row(const BoundaryForce& force);

protected:
    void execute(const RunState& state) override;

private:
    std::vector<std::string> groups_; ///< as given (empty: all)
    std::vector<std::size_t> index_;  ///< resolved at the first execution
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
