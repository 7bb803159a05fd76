// The FVP fluid engine: one semi-implicit, PISO-like step of METHOD §6.3 on a particle cloud of
// fluid, solid, wall, dummy and plate particles, usable without the driver (tests, the
// coupling). FvpSolver (`solver: fvpFlow`) wraps it for the generic time loop.
//
// One step t^n -> t^{n+1} = t^n + dt (METHOD §6.3; [Z09] eqs. 14-20; Issa 1986):
//
//   prescribed particles (wall, dummy, plate groups with a `motion:`): r^{n+1}, u^{n+1} from
//       their motion; a group that stops being present, or leaves the domain, becomes inactive
//   u*_0 = u^n                                                    (fluid and solid)
//   for k = 0 .. nCorrectors-1:
//       r*   = r^n + dt u*_k                                      (eq. 14)
//       neighbours, w_ij, n_i on r*; free-surface flags (n_i < beta n0, METHOD §5.1)
//       u~   = u^n + dt g + dt rho^-1 <div mu grad u*_k>          (provisional velocity)
//       A p = b: a_ij of eq. 20, free-surface columns eliminated, b = -source (METHOD §4.1-4.2)
//       p**  = linear solve, warm-started from the last unclipped p; clip p < 0 (METHOD §4.1)
//       a^p  = -(grad p**)/rho, pmin form (METHOD §3.1c, eq. 19)
//       (rho/dt - div mu grad) u** = rho/dt u^n + rho a^p + rho g (implicit viscosity, §4.3)
//       u*_{k+1} = u**
//   r^{n+1} = r^n + dt u**,  u^{n+1} = u**,  p^{n+1} = p**       (fluid; solids: the coupling)
//   end of the step (finishStep), on the fluid particles, in this order:
//       particle shifting (`shifting`, off by default; ParticleShifting.hpp), first: it
//           corrects the PISO result with the step's own |u|, grad u and surface flags, before
//           the collision impulses and stabilizer kicks (not smooth fields) enter u;
//       collision limiter on pairs closer than 0.5 dl (METHOD §12), which also catches a pair
//           that a shift brought close;
//       dynamic stabilizer (`dynamicStabilizer`, off; DynamicStabilizer.hpp), velocities only,
//           on the final positions (those the next step starts from);
//       wall guard, last, so that it catches a shift or collision split through a wall row;
//   then fluid outside the domain becomes inactive (METHOD §0; fvpProperties `leavingDomain`:
//   remove, the default, counted in the step report and the state, until more than maxFraction
//   of the fluid is gone; or stop), a solid particle outside it stops the run;
//   then the CFL rate for the next step (eq. 21, METHOD §6.2): halve dt while C >= epsilon,
//   double it after recoverySteps quiet steps (C(2 dt) < epsilon/2), never above controlDict's
//   maxDeltaT.
//
// Periodic axes (fvpProperties `periodic`, the domain as the period box): the cell and
// neighbour lists work with minimum images, every separation computed here goes through
// PeriodicBox::minimumImage, and moving particles are wrapped back into the box after every
// position update (r* of each corrector, r^{n+1}, the collision pass, prescribed motion).
//
// Every loop over particles runs in a fixed order per particle (OpenMP over particles, no
// cross-particle reduction except in fixed-order serial passes), so a run is bitwise the same
// for any thread count, and the state file holds everything a restart needs (the unclipped
// pressure used as the next initial guess, the controller's step and quiet count).
//
// Errors: a linear solve that does not converge, a NaN/Inf, or a fluid particle leaving the
// domain throws NumericalError naming the step, time, system and residual or particle.
#pragma once

#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/neighbour/PeriodicBox.hpp"
#include "libcore/neighbour/VerletNeighbourList.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/operators/Operators.hpp"
#include "libfvp/solver/FvpProvider.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/SparseAssembly.hpp"
#include "libfvp/solver/TimeStepControl.hpp"

#include <memory>
#include <string>
#include <vector>

