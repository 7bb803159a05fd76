// Kernel (weight function) of the FVP and MPS operators: the Factory family `fvpKernel`.
//
// Description (METHOD §2, §4.2, §11.1; [Z09] eqs. 9-11)
//   A kernel is a weight w(r) >= 0 of the distance r between two particles, zero from the
//   interaction radius r_e = reOverDl * dl on. Concrete kernels give only its profile on
//   [R, r_e); this base class adds the two guards that every kernel shares:
//
//       w(r)     = profile(rbar),              rbar = max(r, R),       r <  r_e
//                = 0,                                                  r >= r_e
//       dw/dr(r) = profileDerivative(rbar'),   rbar' = max(r, 1.2 R),  r <  r_e
//                = 0,                                                  r >= r_e
//
//   R is the control-volume radius (Dimension.hpp). The first guard (METHOD §2.1) keeps the
//   FVP kernel finite for r < R, where asin(R / r) is undefined: w saturates at
//   w_max = profile(R). The second (METHOD §4.2) is used only by the HS source, because dw/dr of
//   the FVP kernel diverges at r = R.
//
//   Lattice constants (METHOD §2.2, §3.3) are sums over the perfect lattice of spacing dl around
//   one node, never over the particle cloud (boundary particles would bias them):
//       n0      = sum_j w(r_j)
//       lambda  = sum_j r_j^2 w(r_j) / n0                       (MPS Laplacian normalisation)
//       lapX2   = S/(V n0) sum_j x_j^2 w(r_j) / rbar_j          (paper Laplacian of x^2, exact 2)
//       kappaL  = 2 / lapX2                                     (lap_norm: lattice)
//   They depend on r/dl only (up to rounding), so they are resolution independent. The perfect
//   lattice is the square one (METHOD §2.2), or with `lattice: triangular` the equilateral
//   triangular lattice of the same area dl^2 per node (2D; n0 = 3.664963 for fvpAsin at 3.1 dl
//   against 3.659293): choose the lattice of the initial particles, so that their n equals n0.
//   On both, (d/n0) sum_j w e_j e_j^T = I and sum_j w e_j = 0 (the pmin and diff gradients of a
//   linear field are exact); under the pmin repulsion the square lattice is unstable in shear,
//   the triangular one is not (tutorials/fvp/hydrostaticTank/latticeStability.py).
//
// YAML (system/fvpSchemes.yaml)
//     kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1, lattice: square } }
//
// Adding a kernel: derive from Kernel, build its schema() on commonSchema(), implement
// profile() and profileDerivative(), call computeLatticeConstants() at the end of the
// constructor, and register the class in libfvp/registerFvpModels.cpp. The unit tests (tests/fvp)
// iterate the factory's names and test every registered kernel without further changes; a new 3D
// kernel (fvpSolidAngle, METHOD §11.1) is registered only when fvp::dim == 3.
//
// Usage (system/fvpSchemes.yaml)
//     kernel:
//       type: fvpAsin
//       fvpAsin: { reOverDl: 3.1 }
//
//     auto k = KernelFactory::instance().create(params.model("kernel"), dl);
//
// Parameters (every kernel)
//     reOverDl  -   default 3.1, in (1, 10]   interaction radius r_e in units of dl (dimensionless)
//
// References
//   S. Zhang et al., J. Comput. Phys. 228 (2009) 2552-2565 (eqs. 9-11).
//   S. Koshizuka, Y. Oka, Nucl. Sci. Eng. 123 (1996) 421-434 (MPS kernel, n0 and lambda).
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcore/selection/Factory.hpp"
#include "libfvp/Dimension.hpp"

#include <string>

namespace fvp {

/// Constants of a kernel summed over the perfect lattice (METHOD §2.2, §3.3).
struct LatticeConstants {
    Label neighbours = 0;      ///< lattice nodes with r < r_e (28 at 3.1 dl in 2D)
    double n0 = 0.0;           ///< reference number density, 1
    double lambda = 0.0;       ///< MPS lambda = sum r^2 w / n0, m^2
    double laplacianX2 = 0.0;  ///< paper Laplacian (kappa_L = 1) of x^2, 1 (exact value 2)
    double kappaLattice = 0.0; ///< kappa_L of lap_norm = lattice: 2 / laplacianX2, 1
};

class Kernel {
public:
    static std::string familyName() { return "fvpKernel"; }
    static std::string familyDescription() {
        return "weight functions w(r) of the FVP and MPS operators (METHOD §2, §11.1)";
    }

    /// The parameters every kernel reads (reOverDl), under the title of a concrete kernel.
    static ParameterSchema commonSchema(const std::string& title);

    /// Guard of dw/dr: rbar = max(r, derivativeGuard R) (METHOD §4.2).
    static constexpr double derivativeGuard = 1.2;

    /// Read the common parameters of `choice` (its coefficients may be absent: defaults) for
    /// particle spacing `dl` (m, > 0).
    Kernel(const ModelChoice& choice, double dl);
    virtual ~Kernel() = default;
    Kernel(const Kernel&) = delete;
    Kernel& operator=(const Kernel&) = delete;

    /// The registered name of this kernel ("fvpAsin", "mps", ...).
    const std::string& name() const { return name_; }
    /// Interaction radius r_e, m.
    double cutoff() const { return re_; }
    /// r_e / dl, 1.
    double reOverDl() const { return reOverDl_; }
    /// The control volume of a particle (dl, V, R, S).
    const ControlVolume& controlVolume() const { return cv_; }
    /// Particle spacing dl, m.
    double spacing() const { return cv_.spacing; }
    /// Control-volume radius R, m.
    double radius() const { return cv_.radius; }

    /// w(r) with the guard rbar = max(r, R); 0 for r >= r_e. Finite for every r >= 0.
    double weight(double r) const {
        return r < re_ ? profile(r > cv_.radius ? r : cv_.radius) : 0.0;
    }

    /// dw/dr with the guard rbar = max(r, 1.2 R) (HS source only); 0 for r >= r_e. 1/m.
    double derivative(double r) const {
        const double floor = derivativeGuard * cv_.radius;
        return r < re_ ? profileDerivative(r > floor ? r : floor) : 0.0;
    }

    /// w_max = w(0) = profile(R), the saturated weight of a pair closer than R.
    double maxWeight() const { return profile(cv_.radius); }

    /// Lattice constants (n0, lambda, kappa_L). Throws InternalError if the concrete kernel did
    /// not call computeLatticeConstants().
    const LatticeConstants& lattice() const;
    /// n0 of the perfect lattice (METHOD §2.2).
    double n0() const { return lattice().n0; }
    /// Whether the lattice constants are those of the triangular lattice (`lattice`).
    bool triangularLattice() const { return triangular_; }

protected:
    /// The kernel on R <= rbar < r_e.
    virtual double profile(double rbar) const = 0;
    /// d profile / d r on 1.2 R <= rbar < r_e, 1/m.
    virtual double profileDerivative(double rbar) const = 0;

    /// Sum the lattice constants; every concrete constructor calls it last.
    void computeLatticeConstants();

private:
    std::string name_;
    double reOverDl_ = 0.0;   ///< 1
    bool triangular_ = false; ///< lattice: triangular (the lattice constants' lattice)
    double re_ = 0.0;         ///< m
    ControlVolume cv_;
    LatticeConstants lattice_;
    bool latticeReady_ = false;
};

/// The kernel factory: created from the model choice and the particle spacing dl (m).
using KernelFactory = Factory<Kernel, double>;

} // namespace fvp
