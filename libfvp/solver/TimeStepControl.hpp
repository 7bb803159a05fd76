// The CFL control of the FVP step (eq. 21, METHOD §6.2 [Z09; recovery ours]):
//
//   C(dt) = dt * rate,   rate = max_{i, j in N_i} |u_ij . e_ij| / rbar_ij
//   over pairs with a moving particle (fluid, solid, plate); optionally also
//   rate >= epsilon max|u| / (advection dl) so that max|u| dt < advection dl.
//
//   1. while C(dt) >= epsilon: dt <- dt / 2                                     (halving)
//   2. after `recoverySteps` consecutive steps with C(2 dt) < epsilon / 2:
//      dt <- min(2 dt, maxDeltaT)                                              (recovery)
//
// The controller's dt is part of the state (a restart continues it); the driver may take a
// shorter step (write times, motion events) without changing it.
#pragma once

#include <string>

namespace fvp {

class CflController {
public:
    CflController(double courant, long recoverySteps, double maxDeltaT)
        : courant_(courant), recoverySteps_(recoverySteps), maxDeltaT_(maxDeltaT),
          deltaT_(maxDeltaT) {}

    /// Start from `dt` (<= maxDeltaT) and halve it until C < epsilon for `rate` (1/s).
    void start(double dt, double rate);
    /// After a step: halve, count a quiet step, or recover, for the rate at its end (1/s).
    void update(double rate);
    /// Restore (restart).
    void restore(double dt, long quietSteps, std::string limitedBy);

    double deltaT() const { return deltaT_; }
    long quietSteps() const { return quietSteps_; }
    /// What set deltaT(): "initial", "courant", "recovery" or "maxDeltaT".
    const std::string& limitedBy() const { return limitedBy_; }
    double courant() const { return courant_; }

private:
    double courant_;
    long recoverySteps_;
    double maxDeltaT_;
    double deltaT_;
    long quietSteps_ = 0;
    std::string limitedBy_ = "initial";
};

} // namespace fvp
