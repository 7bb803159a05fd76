// The FVP operators on one particle pair: pure functions of that pair's geometry and values,
// unaware of neighbour lists (STYLE §3.6). The loops in Operators.hpp sum them and apply the
// prefactors held by OperatorCoefficients.
//
// Description (METHOD §2-3, §4.2; [Z09] eqs. 8, 12, 13, 19, 20)
//   For a pair i -> j with r_ij = x_j - x_i, r = |r_ij|, e = r_ij / r, w = w(r) and
//   rbar = max(r, R), the operators of particle i are (sums over j in N_i, the type rules of
//   ParticleType.hpp):
//
//   gradient, diff/pmin  <grad phi>_i = (S R)/(V n0) sum (phi_j - phi^_i) (w / rbar) e
//                        phi^_i = phi_i (diff) or min(phi_i, min_j phi_j) (pmin)      §3.1(b,c)
//   gradient, literal    <grad phi>_i = S/(V n0) sum [phi_j + (phi_j - phi_i) R/rbar] w e  §3.1(a)
//   gradient, corrected  <grad phi>_i = B_i^-1 sum (phi_j - phi_i) (w / rbar) e,
//                        B_i = sum (w r / rbar) e (x) e                                §12
//   divergence           <div u>_i   = (S R)/(V n0) sum (u_j - u_i) . e  w / rbar      §3.2
//   Laplacian            <lap phi>_i = kappa_L S/(V n0) sum (phi_j - phi_i) w / rbar   §3.3
//   PPE                  a_ij = kappa_L S/(V n0) 2/(rho_i + rho_j) w / rbar,
//                        <div(grad p / rho)>_i = sum a_ij (p_j - p_i)                  §3.4
//   viscous              c_ij = kappa_L S/(V n0) mu_ij w / rbar,
//                        mu_ij = 2 mu_i mu_j / (mu_i + mu_j),
//                        <div(mu grad u)>_i = sum c_ij (u_j - u_i)                     §3.5
//   HS rate              Dn_i/Dt = sum dw/dr(r) e . (u_j - u_i)                        §4.2
//
//   S R / V = d, so (S R)/(V n0) = d / n0. B_i = (n0/d) I on a lattice, so `corrected` equals
//   `diff` there. B_i carries the factor r / rbar (= 1 unless the r < R guard acts, METHOD's
//   B_i = sum w e (x) e) so that the corrected gradient stays exact for linear fields even for
//   pairs closer than R [ours].
//
//   Coincident pairs (r < 1e-12 dl) have no direction: e = 0, so they drop out of every vector
//   sum, while scalar sums (n_i, Laplacian, PPE, viscous) count them with w = w_max (§2.1).
#pragma once

#include "libcore/util/Types.hpp"
#include "libfvp/operators/OperatorOptions.hpp"

#include <Eigen/Core>

