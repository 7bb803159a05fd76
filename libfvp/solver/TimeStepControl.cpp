#include "libfvp/solver/TimeStepControl.hpp"

#include <algorithm>

namespace fvp {

void CflController::start(double dt, double rate) {
    deltaT_ = std::min(dt, maxDeltaT_);
    quietSteps_ = 0;
    limitedBy_ = "initial";
    while (rate * deltaT_ >= courant_) {
        deltaT_ *= 0.5;
        limitedBy_ = "courant";
    }
}

void CflController::update(double rate) {
    if (rate * deltaT_ >= courant_) {
        while (rate * deltaT_ >= courant_)
            deltaT_ *= 0.5;
        quietSteps_ = 0;
        limitedBy_ = "courant";
    } else if (deltaT_ < maxDeltaT_ && rate * 2.0 * deltaT_ < 0.5 * courant_) {
        if (++quietSteps_ >= recoverySteps_) {
            deltaT_ = std::min(2.0 * deltaT_, maxDeltaT_);
            quietSteps_ = 0;
            limitedBy_ = "recovery";
        }
    } else {
        quietSteps_ = 0;
        if (deltaT_ >= maxDeltaT_)
            limitedBy_ = "maxDeltaT";
    }
}

void CflController::restore(double dt, long quietSteps, std::string limitedBy) {
    deltaT_ = dt;
    quietSteps_ = quietSteps;
    limitedBy_ = std::move(limitedBy);
}

} // namespace fvp
