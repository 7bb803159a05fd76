// Rigid discs of the DEM (METHOD §10, §10.5), stored as a ParticleSet so that restart and VTU
// output are generic: one "particle" per body.
//
// Description
//   2D bodies are discs of diameter D_i with centre r_i, angle theta_i, velocity u_i and angular
//   velocity omega_i (> 0 anticlockwise). Mass and inertia are PER UNIT LENGTH of the cylinder
//   (2D, [Z09] "unit length"): m [kg/m], I [kg m] (= kg m^2 per m). Forces are N/m, torques N
//   (= N m per m). Two mass conventions (bodies.massModel):
//     disc       m = rho pi D^2 / 4                                   (pure DEM, default)
//     particles  m = rho N dl^2, N = #{q in dl Z^2 : |q| < D/2}        (the paper's particle mass,
//                METHOD §9 item 3, §10.5: N = 69 for D = 10 dl, m = 0.1863 kg/m)
//   and two inertia conventions (bodies.inertiaModel):
//     disc       I = m D^2 / 8
//     particles  I = rho dl^2 sum_{q} |q|^2 over the same lattice nodes (METHOD §9 eq. 35;
//                752 dl^2 per unit rho dl^2 for D = 10 dl, i.e. I/m = 10.90 dl^2)
//   Mass and inertia are derived at every start from the body's material density
//   (bodies.density[material]) and diameter, so they are not part of the restart state.
//
// Fields (name, type, unit, restart?):
//   position         vector  m      yes   disc centre r_c
//   velocity         vector  m/s    yes   u_c
//   angle            real    rad    yes   theta (anticlockwise)
//   angularVelocity  real    rad/s  yes   omega
//   diameter         real    m      yes   D
//   bodyId           int64   -      yes   unique label (contact history is keyed by it)
//   material         int32   -      yes   index into bodies.density
//   mass             real    kg/m   no    m per unit length (derived)
//   inertia          real    kg m   no    I per unit length (derived)
//   force            vector  N/m    no    contact force of the last DEM sub-step (write only)
//   torque           real    N      no    contact torque of the last DEM sub-step (write only)
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fvp {
class StateReader;
}

namespace fvp::dem {

/// Field names of the body set (see the table above).
namespace bodyField {
inline constexpr const char* position = field::position;
inline constexpr const char* velocity = field::velocity;
inline constexpr const char* angle = "angle";
inline constexpr const char* angularVelocity = "angularVelocity";
inline constexpr const char* diameter = "diameter";
inline constexpr const char* bodyId = field::bodyId;
inline constexpr const char* material = "material";
inline constexpr const char* mass = "mass";
inline constexpr const char* inertia = "inertia";
inline constexpr const char* force = "force";
inline constexpr const char* torque = "torque";
// Written by the coupled solver (libcoupling CoupledSystem.hpp): the split of the step's forces.
inline constexpr const char* fluidPressureForce = "fluidPressureForce";
inline constexpr const char* fluidViscousForce = "fluidViscousForce";
inline constexpr const char* contactForceMean = "contactForceMean";
inline constexpr const char* gravityForce = "gravityForce";
inline constexpr const char* fluidTorque = "fluidTorque";
inline constexpr const char* contactTorqueMean = "contactTorqueMean";
} // namespace bodyField

/// Prefix of the body set in the state file (0/state.fvp and every written time).
inline constexpr const char* bodiesPrefix = "bodies";

/// References to the fields of a body set, resolved once. Borrowed: valid while the set lives.
struct BodyFields {
    std::vector<Vector>& position;
    std::vector<Vector>& velocity;
    std::vector<double>& angle;
    std::vector<double>& angularVelocity;
    std::vector<double>& diameter;
    std::vector<std::int64_t>& bodyId;
    std::vector<std::int32_t>& material;
    std::vector<double>& mass;
    std::vector<double>& inertia;
    std::vector<Vector>& force;
    std::vector<double>& torque;

    /// Register every body field on `set` (existing fields of the right type are kept) and
    /// return references to them.
    static BodyFields add(ParticleSet& set);
};

/// Mass and inertia conventions (the `bodies:` block of constant/demProperties.yaml).
///
/// Usage:
///     bodies:
///       density: [2700]        # kg/m^3, one entry per material (body field 'material');
//                              # default [2700], the paper's aluminium
///       massModel: disc        # disc | particles
///       inertiaModel: disc     # disc | particles
///       particleSpacing: 1e-3  # m, dl of the 'particles' conventions
class BodyMassModel {
public:
    static ParameterSchema schema();
    explicit BodyMassModel(const ParameterValues& bodies);

    /// m [kg/m] and I [kg m] of a disc of diameter d [m] and density rho [kg/m^3].
    double mass(double d, double rho) const;
    double inertia(double d, double rho) const;

    /// Densities of the materials (kg/m^3).
    const std::vector<double>& densities() const { return density_; }
    std::string describe() const;

private:
    std::vector<double> density_;
    bool particleMass_;
    bool particleInertia_;
    double spacing_;
};

/// Number N of lattice nodes q in dl*Z^2 strictly inside |q| < D/2 (centred on a node) and
/// sum |q|^2 / dl^2 over them (METHOD §13.2: 69 and 752 for D = 10 dl).
struct LatticeDisc {
    long count = 0;
    double sumRadiusSquared = 0.0; ///< in units of dl^2
};
LatticeDisc latticeDisc(double diameter, double spacing);

/// Read the body set from a state file (prefix "bodies"). Required stored fields: position
/// (vector) and diameter (real); optional: velocity (0), angle (0), angularVelocity (0),
/// bodyId (int64 or int32; default the body index), material (int32 or int64; default 0). Any
/// other stored field is kept as an extra field. Errors name the field and the file.
ParticleSet readBodies(const StateReader& state);

} // namespace fvp::dem
