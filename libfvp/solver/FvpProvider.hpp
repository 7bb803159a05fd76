// What the FVP solver module offers to function objects and to the coupling besides its
// ParticleSet: the constants of the discretisation and the force of the fluid on each group
// of boundary particles. Function objects reach it with dynamic_cast from RunState::module
// (`fvpProvider(state, objectName)` below throws a clear InputError when the solver has no
// fluid).
//
// Particle fields of FvpProvider::particles() (names in fvp::field and libfvp::fvpField):
//   position       vector  m      r
//   velocity       vector  m/s    u
//   pressure       real    Pa     p (clipped at 0 if clip_negative, METHOD §4.1)
//   type           int32   -      ParticleType code (ParticleType.hpp)
//   group          int32   -      index into groupNames() for boundary particles, -1 otherwise
//   bodyId         int64   -      owning body of solid particles, -1 otherwise
//   numberDensity  real    1      n_i on the last positions of the step (METHOD §2.2)
//   freeSurface    int32   -      1 where particle i was a Dirichlet (p = 0) particle
//   faceNormal     vector  -      unit normal of a wall/plate particle's face into the fluid,
//                                 written by the generators (zero: derived from the dummies)
#pragma once

#include "libcore/util/Types.hpp"

#include <span>
#include <string>
#include <vector>

namespace fvp {

class ParticleSet;
class SolverModule;
struct RunState;

namespace fvpField {
inline constexpr const char* group = "group";
inline constexpr const char* numberDensity = "numberDensity";
inline constexpr const char* freeSurface = "freeSurface";
inline constexpr const char* faceNormal = "faceNormal";
} // namespace fvpField

/// Constants of the fluid discretisation.
struct FluidConstants {
    double spacing = 0.0;            ///< particle spacing dl, m
    double cutoff = 0.0;             ///< interaction radius r_e, m
    double n0 = 0.0;                 ///< lattice number density, 1
    double density = 0.0;            ///< fluid density rho_l, kg/m^3
    double viscosity = 0.0;          ///< fluid dynamic viscosity mu, Pa s
    Vector gravity = Vector::Zero(); ///< m/s^2
    double particleVolume = 0.0;     ///< V = dl^d, m^d
};

/// Force of the fluid on the particles of one boundary group during the last step, per unit
/// depth in 2D (N/m). pressure: sum over the group's wall/plate particles of p_i dl^(d-1) n_i
/// (n_i from the fluid towards the particle: the load on the wall face); viscous: minus the
/// viscous pair terms the group's particles (dummy included) gave the fluid.
struct BoundaryForce {
    Vector pressure = Vector::Zero();
    Vector viscous = Vector::Zero();
};

class FvpProvider {
public:
    virtual ~FvpProvider() = default;
    virtual const ParticleSet& fluidParticles() const = 0;
    virtual const FluidConstants& fluidConstants() const = 0;
    /// Names of the boundary groups (particleGen generator instances, e.g. "tank.left").
    virtual const std::vector<std::string>& groupNames() const = 0;
    /// One entry per group name, from the last completed step (zero before the first).
    virtual std::span<const BoundaryForce> boundaryForces() const = 0;
};

/// The FVP provider of the running solver; InputError naming `objectName` if it has none.
const FvpProvider& fvpProvider(const RunState& state, const std::string& objectName);

} // namespace fvp