namespace fvp {

class CaseProblems;

class PrescribedMotion;
class StateReader;
class StateWriter;
class Timers;

/// What the last step did (for the log line and the tests).
struct FvpStepReport {
    /// Back to a new report's values, the vectors and the string keeping their capacity (the
    /// step allocates nothing).
    void clear();

    double deltaT = 0.0;
    double courant = 0.0;                  ///< C(dt) of eq. 21 at the end of the step
    std::string limitedBy;                 ///< what set the next step: courant, recovery, ...
    std::vector<long> pressureIterations;  ///< per corrector
    std::vector<double> pressureResiduals; ///< per corrector
    long viscousIterations = 0;            ///< summed over correctors and components
    double viscousResidual = 0.0;          ///< largest
    Label unknowns = 0;                    ///< PPE unknowns of the last corrector
    Label surfaceParticles = 0;
    Label collisions = 0;
    Label wallGuards = 0;               ///< fluid particles put back in front of a wall
    Label shifted = 0;                  ///< fluid particles moved by particle shifting
    double maxShift = 0.0;              ///< largest shift |dr_i|, m
    Label stabilized = 0;               ///< fluid particles corrected by the dynamic stabilizer
    Label removed = 0;                  ///< fluid particles that left the domain (removed)
    Label removedTotal = 0;             ///< ... since the start of the run (t = 0)
    Vector removedAt = Vector::Zero();  ///< where the last one left, m
    double maxSpeed = 0.0;              ///< m/s
    Vector maxSpeedAt = Vector::Zero(); ///< where, m
};

/// Where a position lies behind a wall row (FvpSystem::wallPenetration).
struct WallPenetration {
    bool found = false;                   ///< behind the face line of some wall particle
    double depth = 0.0;                   ///< d = (x - x_j).n_j of the deepest one, in (-dl, 0)
    Vector normal = Vector::Zero();       ///< its face normal n_j, into the fluid
    Vector wallVelocity = Vector::Zero(); ///< its velocity, m/s
};

/// The fluid's initial state as read from a state file.
struct FluidState {
    ParticleSet particles;
    double spacing = 0.0;
    std::vector<std::string> groups;
    bool hasDomain = false;
    Vector domainMin = Vector::Zero(), domainMax = Vector::Zero();
    std::string lattice; ///< "square", "triangular", or "" (a state without the entry)
};

/// Read "particles@..." (the layout of libfvp/preprocessing/InitialParticles.hpp).
FluidState readFluidState(const StateReader& state);

class FvpSystem {
public:
    FvpSystem(FvpSettings settings, FluidState fluid, double maxDeltaT, Timers* timers = nullptr);
    ~FvpSystem();

    /// Restore the controller and the warm start (the particles come with the constructor).
    void readState(const StateReader& state, double initialDeltaT);
    void writeState(StateWriter& state) const;

    /// The step the controller accepts next (and no further than the next motion event).
    double maxDeltaT(double t) const;
    /// One FVP step from t to t + dt: advanceFluid() then finishStep().
    void advance(double t, double dt, long stepIndex);

    // -- the two halves of a step, for the coupling (METHOD §6.3-6.4) ---------------------------
    /// The FVP stage: prescribed motion, PISO correctors; fluid particles take r^{n+1}, u^{n+1},
    /// solid particles u** and r^n + dt u** (the coupling replaces both); boundary forces.
    void advanceFluid(double t, double dt, long stepIndex);
    /// The end of the step, after the solids have their rigid r^{n+1}, u^{n+1}: particle
    /// shifting, collision limiter, dynamic stabilizer and wall guard on fluid particles,
    /// finiteness and domain checks, the CFL rate for the next step.
    void finishStep(double t, double dt, long stepIndex);

