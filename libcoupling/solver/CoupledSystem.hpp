// The solid–fluid coupling of one fluid step (METHOD §6.3-6.4, §7-10.7; [Z09] §2.3-2.4): an
// FvpSystem whose SOLID particles belong to the rigid bodies of a DemSystem.
//
// One step t^n -> t^{n+1} = t^n + dt:
//   1. FVP stage (FvpSystem::advanceFluid): solid particles are heavy fluid particles
//      (density rho_s of their body's material in the multiphase PPE, eq. 20), so pressure,
//      viscous and gravity forces over dt are in their velocities u_i** (METHOD §7).
//   2. PMS projection per body (RigidProjection.hpp): u_c**, omega** from the u_i**, lever arms
//      q_i = Rot(theta^n) q_i^0 on the body-frame offsets q_i^0 (field bodyOffset, stored at the
//      first start and in every state, so rigidity never drifts).
//   3. collisions on: DEM sub-cycling (DemSystem::advance, gravity off in the loop) from
//      r_c^n, theta^n with u_c**, omega** as initial velocities, K = ceil(dt/dt_DEM) re-derived
//      for every dt; collisions off: r_c += dt u_c**, theta += dt omega** (METHOD §9.4), and
//      a body with a particle behind a wall row moved back in front of it (wallGuard, [ours]).
//   4. solid particles rebuilt rigidly: r_i = r_c + Rot(theta) q_i^0, u_i = u_c + omega x q_i
//      (or the secant velocity), then FvpSystem::finishStep (fluid collision limiter, CFL).
//
// Per body and step (fields of the body set, written to VTU, not restart data):
//   fluidPressureForce  = sum_i m a^p_i             (a^p = -grad p / rho of the last corrector)
//   fluidViscousForce   = M (u_c** - u_c^n)/dt - fluidPressureForce - M g
//   contactForceMean    = M (u_c^{n+1} - u_c**)/dt  (the DEM impulse of the step / dt)
//   gravityForce        = M g
//   fluidTorque         = I (omega** - omega^n)/dt, contactTorqueMean = I (omega^{n+1} -
//   omega**)/dt
// all per unit length (N/m, N).
//
// The body mass used by the DEM must be the particles' mass N rho_s V (METHOD §10.5, "which m"):
// constant/demProperties.yaml needs bodies.massModel: particles with particleSpacing = dl; the
// inertia is set from couplingProperties' pms.inertia. A DEM wall named like a boundary group
// of the fluid (the plate) must have the same motion; otherwise an InputError says so.
#pragma once

#include "libcoupling/solver/CouplingSettings.hpp"
#include "libdem/solver/DemSystem.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include <memory>
#include <vector>

namespace fvp::coupling {

/// Field names of the coupling.
namespace couplingField {
inline constexpr const char* bodyOffset = "bodyOffset"; ///< q_i^0 of a solid particle, m
// The force split lives on the body set: dem::bodyField::fluidPressureForce ... (Bodies.hpp).
} // namespace couplingField

class CoupledSystem {
public:
    /// `fluid` holds fluid, boundary and solid particles; `bodies` the DEM bodies. Throws
    /// IoError/InputError for solid particles without a body, bodies without particles, or a
    /// DEM mass that is not the particles' mass.
    CoupledSystem(CouplingSettings coupling, FvpSettings fvp, FluidState fluid,
                  const ParameterValues& demProperties, ParticleSet bodies, double maxDeltaT,
                  Timers* timers = nullptr);
    ~CoupledSystem();

    void readState(const StateReader& state, double initialDeltaT);
    void writeState(StateWriter& state) const;

    double maxDeltaT(double t) const;
    void advance(double t, double dt, long stepIndex);

    FvpSystem& fluid() { return *fluid_; }
    const FvpSystem& fluid() const { return *fluid_; }
    dem::DemSystem& dem() const { return *dem_; }
    const CouplingSettings& settings() const { return settings_; }
    Label bodyCount() const { return static_cast<Label>(memberOffsets_.size()) - 1; }
    /// Particle indices of body b (DEM body index), ascending.
    std::span<const Label> particlesOf(Label b) const;
    /// max over bodies and particle pairs of | |r_i - r_j| - |q_i^0 - q_j^0| | (m): 0 for a rigid
    /// update on the stored offsets (tests).
    double rigidityError() const;
    /// Bodies the wall guard moved back in the last step (collisions off, wallGuard).
    Label bodyWallGuards() const { return bodyWallGuards_; }
    /// ... summed over the steps this process ran.
    Label bodyWallGuardsTotal() const { return bodyWallGuardsTotal_; }
    void printSetup(std::ostream& os) const;

private:
    void bindBodies();
    void checkMotions() const;
    void storeOffsets();
    void setInertias();
    void project(double dt);
    void moveBodies(double t, double dt, long stepIndex);
    void guardBodies();
    void placeSolids(double dt);

    struct BodyForceFields; // the force split, resolved once on the body set

    CouplingSettings settings_;
    std::unique_ptr<FvpSystem> fluid_;
    std::unique_ptr<dem::DemSystem> dem_;
    std::unique_ptr<BodyForceFields> forces_;
    Timers* timers_;
    std::vector<Label> memberOffsets_; ///< CSR over bodies
    std::vector<Label> members_;       ///< particle indices, by body
    std::vector<double> particleMass_; ///< per body, kg/m
    std::vector<double> inertia_;      ///< per body, kg m (pms.inertia)
    // Per-body work arrays of the step (no allocation in the step).
    std::vector<Vector> q_, u_, uStart_; ///< one body's lever arms and velocities
    std::vector<Vector> centreBefore_, velocityBefore_, velocityProjected_;
    std::vector<double> angleBefore_, omegaBefore_, omegaProjected_;
    Label bodyWallGuards_ = 0, bodyWallGuardsTotal_ = 0;
};

} // namespace fvp::coupling
