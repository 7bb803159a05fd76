// The physics of one contact as small pure functions (STYLE §3.6): no loops, no bodies, no
// neighbour lists. The contact models (normal/, damping/, tangential/) are thin wrappers that
// hold the coefficients and call these; unit tests call them directly.
//
// References: METHOD §10.3–10.5 and [Z09] eqs. 22–28, 32; Cundall & Strack (1979); K.L. Johnson,
// Contact Mechanics (1985) §4.2 (Hertz).
#pragma once

#include "libdem/contact/ContactGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvp::dem::kernel {

/// Incremental normal spring [Z09 eq. 22]: e_n += k_n Delta xi with Delta xi = v_n Delta t f
/// (f = touchFraction). Returns the new e_n (N/m).
inline double incrementalSpring(double kn, const ContactGeometry& g, double en) {
    return en + kn * g.normalVelocity * g.timeStep * g.touchFraction;
}

/// Linear spring on the overlap: F = k_n delta (METHOD §10.4 option `overlap`).
inline double linearSpring(double kn, const ContactGeometry& g) {
    return kn * g.overlap;
}

/// Hertz with effective radius, F = (4/3) E* sqrt(R*) delta^{3/2} / depth, and its stiffness
/// dF/d(delta) = 2 E* sqrt(R* delta) / depth.
inline NormalResponse hertz(double effectiveModulus, double depth, const ContactGeometry& g) {
    const double d = std::max(g.overlap, 0.0);
    const double root = std::sqrt(g.effectiveRadius * d);
    return NormalResponse{(4.0 / 3.0) * effectiveModulus * root * d / depth,
                          2.0 * effectiveModulus * root / depth};
}

/// Stiffness from the number of DEM steps per natural period [Z09 eq. 32 inverted]:
/// k_n = m (2 pi / (alpha_t Delta t))^2.
inline double stiffnessFromStepsPerPeriod(double mass, double stepsPerPeriod, double dt) {
    const double omega = 2.0 * std::numbers::pi / (stepsPerPeriod * dt);
    return mass * omega * omega;
}

/// Shear stiffness from the normal one [Z09 eq. 27]: k_s = k_n / (2 (1 + nu)).
inline double shearStiffness(double kn, double poissonRatio) {
    return kn / (2.0 * (1.0 + poissonRatio));
}

/// Normal dashpot from alpha_cn [Z09 eq. 26]: c_n = alpha_cn 2 sqrt(m k_n).
inline double viscousFromAlpha(double alphaCn, double mass, double kn) {
    return alphaCn * 2.0 * std::sqrt(mass * kn);
}

/// Tangential dashpot from the normal one [Z09 eq. 28]: c_s = c_n / sqrt(2 (1 + nu)).
inline double shearDamping(double cn, double poissonRatio) {
    return cn / std::sqrt(2.0 * (1.0 + poissonRatio));
}

/// Damping ratio of a linear spring-dashpot with restitution e (contact ending at zero overlap):
/// zeta = -ln e / sqrt(pi^2 + ln^2 e).
inline double dampingRatioFromRestitution(double e) {
    const double l = std::log(e);
    return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

/// Critical-damping fraction zeta to a dashpot: c = 2 zeta sqrt(m_eff k).
inline double dashpot(double zeta, double effectiveMass, double k) {
    return 2.0 * zeta * std::sqrt(effectiveMass * k);
}

/// Incremental tangential spring with Coulomb slider [Z09 eqs. 23, 25; METHOD §10.4]:
///     e_s += k_s Delta eta (Delta eta = v_t Delta t f);  d_s = c_s Delta eta / Delta t
///     |e_s| > mu e_n:  e_s = mu e_n sign(e_s), F_eta = e_s   (no dashpot while sliding, and
///                      the history itself is capped: Cundall & Strack 1979)
///     else:            F_eta = e_s + d_s
/// `normalElastic` is e_n (the elastic part of the normal force, > 0).
inline TangentialResult incrementalCoulomb(double ks, double cs, double mu, double normalElastic,
                                           const ContactGeometry& g, double es) {
    es += ks * g.tangentialVelocity * g.timeStep * g.touchFraction;
    const double cap = mu * normalElastic;
    if (std::abs(es) > cap) {
        es = std::copysign(cap, es);
        return TangentialResult{es, es, true};
    }
    return TangentialResult{es + cs * g.touchFraction * g.tangentialVelocity, es, false};
}

} // namespace fvp::dem::kernel
