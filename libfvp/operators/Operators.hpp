// The FVP operators as loops over a neighbour list: they own the iteration, the particle-type
// rules and the OpenMP policy; the physics of each pair is in PairTerms.hpp.
//
// Description (METHOD §2.2, §3, §4.2; equations in PairTerms.hpp)
//   Every loop evaluates particle i from its own neighbours, in the neighbour list's ascending j
//   order, with no reduction across particles: results are bitwise identical for any number of
//   OpenMP threads. A pair (i, j) contributes only when both types enter the loop's Sum
//   (ParticleType.hpp); a particle whose type does not enter it gets 0.
//
//   | loop                  | sum                 | METHOD          | output          |
//   |-----------------------|---------------------|-----------------|-----------------|
//   | pairWeights           | -                   | §2.1, eq. 11    | w_ij per pair   |
//   | numberDensity         | NumberDensity       | §2.2, eq. 9     | n_i, 1          |
//   | gradient              | Pressure            | §3.1, eq. 12    | grad phi        |
//   | pressureAcceleration  | Pressure            | §3.1, eq. 19    | -grad p / rho   |
//   | divergence            | Pressure            | §3.2            | div u, 1/s      |
//   | laplacian             | chosen by caller    | §3.3, eq. 13    | lap phi         |
//   | ppeCoefficients       | Pressure            | §3.4, eq. 20    | a_ij per pair   |
//   | ppeOperator           | Pressure            | §3.4, eq. 18    | div(grad p/rho) |
//   | viscousCoefficients   | Viscous(wall_slip)  | §3.5, §4.3      | c_ij per pair   |
//   | viscousTerm           | Viscous(wall_slip)  | §3.5, eq. 15    | div(mu grad u)  |
//   | numberDensityRate     | NumberDensity       | §4.2 (HS)       | Dn/Dt, 1/s      |
//
//   Per-pair arrays (weights, a_ij, c_ij) are aligned with NeighbourList::indices(). Densities
//   of wall, dummy and plate particles are the caller's: METHOD §0 gives them rho_l.
//
// Usage
//     NeighbourList nl;  nl.build(cells, x, kernel.cutoff());   // distances and separations on
//     std::vector<double> w(nl.totalPairs());  ops::pairWeights(kernel, nl, w);
//     const Stencil st(nl, w, typeField);
//     const OperatorCoefficients c = operatorCoefficients(kernel, LaplacianNormalisation::Paper);
//     ops::numberDensity(st, n);
//     ops::pressureAcceleration(st, c, GradientForm::Pmin, GradientDensity::Pair, p, rho, a);
//
// Reference: S. Zhang et al., J. Comput. Phys. 228 (2009) 2552-2565, eqs. 8-20.
#pragma once

#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/util/Types.hpp"
#include "libfvp/operators/OperatorOptions.hpp"
#include "libfvp/operators/PairTerms.hpp"
#include "libfvp/particles/ParticleType.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fvp {

class Kernel;

/// What the loops read about the particle cloud: the neighbour list (with distances and
/// separations stored), the kernel weight of every stored pair, and the particle types. All
/// borrowed: the owner keeps them alive and unchanged while the Stencil is used.
class Stencil {
public:
    /// `weights` aligned with neighbours.indices(); `types` holds ParticleType codes, one per
    /// particle, or is empty (every particle fluid); `inverseDistances` the pairs' 1/r as
    /// ops::inverseDistances gives them, or empty (the loops divide). Throws InternalError on
    /// size mismatches or a list built without distances or separations.
    Stencil(const NeighbourList& neighbours, std::span<const double> weights,
            std::span<const std::int32_t> types = {},
            std::span<const double> inverseDistances = {});

    const NeighbourList& neighbours() const { return *neighbours_; }
    std::span<const double> weights() const { return weights_; }
    std::span<const std::int32_t> types() const { return types_; }
    std::span<const double> inverseDistances() const { return inverseDistances_; }
    Label size() const { return neighbours_->size(); }

    /// True when particle i enters the sum s.
    bool enters(Sum s, Label i) const {
        return types_.empty() ? fvp::enters(s, ParticleType::Fluid)
                              : fvp::enters(s, types_[static_cast<std::size_t>(i)]);
    }

private:
    const NeighbourList* neighbours_;          ///< borrowed
    std::span<const double> weights_;          ///< borrowed, 1
    std::span<const std::int32_t> types_;      ///< borrowed
    std::span<const double> inverseDistances_; ///< borrowed, 1/m (empty: not cached)
};

