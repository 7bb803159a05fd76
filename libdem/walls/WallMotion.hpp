// Prescribed motion of a DEM wall segment, one Factory family "demWallMotion" (METHOD §10.6).
// The wall's `type:` in constant/demProperties.yaml names its motion:
//
//   fixed       present and at rest for ever (tank walls)
//   removeAt    present and at rest until `time`, then gone (the paper's plate removed at t = 0)
//   translate   at rest until `startTime`, then moving with `velocity` (the plate pulled up at
//               2 m/s, METHOD §5.4)
//
// A motion is a pure function of time, so a restart continues it exactly. The solver evaluates
// presence and velocity a hair (1e-6 DEM steps) after the time asked for, so that an event
// reached within rounding counts as passed.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libcore/util/Types.hpp"

#include <string>

namespace fvp::dem {

class WallMotion {
public:
    static std::string familyName() { return "demWallMotion"; }
    static std::string familyDescription() {
        return "prescribed motion of DEM wall segments (walls in constant/demProperties.yaml)";
    }
    using Factory = fvp::Factory<WallMotion>;

    virtual ~WallMotion() = default;

    /// Whether the wall exists at time t.
    virtual bool present(double) const { return true; }
    /// Displacement from the reference position at time t (m).
    virtual Vector displacement(double) const { return Vector::Zero(); }
    /// Velocity at time t (m/s).
    virtual Vector velocity(double) const { return Vector::Zero(); }
    /// First time > t at which presence or velocity change (great if none).
    virtual double nextEvent(double) const { return great; }
    /// One line for the log.
    virtual std::string summary() const = 0;
};

} // namespace fvp::dem
