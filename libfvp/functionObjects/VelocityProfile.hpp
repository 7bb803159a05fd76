// velocityProfile: the mean of one velocity component of the fluid in bins along an axis, e.g.
// u_x(y) across a channel (the Poiseuille and Couette start-up, tutorials/fvp/poiseuille).
//
// Description
//   The interval [min, max] of the coordinate along `axis` is cut into `bins` equal bins
//   b = 0 .. bins-1 of width h = (max - min) / bins with centres y_b = min + (b + 1/2) h; then
//       u_b = (1 / N_b) sum_{i fluid, y_i in bin b} u_i . e_component
//   (NaN for an empty bin). A particle on the face between two bins goes to the upper one, and
//   particles outside [min, max) are not counted. With bins = the number of particle rows of a
//   cell-centred channel (min, max the walls), every bin holds one row at the start.
//
// Usage (system/controlDict.yaml)
//     functions:
//       profile:
//         type: velocityProfile
//         writeControl: adjustableRunTime
//         writeInterval: 0.005
//         velocityProfile:
//           axis: y            # x | y: along which coordinate the bins lie (default y)
//           component: x       # x | y: which velocity component is averaged (default x)
//           min: 0             # m, lower end of the bins
//           max: 1.0e-3        # m, upper end
//           bins: 20           # number of bins
//
// Output: postProcessing/<name>/<startTime>/velocityProfile.dat, columns u_0 ... u_{bins-1}
// (m/s); the header gives the bin centres.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace fvp::functionObjects {

class VelocityProfile : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "mean velocity component of the fluid in bins along an axis (channel profiles)";
    }
    VelocityProfile(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    /// The bin means of velocity component `component` over the fluid particles, binned by
    /// coordinate `axis` in [lo, hi) (NaN for an empty bin).
    static std::vector<double> profile(std::span<const Vector> position,
                                       std::span<const Vector> velocity,
                                       std::span<const std::int32_t> type, int axis, int component,
                                       double lo, double hi, long bins);

protected:
    void execute(const RunState& state) override;

private:
    int axis_ = 1, component_ = 0;
    double min_ = 0.0, max_ = 0.0; ///< m
    long bins_ = 1;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