    /// Per-particle density rho_i (kg/m^3): the fluid's by default; the coupling gives solid
    /// particles their body's density (multiphase PPE, eq. 20).
    void setDensities(std::span<const double> rho);
    std::span<const double> densities() const { return rho_; }
    /// Mutable particles for the coupling (solid positions and velocities only).
    ParticleSet& mutableParticles() { return particles_; }
    /// Of the last step: the pressure acceleration -grad p / rho of the last corrector (m/s^2)
    /// and the velocities u^n at its start (m/s), per particle (for the body force split).
    std::span<const Vector> pressureAcceleration() const { return accel_; }
    std::span<const Vector> startVelocities() const { return uStart_; }
    /// Whether x, a position of particle i, is behind the face line of a fixed wall or plate
    /// particle j of i's neighbour list: d = (x - x_j).n_j in (-dl, 0), the deepest such j
    /// (the wall guards of the fluid and, without DEM, of the bodies). Valid from the FVP stage
    /// of a step to its end (the step's neighbour list and face normals).
    WallPenetration wallPenetration(std::size_t i, const Vector& x) const;

    const ParticleSet& particles() const { return particles_; }
    const FvpSettings& settings() const { return settings_; }
    const FluidConstants& constants() const { return constants_; }
    const std::vector<std::string>& groups() const { return groups_; }
    /// The prescribed motion of boundary group g (null: fixed).
    const PrescribedMotion* motionOf(std::size_t g) const { return motion_[g].get(); }
    std::span<const BoundaryForce> boundaryForces() const { return forces_; }
    const FvpStepReport& lastStep() const { return report_; }
    /// Fluid particles removed because they left the domain since t = 0 (leavingDomain).
    Label removedFluid() const { return removedFluid_; }
    /// removedFluid() over the fluid particles there were (the removed ones included).
    double removedFluidFraction() const;
    const Kernel& kernel() const { return *kernel_; }
    /// The periodic box (no periodic axis unless fvpProperties sets `periodic`).
    const PeriodicBox& periodicBox() const { return box_; }
    Label size() const { return particles_.size(); }
    /// Per-type particle counts, for the start-up print.
    void printSetup(std::ostream& os) const;
    /// checkCase (FvpSystemChecks.cpp): particles closer than half the spacing, particles
    /// outside the domain.
    void checkSetup(CaseProblems& problems, const std::string& stateFile) const;

private:
    struct Fields; // resolved references to the particle fields

    void setUpGroups();
    void moveBoundaries(double t, double dt);
    /// Neighbours and pair weights of the positions x; newOrder: the PPE unknowns' spatial
    /// order from x too (else the last one is kept while the particle count is unchanged).
    void buildNeighbours(std::span<const Vector> x, bool newOrder);
    void detectSurface();
    void setPressureTypes();
    void provisionalVelocity(double dt, std::span<const Vector> uStar);
    void ppeSource(double dt, long corrector);
    void fluidStep(double t, double dt, long stepIndex); ///< advanceFluid without the rethrow
    void solvePressure(double dt, double t, long stepIndex, long corrector);
    void solveVelocity(double dt, double t, long stepIndex);
    void extrapolateDummyPressure(std::span<const double> p);
    /// a^p(p) of METHOD §3.1 on the current stencil (with the dummy extrapolation when set).
    void pressureAccelerationOf(std::span<const double> p, std::vector<Vector>& a);
    /// Adds the defect L p_k + div a^p(p_k) of the latest pressure p_k to the PPE source.
    void addProjectionDefect();
    void shiftParticles(double dt);
    void collide();
    void stabilize(double dt);
    void guardWalls();
    void computeBoundaryForces();
    void boundaryNormals(std::vector<Vector>& out) const;
    Vector normalVelocity(std::size_t i) const;
    double courantRate() const;
    void updateController(double dt);
    void checkFinite(double t, long stepIndex) const;
    bool insideDomain(const Vector& x) const; ///< true without a domain
    /// leavingDomain.fluid = remove: fluid outside the domain becomes inactive (METHOD §0);
    /// more than leavingDomain.maxFraction of the fluid removed is a NumericalError.
    void removeLeavingFluid(double t, long stepIndex);
    bool moves(Label i) const;
    NumericalError solverError(const char* system, const LinearSolveReport& r, double t,
                               long stepIndex, long corrector) const;
    /// No Dirichlet (free-surface) particle in the PPE and no compressibility: singular.
    NumericalError noReferencePressureError(double t, long stepIndex, long corrector) const;