/// What a gradient loop did besides its result.
struct GradientStats {
    /// Particles where `corrected` fell back to `diff` (lambda_min(B_i) < 0.2 n0/d); 0 for the
    /// other forms.
    Label fallbacks = 0;
};

namespace ops {

/// w_ij = kernel.weight(r_ij) for every stored pair of `neighbours` (built with distances).
/// `w` has neighbours.totalPairs() entries.
void pairWeights(const Kernel& kernel, const NeighbourList& neighbours, std::span<double> w);
/// The same with the caller's scratch space (one Label per particle; its capacity is reused).
void pairWeights(const Kernel& kernel, const NeighbourList& neighbours, std::span<double> w,
                 std::vector<Label>& cursor);

/// 1/r_ij of every stored pair, 0 for a coincident one (pair::inverseDistance with the
/// threshold of `c`): the division the operator loops would do, once per neighbour list.
void inverseDistances(const NeighbourList& neighbours, const OperatorCoefficients& c,
                      std::span<double> invR);

/// Number density n_i = sum_j w_ij (eq. 9; all active types, dummy included).
void numberDensity(const Stencil& s, std::span<double> n);

/// Gradient <grad phi>_i of a scalar field in the form `form` (§3.1, §12). [phi]/m.
GradientStats gradient(const Stencil& s, const OperatorCoefficients& c, GradientForm form,
                       std::span<const double> phi, std::span<Vector> grad);

/// Pressure acceleration a^p_i = -(grad p)_i weighted by 2/(rho_i + rho_j) (`pair`, eq. 19) or
/// 1/rho_i (`own`) inside the sum, in the form `form` (§3.1). p in Pa, rho in kg/m^3, a in
/// m/s^2.
GradientStats pressureAcceleration(const Stencil& s, const OperatorCoefficients& c,
                                   GradientForm form, GradientDensity density,
                                   std::span<const double> p, std::span<const double> rho,
                                   std::span<Vector> a);

/// Divergence <div u>_i (§3.2): wall and plate particles contribute their prescribed u.
void divergence(const Stencil& s, const OperatorCoefficients& c, std::span<const Vector> u,
                std::span<double> div);

/// Laplacian <lap phi>_i = c.laplacian sum_j (phi_j - phi_i) w/rbar (eq. 13) over the
/// particles of `set`. [phi]/m^2.
void laplacian(const Stencil& s, const OperatorCoefficients& c, Sum set,
               std::span<const double> phi, std::span<double> lap);

/// PPE pair coefficients a_ij (eq. 20) per stored pair, m/kg; 0 where i or j is not in the
/// PPE sum. a_ij = a_ji.
void ppeCoefficients(const Stencil& s, const OperatorCoefficients& c, std::span<const double> rho,
                     std::span<double> a);

/// Multiphase PPE operator <div(rho^-1 grad p)>_i = sum_j a_ij (p_j - p_i) (eqs. 18-20),
/// 1/s^2 for p in Pa.
void ppeOperator(const Stencil& s, const OperatorCoefficients& c, std::span<const double> rho,
                 std::span<const double> p, std::span<double> out);

/// Viscous pair coefficients c_ij = c.laplacian mu_ij w/rbar (§4.3) per stored pair,
/// Pa s/m^2; 0 where i or j is not in the viscous sum of `slip`. c_ij = c_ji.
void viscousCoefficients(const Stencil& s, const OperatorCoefficients& c, WallSlip slip,
                         std::span<const double> mu, std::span<double> cij);

/// Viscous term <div(mu grad u)>_i = sum_j c_ij (u_j - u_i) (§3.5), N/m^3 for mu in Pa s.
void viscousTerm(const Stencil& s, const OperatorCoefficients& c, WallSlip slip,
                 std::span<const double> mu, std::span<const Vector> u, std::span<Vector> out);

/// The same from the coefficients viscousCoefficients() wrote for this stencil (bitwise the
/// same sums, without evaluating them again).
void viscousTerm(const Stencil& s, std::span<const double> cij, std::span<const Vector> u,
                 std::span<Vector> out);

/// Rate of the number density Dn_i/Dt = sum_j dw/dr(r_ij) (u_j - u_i) . e_ij (HS source,
/// §4.2), with Kernel::derivative's guard max(r, 1.2 R). 1/s.
void numberDensityRate(const Stencil& s, const Kernel& kernel, const OperatorCoefficients& c,
                       std::span<const Vector> u, std::span<double> rate);

} // namespace ops

} // namespace fvp
