// overlapStats: penetration between bodies and of bodies into walls, relative to the diameter
// (the paper's criterion: below 1 % of D with alpha_tm = 300, METHOD §10.5).
//
// Description
//   delta/D with delta the contact overlap and D the smaller diameter of a pair (a body's own
//   for a wall). Columns:
//     maxStep        max delta/D over every contact and DEM sub-step of the last driver step
//     max, mean      over the contacts after the last sub-step (pairs and walls together)
//     maxPair, meanPair, maxWall, meanWall   the same split by kind (0 without contacts)
//     contacts       number of contacts after the last sub-step
//     maxSinceStart  running maximum of maxStep since the run started
//
// Usage (system/controlDict.yaml)
//     functions:
//       overlap: { type: overlapStats }
//
// Output: postProcessing/<name>/<startTime>/overlapStats.dat
//
// Runs only while a solver runs: fvpPostProcess refuses it on saved times and says why
// (savedTimesLimitation() below).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>

namespace fvp::dem {

class OverlapStats : public FunctionObject {
public:
    static ParameterSchema schema() { return ParameterSchema("overlapStats"); }
    static std::string description() {
        return "max and mean contact overlap relative to D (pairs and walls)";
    }
    OverlapStats(const ModelChoice& choice, const FunctionObjectContext& context);

    std::string savedTimesLimitation() const override {
        return "maxStep and maxSinceStart are maxima over every DEM sub-step, and the contact "
               "list is built while the solver steps; the state files hold neither";
    }

protected:
    void execute(const RunState& state) override;

private:
    double maxSinceStart_ = 0.0;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::dem