    FvpSettings settings_;
    ParticleSet particles_;
    std::vector<std::string> groups_;
    std::string groupsEntry_; ///< groups_ joined by '\n', the state entry (built once)
    std::string lattice_;     ///< particles.lattice of the state ("" when it had none)
    std::unique_ptr<Fields> f_;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<Kernel> surfaceKernel_;
    OperatorCoefficients coeffs_;
    FluidConstants constants_;
    std::unique_ptr<LinearSolver> pressureSolver_, viscousSolver_;
    std::vector<std::unique_ptr<PrescribedMotion>> motion_; ///< per group (null: fixed)
    bool hasDomain_ = false;
    Vector domainMin_, domainMax_;
    PeriodicBox box_; ///< periodic axes of the domain
    double maxDeltaT_;
    Timers* timers_;
    Label removedFluid_ = 0; ///< fluid particles removed since t = 0 (state: fvp.removedFluid)

    CflController controller_; ///< METHOD §6.2, part of the state

    // Work arrays, reused every step.
    std::vector<Vector> xStart_, uStart_, xStar_, uStar_, uTilde_, accel_, visc_;
    std::vector<Vector> normal_; ///< boundary particles' face normals (into the fluid)
    std::vector<double> rho_, mu_, w_, a_, c_, n_, source_, diag_, nStart_;
    std::vector<Label> weightCursor_;         ///< scratch of ops::pairWeights
    std::vector<double> invR_;                ///< 1/r of every pair (ops::inverseDistances), 1/m
    std::vector<int> assemblyScratch_;        ///< scratch of assembleSymmetric
    bool viscousCoefficientsCurrent_ = false; ///< c_ is that of the current neighbour list
    std::vector<double> nSurface_, rate_;     ///< n_i of the surface kernel; Dn/Dt (hs sources)
    std::vector<Vector> sourceWork_;          ///< velocities or positions of the PPE source
    std::vector<double> pLatest_, defect_;    ///< consistent projection (ppe.projection)
    std::vector<Vector> accelLatest_, accelSurface_, accelHydro_;
    std::vector<double> pDynamic_, pHydro_;
    std::vector<std::uint8_t> nearSurface_; ///< surface particle or one within r_e
    std::vector<std::uint8_t> active_, surface_, unknown_;
    std::vector<Vector> collisionX_;            ///< positions before the collision pass
    std::vector<Vector> shift_, shiftVelocity_; ///< shifts dr_i (m), their du_i (m/s)
    std::vector<Vector> stabilizerVelocity_;    ///< dynamic stabilizer du_i, m/s
    std::vector<double> gradientPressure_;      ///< p with the dummy extrapolation
    std::vector<std::int32_t> gradientTypes_;   ///< types with dummy entering grad p
    std::vector<std::int32_t> pressureTypes_;   ///< types seen by the pressure sums
    /// The neighbour list of the latest positions (buildNeighbours).
    const NeighbourList& neighbours() const { return verlet_.list(); }
    VerletNeighbourList verlet_;
    UnknownMap pressureMap_, velocityMap_;
    /// Numbering of the PPE unknowns (pressureOrdering), for the neighbour list's positions.
    SpatialOrder spatialOrder_;
    std::vector<Label> factoredUnknowns_; ///< unknowns of the pressure solver's last setMatrix
    CompressedMatrix A_, M_;              ///< keep their capacity (Eigen's SparseMatrix would not)
    std::vector<double> b_, x_, rhs_, sol_;
    std::vector<BoundaryForce> forces_;
    FvpStepReport report_;
};

} // namespace fvp
