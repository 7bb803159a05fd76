// The passively moving solid (PMS) projection of METHOD §9 ([Z09] eqs. 33-38, clean form): the
// velocities u_i** that the FVP stage gave the N particles of a rigid body, each of mass m, are
// projected on the rigid motions u = u_c + omega x q.
//
//   translation (eq. 33)   u_c** = (1/N) sum_i u_i**                      (momentum / mass)
//   rotation               omega** = (1/I) sum_i m q_i x u_i**             (direct, default)
//                          omega** = omega^n + (1/I) sum_i m q_i x (u_i** - u_i^n)  (incremental,
//                                    eq. 34; identical when u^n is the rigid field of omega^n)
//   inertia (eq. 35)       particles:     I = sum_i m |q_i|^2   (consistent with the projection)
//                          particlesCell: I = sum_i m (|q_i|^2 + dl^2/6)
//                          disc:          I = M D^2 / 8
//   lever arms             q_i = Rot(theta^n) q_i^0, q_i^0 the body-frame offsets stored at the
//                          start, so rigidity never drifts (METHOD §9 item 4)
//   rigid field            r_i = r_c + Rot(theta) q_i^0,  u_i = u_c + omega x (r_i - r_c),
//                          omega x q = omega (-q_y, q_x) in 2D
//
// With the `particles` inertia the projection conserves the linear and the angular momentum of
// the body's particles about r_c exactly (the rigid field has the same sum m u and sum m q x u);
// the other two change the angular momentum by the ratio of the inertias.
//
// Reference: S. Zhang et al., J. Comput. Phys. 228 (2009) 2552, §2.3; Koshizuka, Nobe & Oka,
// Int. J. Numer. Meth. Fluids 26 (1998) 751.
#pragma once

#include "libcore/util/Types.hpp"

#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace fvp::coupling {

enum class InertiaModel { Particles, ParticlesCell, Disc };
enum class OmegaForm { Direct, Incremental };

InertiaModel parseInertiaModel(const std::string& word);
OmegaForm parseOmegaForm(const std::string& word);
std::vector<std::string> inertiaModelNames();
std::vector<std::string> omegaFormNames();

/// Rot(theta) q, anticlockwise.
inline Vector rotate(double theta, const Vector& q) {
    const double c = std::cos(theta), s = std::sin(theta);
    return Vector(c * q.x() - s * q.y(), s * q.x() + c * q.y());
}

/// omega x q in 2D (omega along +z).
inline Vector crossOmega(double omega, const Vector& q) {
    return Vector(-omega * q.y(), omega * q.x());
}

/// q x u in 2D (the z component).
inline double cross(const Vector& q, const Vector& u) {
    return q.x() * u.y() - q.y() * u.x();
}

/// Moment of inertia per unit length (kg m) of a body of `count` particles of mass m (kg/m)
/// with body-frame offsets q0 (m), diameter D (m), particle spacing dl (m).
double bodyInertia(InertiaModel model, std::span<const Vector> q0, double particleMass,
                   double diameter, double spacing);

struct RigidVelocity {
    Vector velocity = Vector::Zero(); ///< u_c, m/s
    double omega = 0.0;               ///< rad/s
};

/// The projection of the velocities u (m/s) of particles with lever arms q (m) on the rigid
/// motions of a body with equal particle masses m and inertia I. For the incremental form,
/// uStart are the particles' velocities at the start of the step and omegaStart the body's.
RigidVelocity projectRigid(std::span<const Vector> q, std::span<const Vector> u,
                           double particleMass, double inertia, OmegaForm form,
                           std::span<const Vector> uStart = {}, double omegaStart = 0.0);

} // namespace fvp::coupling
