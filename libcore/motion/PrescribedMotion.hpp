// Prescribed motion of walls and boundary particles, one Factory family "prescribedMotion"
// (METHOD §10.6, §5.4). It lives in libcore so that DEM and FVP share the same motions: the plate
// of the dam break is both a DEM wall and a group of FVP plate particles, and both must move
// identically.
//
// Who uses it
//   DEM walls              constant/demProperties.yaml `walls:`: the wall's `type:` names its
//                          motion, beside the segment (libdem/walls/Wall.hpp)
//                              walls:
//                                plate: { type: removeAt, start: [0.06, 0], end: [0.06, 0.26],
//                                         removeAt: { time: 0 } }
//   FVP boundary groups    constant/fvpProperties.yaml `motion:`: one entry per moving wall,
//                          dummy or plate group, named after the particleGen group
//                          (libfvp/solver/FvpSettings.hpp); groups not listed are fixed
//                              motion:
//                                plate: { type: removeAt, removeAt: { time: 0 } }
//   The plate of the dam break is both: give it the same motion in both files.
//
// Motions (libcore/motion/, registered in libcore/registerCoreModels.cpp; `fvpInfo
// prescribedMotion` lists them)
//   fixed       present and at rest for ever (tank walls)
//   removeAt    present and at rest until `time`, then gone (the paper's plate removed at t = 0)
//   translate   at rest until `startTime`, then moving with `velocity` (the plate pulled up at
//               2 m/s, METHOD §5.4)
//
// A motion is a pure function of time, so a restart continues it exactly, and two users of the
// same block (a DEM wall and an FVP group) see the same displacement and velocity. The DEM solver
// evaluates presence and velocity a hair (1e-6 DEM steps) after the time asked for, so that an
// event reached within rounding counts as passed; nextEvent() lets a solver land a step on it.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libcore/util/Types.hpp"

#include <string>

namespace fvp {

class PrescribedMotion {
public:
    static std::string familyName() { return "prescribedMotion"; }
    static std::string familyDescription() {
        return "prescribed motion of walls and boundary particles (DEM walls, FVP wall/plate "
               "groups)";
    }
    using Factory = fvp::Factory<PrescribedMotion>;

    virtual ~PrescribedMotion() = default;

    /// Whether the wall (or particle group) exists at time t.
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

} // namespace fvp
