// constant/couplingProperties.yaml: how the fluid and the rigid bodies are coupled (METHOD
// §7-10.7).
//
// Usage (every entry optional; the defaults are the paper's):
//     collisions: on              # on: DEM contacts, sub-cycled K = ceil(dt_FVP/dt_DEM) times per
//                                 #     fluid step; off: the paper's runs "without DEM" (bodies
//                                 #     meet only through the FVP pressure of their particles)
//     wallGuard: true             # [ours] collisions off: a body whose particle went behind a
//                                 #     wall row is moved back rigidly (dl/2 in front of it)
//     pms:
//       inertia: particles        # particles | particlesCell | disc              (METHOD §9.3)
//       omega: direct             # direct | incremental (eq. 34)                  (METHOD §9.2)
//       solidVelocity: rigid      # rigid: u_c + omega x q | secant: (r^{n+1} - r^n)/dt (eq. 38)
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcoupling/pms/RigidProjection.hpp"

#include <iosfwd>

namespace fvp {
class Case;
}

namespace fvp::coupling {

struct CouplingSettings {
    bool collisions = true;
    bool wallGuard = true; ///< collisions off: bodies put back in front of the wall rows
    InertiaModel inertia = InertiaModel::Particles;
    OmegaForm omega = OmegaForm::Direct;
    bool secantVelocity = false;
    ParameterValues values;

    static ParameterSchema schema();
    static CouplingSettings fromValues(ParameterValues values);
    /// Read constant/couplingProperties.yaml (all defaults when the file does not exist).
    static CouplingSettings read(const Case& c);
};

} // namespace fvp::coupling