namespace fvp {

class Kernel;

/// d x d matrix (the correction matrix B_i of the `corrected` gradient).
using CorrectionMatrix = Eigen::Matrix<double, dim, dim>;

/// Prefactors of the operators for one kernel and Laplacian normalisation.
struct OperatorCoefficients {
    double radius = 0.0;        ///< R: rbar = max(r, R), m
    double invRadius = 0.0;     ///< 1 / R, 1/m
    double coincident = 0.0;    ///< pairs closer than this have no direction (1e-12 dl), m
    double n0 = 0.0;            ///< lattice number density, 1
    double gradient = 0.0;      ///< S R / (V n0) = d / n0 (gradient, divergence), 1
    double surface = 0.0;       ///< S / (V n0) (paper_literal gradient), 1/m
    double kappaL = 1.0;        ///< Laplacian calibration kappa_L, 1
    double laplacian = 0.0;     ///< kappa_L S / (V n0) (Laplacian, PPE, viscous), 1/m
    double minEigenvalue = 0.0; ///< corrected gradient falls back to diff below 0.2 n0 / d, 1
};

/// The prefactors for `kernel` (its control volume and lattice n0, kappa_L) and `norm`.
OperatorCoefficients operatorCoefficients(const Kernel& kernel, LaplacianNormalisation norm);

/// The geometry of one pair i -> j, all the operators need.
struct PairGeometry {
    Vector e = Vector::Zero(); ///< unit vector from i to j; zero for a coincident pair
    double r = 0.0;            ///< distance, m
    double rbar = 0.0;         ///< max(r, R), m
    double w = 0.0;            ///< kernel weight w(r), 1
    double wOverR = 0.0;       ///< w / rbar, 1/m
};

/// Geometry of a pair from its separation r_ij = x_j - x_i (m), distance r = |r_ij| (m) and
/// weight w(r).
/// 1 / r of a pair, 0 for a coincident pair (no direction), 1/m.
inline double inverseDistance(double r, const OperatorCoefficients& c) {
    return r > c.coincident ? 1.0 / r : 0.0;
}

/// The same from the pair's inverseDistance(r, c), computed once per neighbour list
/// (ops::inverseDistances): the loops are bound by memory and divisions.
inline PairGeometry pairGeometry(const Vector& rij, double r, double w, double invR,
                                 const OperatorCoefficients& c) {
    PairGeometry g;
    g.r = r;
    g.w = w;
    // 1/rbar is 1/r except inside the guard, where it is the constant 1/R.
    const bool guarded = r <= c.radius;
    g.rbar = guarded ? c.radius : r;
    g.wOverR = w * (guarded ? c.invRadius : invR);
    g.e = invR * rij;
    return g;
}

inline PairGeometry pairGeometry(const Vector& rij, double r, double w,
                                 const OperatorCoefficients& c) {
    return pairGeometry(rij, r, w, inverseDistance(r, c), c);
}

namespace pair {

/// Density weight 2 / (rho_i + rho_j) of eqs. 19-20 (kg/m^3 in, m^3/kg out).
inline double densityWeight(double rhoI, double rhoJ) {
    return 2.0 / (rhoI + rhoJ);
}

/// Harmonic mean 2 a b / (a + b) (pair viscosity mu_ij of §3.5); 0 when a + b = 0.
inline double harmonicMean(double a, double b) {
    const double s = a + b;
    return s > 0.0 ? 2.0 * a * b / s : 0.0;
}

/// diff / pmin / corrected gradient term (phi_j - phiRef) (w / rbar) e, phiRef = phi_i or
/// phi^_i. Times c.gradient (diff, pmin) or B_i^-1 (corrected). [phi]/m.
inline Vector gradient(const PairGeometry& g, double phiJ, double phiRef) {
    return ((phiJ - phiRef) * g.wOverR) * g.e;
}

/// paper_literal gradient term [phi_j + (phi_j - phi_i) R / rbar] w e. Times c.surface.
inline Vector gradientLiteral(const PairGeometry& g, double phiI, double phiJ, double radius) {
    return (phiJ * g.w + (phiJ - phiI) * radius * g.wOverR) * g.e;
}

/// Correction-matrix term (w r / rbar) e (x) e of B_i (corrected gradient), 1.
inline CorrectionMatrix correctionMatrix(const PairGeometry& g) {
    return (g.wOverR * g.r) * (g.e * g.e.transpose());
}

/// Divergence term (u_j - u_i) . e  w / rbar. Times c.gradient. [u]/m.
inline double divergence(const PairGeometry& g, const Vector& uI, const Vector& uJ) {
    return (uJ - uI).dot(g.e) * g.wOverR;
}

/// Laplacian term (phi_j - phi_i) w / rbar. Times c.laplacian. [phi]/m.
inline double laplacian(const PairGeometry& g, double phiI, double phiJ) {
    return (phiJ - phiI) * g.wOverR;
}

/// A pair mean f(a_i, a_j) seen from particle i: f(a_i, a_i) is kept, so that the pairs with
/// a_j == a_i (most of them: one fluid, one viscosity) skip the division. Bitwise f(a_i, a_j).
template <double (*Mean)(double, double)> class RowMean {
public:
    explicit RowMean(double ai) : ai_(ai), self_(Mean(ai, ai)) {}
    double operator()(double aj) const { return aj == ai_ ? self_ : Mean(ai_, aj); }

private:
    double ai_;
    double self_;
};

/// 2 / (rho_i + rho_j) from particle i.
using RowDensityWeight = RowMean<densityWeight>;
/// mu_ij from particle i.
using RowHarmonicMean = RowMean<harmonicMean>;

/// PPE pair coefficient a_ij = kappa_L S/(V n0) 2/(rho_i + rho_j) w/rbar (eq. 20) from the
/// pair's density weight 2/(rho_i + rho_j), m/kg.
inline double ppeCoefficientOf(const OperatorCoefficients& c, const PairGeometry& g,
                               double densityWeight) {
    return c.laplacian * densityWeight * g.wOverR;
}

/// PPE pair coefficient a_ij = kappa_L S/(V n0) 2/(rho_i + rho_j) w/rbar (eq. 20), m/kg.
/// Symmetric in i and j.
inline double ppeCoefficient(const OperatorCoefficients& c, const PairGeometry& g, double rhoI,
                             double rhoJ) {
    return ppeCoefficientOf(c, g, densityWeight(rhoI, rhoJ));
}

/// Viscous pair coefficient c_ij = kappa_L S/(V n0) mu_ij w/rbar from the pair viscosity
/// mu_ij, Pa s / m^2.
inline double viscousCoefficientOf(const OperatorCoefficients& c, const PairGeometry& g,
                                   double muIJ) {
    return c.laplacian * muIJ * g.wOverR;
}

/// Viscous pair coefficient c_ij = kappa_L S/(V n0) mu_ij w/rbar (§3.5, §4.3), Pa s / m^2.
/// Symmetric in i and j.
inline double viscousCoefficient(const OperatorCoefficients& c, const PairGeometry& g, double muI,
                                 double muJ) {
    return viscousCoefficientOf(c, g, harmonicMean(muI, muJ));
}

/// HS number-density rate term dw/dr (u_j - u_i) . e (§4.2), 1/s; dwdr = Kernel::derivative(r).
inline double numberDensityRate(const PairGeometry& g, double dwdr, const Vector& uI,
                                const Vector& uJ) {
    return dwdr * (uJ - uI).dot(g.e);
}

} // namespace pair

} // namespace fvp
