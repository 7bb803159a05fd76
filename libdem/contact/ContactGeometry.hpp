// The data one contact law evaluation sees (STYLE §3.6): the geometry and kinematics of ONE
// contact, prepared by the solver, and the contact's history. Kernels never see bodies,
// neighbour lists or cells.
//
// Conventions (METHOD §10.2–10.4): body i ("ii") and body j ("jj", or a wall):
//   n = (r_j - r_i)/|r_j - r_i|  (for a wall: from the disc centre to the closest wall point)
//   t = n rotated by +90 degrees, so n x t = +1
//   overlap   delta = R_i + R_j - |r_j - r_i|   (wall: R_i - distance to the segment), > 0
//   v_n = (u_i - u_j).n                             > 0 while approaching (Delta xi / Delta t)
//   v_t = (u_i - u_j).t + R_i omega_i + R_j omega_j (Delta eta / Delta t; wall: R_j omega_j = 0)
//   Delta xi = v_n Delta t f, Delta eta = v_t Delta t f with f = touchFraction (below)
// A law returns the scalar forces F_xi (normal) and F_eta (tangential); the solver applies
//   on i: F = -F_xi n - F_eta t,  T_i = -R_i F_eta;   on j: +F_xi n + F_eta t,  T_j = -R_j F_eta.
#pragma once

#include "libcore/util/Types.hpp"

namespace fvp::dem {

/// Per-contact history, persistent across DEM steps while the contact lasts (METHOD §10.4).
struct ContactHistory {
    double normal = 0.0;     ///< e_n, N/m: incremental normal spring force (0 if not used)
    double tangential = 0.0; ///< e_s, N/m: incremental tangential spring force
    bool operator==(const ContactHistory&) const = default;
};

/// Geometry and kinematics of one contact at the current DEM step.
struct ContactGeometry {
    double overlap = 0.0;            ///< delta, m (> 0 in contact)
    Vector normal = Vector::Zero();  ///< n, unit, from i towards j / the wall
    Vector tangent = Vector::Zero(); ///< t, n rotated +90 degrees
    double effectiveMass = 0.0;      ///< m_i m_j/(m_i + m_j), wall: m_i; kg/m
    double effectiveRadius = 0.0;    ///< R_i R_j/(R_i + R_j), wall: R_i; m
    double normalVelocity = 0.0;     ///< v_n, m/s (> 0 approaching)
    double tangentialVelocity = 0.0; ///< v_t, m/s
    double timeStep = 0.0;           ///< Delta t_DEM of this step, s
    /// Fraction of this step the bodies were in contact: min(1, delta/(v_n Delta t)) in the
    /// first step of a new contact, else 1. [ours] Increments and dashpots of a new contact act
    /// only for the part of the step after touching, so e_n = k_n delta at first touch; without
    /// it the first increment k_n v_n Delta t also counts the approach before touching, a
    /// random preload that shortens the contact and raises e by several % for zeta >= 0.3 at
    /// alpha_tm = 300 (tests/dem/test_demRestitution.cpp).
    double touchFraction = 1.0;
};

/// Result of a contact law: scalar forces in the contact frame.
struct ContactForce {
    double normal = 0.0;     ///< F_xi, N/m (> 0 repulsive)
    double tangential = 0.0; ///< F_eta, N/m (along +t on j, -t on i)
    bool active = false;     ///< false: the contact ended (history was reset)
    bool sliding = false;    ///< the Coulomb cap was hit
};

/// What a normal spring reports: its elastic force and its stiffness dF/d(delta) (used by
/// damping from a restitution coefficient and by the tangential spring, eq. 27).
struct NormalResponse {
    double elastic = 0.0;   ///< N/m; <= 0 ends the contact (eq. 24)
    double stiffness = 0.0; ///< N/m^2 (per unit length)
};

/// What a tangential law reports.
struct TangentialResult {
    double force = 0.0;   ///< F_eta, N/m
    double history = 0.0; ///< new e_s, N/m
    bool sliding = false; ///< the Coulomb cap was hit
};

} // namespace fvp::dem
