#include "libcoupling/solver/CoupledSystem.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/motion/PrescribedMotion.hpp"
#include "libcore/util/Timers.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <unordered_map>

namespace fvp::coupling {

namespace {

inline std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}

constexpr std::int32_t solidCode = static_cast<std::int32_t>(ParticleType::Solid);

} // namespace

struct CoupledSystem::BodyForceFields {
    std::vector<Vector>& pressure;
    std::vector<Vector>& viscous;
    std::vector<Vector>& contact;
    std::vector<Vector>& gravity;
    std::vector<double>& fluidTorque;
    std::vector<double>& contactTorque;

    static BodyForceFields add(ParticleSet& bodies) {
        namespace bf = dem::bodyField;
        const FieldFlags outputOnly{false, true};
        return BodyForceFields{
            bodies.add<Vector>(bf::fluidPressureForce, "N/m", outputOnly,
                               "fluid pressure force of the last step", Vector::Zero()),
            bodies.add<Vector>(bf::fluidViscousForce, "N/m", outputOnly,
                               "fluid viscous force of the last step", Vector::Zero()),
            bodies.add<Vector>(bf::contactForceMean, "N/m", outputOnly,
                               "DEM contact impulse of the last step / dt", Vector::Zero()),
            bodies.add<Vector>(bf::gravityForce, "N/m", outputOnly, "weight M g", Vector::Zero()),
            bodies.add<double>(bf::fluidTorque, "N", outputOnly, "fluid torque of the last step"),
            bodies.add<double>(bf::contactTorqueMean, "N", outputOnly,
                               "DEM contact angular impulse of the last step / dt"),
        };
    }
};

CoupledSystem::CoupledSystem(CouplingSettings coupling, FvpSettings fvp, FluidState fluid,
                             const ParameterValues& demProperties, ParticleSet bodies,
                             double maxDeltaT, Timers* timers)
    : settings_(std::move(coupling)), timers_(timers) {
    const bool firstStart = !fluid.particles.has(couplingField::bodyOffset);
    fluid.particles.add<Vector>(couplingField::bodyOffset, "m", FieldFlags{true, false},
                                "body-frame offset q0 of a solid particle", Vector::Zero());
    fluid_ = std::make_unique<FvpSystem>(std::move(fvp), std::move(fluid), maxDeltaT, timers);
    dem_ = std::make_unique<dem::DemSystem>(demProperties, std::move(bodies), timers);
    dem_->setGravityInLoop(false);
    forces_ = std::make_unique<BodyForceFields>(BodyForceFields::add(dem_->bodies()));
    bindBodies();
    checkMotions();
    if (firstStart)
        storeOffsets();
    setInertias();
    const std::size_t nb = at(bodyCount());
    centreBefore_.resize(nb);
    velocityBefore_.resize(nb);
    velocityProjected_.resize(nb);
    angleBefore_.resize(nb);
    omegaBefore_.resize(nb);
    omegaProjected_.resize(nb);
}

CoupledSystem::~CoupledSystem() = default;

void CoupledSystem::bindBodies() {
    const ParticleSet& p = fluid_->particles();
    const auto& type = p.get<std::int32_t>(field::type);
    const auto& bodyId = p.get<std::int64_t>(field::bodyId);
    const dem::BodyFields& bf = dem_->fields();
    const Label nb = dem_->size();
    std::unordered_map<std::int64_t, Label> indexOf;
    for (Label b = 0; b < nb; ++b)
        indexOf[bf.bodyId[at(b)]] = b;
    std::vector<Label> count(at(nb), 0);
    for (std::size_t i = 0; i < type.size(); ++i) {
        if (type[i] != solidCode)
            continue;
        const auto it = indexOf.find(bodyId[i]);
        if (it == indexOf.end())
            throw IoError(fmt::format("solid particle {} belongs to body {}, which the state's "
                                      "body set does not have",
                                      i, bodyId[i]),
                          "particles/bodyId",
                          "make the bodies and their particles with particleGen (a body "
                          "generator, then bodyParticles)");
        ++count[at(it->second)];
    }
    memberOffsets_.assign(at(nb) + 1, 0);
    for (Label b = 0; b < nb; ++b) {
        if (count[at(b)] == 0)
            throw IoError(
                fmt::format("body {} (bodyId {}) has no solid particles", b, bf.bodyId[at(b)]),
                "bodies",
                "add the bodyParticles generator to particleGenDict after the body generators");
        memberOffsets_[at(b) + 1] = memberOffsets_[at(b)] + count[at(b)];
    }
    members_.assign(at(memberOffsets_.back()), 0);
    std::vector<Label> fill(memberOffsets_.begin(), memberOffsets_.end() - 1);
    for (std::size_t i = 0; i < type.size(); ++i)
        if (type[i] == solidCode)
            members_[at(fill[at(indexOf[bodyId[i]])]++)] = static_cast<Label>(i);

    // A solid particle has its body's material density (METHOD §0, eq. 20); the DEM mass must
    // be the particles' (METHOD §10.5).
    std::vector<double> rho(fluid_->densities().begin(), fluid_->densities().end());
    const double V = fluid_->constants().particleVolume;
    const std::vector<double>& materialDensity = dem_->massModel().densities();
    particleMass_.assign(at(nb), 0.0);
    for (Label b = 0; b < nb; ++b) {
        const double rhoS = materialDensity[at(bf.material[at(b)])];
        particleMass_[at(b)] = rhoS * V;
        for (Label k = memberOffsets_[at(b)]; k < memberOffsets_[at(b) + 1]; ++k)
            rho[at(members_[at(k)])] = rhoS;
        const double mass = particleMass_[at(b)] * static_cast<double>(count[at(b)]);
        if (std::abs(bf.mass[at(b)] - mass) > 1e-9 * mass)
            throw InputError(
                fmt::format("the DEM mass {:.6g} kg/m of body {} is not the mass {:.6g} kg/m of "
                            "its {} particles (rho_s N V)",
                            bf.mass[at(b)], bf.bodyId[at(b)], mass, count[at(b)]),
                InputLocation{"constant/demProperties.yaml", "bodies.massModel", -1, -1},
                fmt::format("set bodies: {{ massModel: particles, particleSpacing: {:g} }} so "
                            "that the DEM and the PMS use the same mass (METHOD §10.5)",
                            fluid_->constants().spacing));
    }
    fluid_->setDensities(rho);
}

void CoupledSystem::checkMotions() const {
    // The plate moves in two descriptions: its particles (fvpProperties motion) and its DEM wall
    // segment (demProperties walls). A DEM wall named like a boundary group must move with it.
    const auto& groups = fluid_->groups();
    for (const dem::Wall& w : dem_->walls()) {
        const auto it = std::find(groups.begin(), groups.end(), w.name);
        if (it == groups.end())
            continue;
        const PrescribedMotion* m = fluid_->motionOf(static_cast<std::size_t>(it - groups.begin()));
        for (const double t : {-1.0, 0.0, 1e-3, 0.05, 0.1, 0.5, 1.0, 5.0}) {
            const Vector fvp = m ? m->displacement(t) : Vector::Zero();
            const Vector dem = w.motion->displacement(t);
            const bool present = m ? m->present(t) : true;
            if ((fvp - dem).norm() > 1e-9 * (1.0 + dem.norm()) || present != w.motion->present(t))
                throw InputError(
                    fmt::format("the DEM wall '{}' and the fluid's boundary group '{}' move "
                                "differently (at t = {:g} s: displacement ({:g}, {:g}) m in "
                                "demProperties, ({:g}, {:g}) m in fvpProperties)",
                                w.name, w.name, t, dem.x(), dem.y(), fvp.x(), fvp.y()),
                    InputLocation{"constant/demProperties.yaml", "walls." + w.name, -1, -1},
                    fmt::format("give walls.{0} the motion of fvpProperties' motion.{0} (or "
                                "rename one of them if they are different objects)",
                                w.name));
        }
    }
}

void CoupledSystem::storeOffsets() {
    ParticleSet& p = fluid_->mutableParticles();
    const auto& x = p.get<Vector>(field::position);
    auto& q0 = p.get<Vector>(couplingField::bodyOffset);
    const dem::BodyFields& bf = dem_->fields();
    for (Label b = 0; b < bodyCount(); ++b)
        for (Label k = memberOffsets_[at(b)]; k < memberOffsets_[at(b) + 1]; ++k) {
            const std::size_t i = at(members_[at(k)]);
            q0[i] = rotate(-bf.angle[at(b)], x[i] - bf.position[at(b)]);
        }
}

void CoupledSystem::setInertias() {
    const auto& q0 = fluid_->particles().get<Vector>(couplingField::bodyOffset);
    const dem::BodyFields& bf = dem_->fields();
    inertia_.assign(at(bodyCount()), 0.0);
    std::vector<Vector> arms;
    for (Label b = 0; b < bodyCount(); ++b) {
        arms.clear();
        for (Label k = memberOffsets_[at(b)]; k < memberOffsets_[at(b) + 1]; ++k)
            arms.push_back(q0[at(members_[at(k)])]);
        inertia_[at(b)] = bodyInertia(settings_.inertia, arms, particleMass_[at(b)],
                                      bf.diameter[at(b)], fluid_->constants().spacing);
        dem_->setInertia(b, inertia_[at(b)]);
    }
}

std::span<const Label> CoupledSystem::particlesOf(Label b) const {
    return std::span<const Label>(members_).subspan(
        at(memberOffsets_[at(b)]), at(memberOffsets_[at(b) + 1] - memberOffsets_[at(b)]));
}

void CoupledSystem::readState(const StateReader& state, double initialDeltaT) {
    fluid_->readState(state, initialDeltaT);
    dem_->readState(state);
}

void CoupledSystem::writeState(StateWriter& state) const {
    fluid_->writeState(state);
    dem_->writeState(state);
}

double CoupledSystem::maxDeltaT(double t) const {
    const double dt = fluid_->maxDeltaT(t);
    return settings_.collisions ? std::min(dt, dem_->maxDeltaT(t)) : dt;
}

void CoupledSystem::advance(double t, double dt, long stepIndex) {
    fluid_->advanceFluid(t, dt, stepIndex);
    {
        auto scope = timedScope(timers_, "PMS");
        project(dt);
    }
    moveBodies(t, dt, stepIndex);
    {
        auto scope = timedScope(timers_, "PMS");
        placeSolids(dt);
    }
    fluid_->finishStep(t, dt, stepIndex);
}

void CoupledSystem::project(double dt) {
    const ParticleSet& p = fluid_->particles();
    const auto& u = p.get<Vector>(field::velocity);
    const auto& q0 = p.get<Vector>(couplingField::bodyOffset);
    const auto start = fluid_->startVelocities();
    const auto ap = fluid_->pressureAcceleration();
    dem::BodyFields& bf = dem_->fields();
    BodyForceFields& forces = *forces_;
    const Vector g = fluid_->settings().gravity;
    for (Label b = 0; b < bodyCount(); ++b) {
        const std::size_t bi = at(b);
        const std::span<const Label> members = particlesOf(b);
        q_.resize(members.size());
        u_.resize(members.size());
        uStart_.resize(members.size());
        Vector pressure = Vector::Zero();
        for (std::size_t k = 0; k < members.size(); ++k) {
            const std::size_t i = at(members[k]);
            q_[k] = rotate(bf.angle[bi], q0[i]);
            u_[k] = u[i];
            uStart_[k] = start[i];
            pressure += particleMass_[bi] * ap[i];
        }
        const RigidVelocity r = projectRigid(q_, u_, particleMass_[bi], inertia_[bi],
                                             settings_.omega, uStart_, bf.angularVelocity[bi]);
        centreBefore_[bi] = bf.position[bi];
        angleBefore_[bi] = bf.angle[bi];
        velocityBefore_[bi] = bf.velocity[bi];
        omegaBefore_[bi] = bf.angularVelocity[bi];
        velocityProjected_[bi] = r.velocity;
        omegaProjected_[bi] = r.omega;
        const double M = bf.mass[bi];
        forces.gravity[bi] = M * g;
        forces.pressure[bi] = pressure;
        forces.viscous[bi] = M * (r.velocity - velocityBefore_[bi]) / dt - pressure - M * g;
        forces.fluidTorque[bi] = inertia_[bi] * (r.omega - omegaBefore_[bi]) / dt;
        // The DEM starts from the projected velocities (METHOD §10.7).
        bf.velocity[bi] = r.velocity;
        bf.angularVelocity[bi] = r.omega;
    }
}

void CoupledSystem::moveBodies(double t, double dt, long stepIndex) {
    dem::BodyFields& bf = dem_->fields();
    if (settings_.collisions) {
        dem_->advance(t, dt, stepIndex); // contact forces only: gravity is in u_c**
    } else {
        for (Label b = 0; b < bodyCount(); ++b) {
            const std::size_t bi = at(b);
            bf.position[bi] += dt * bf.velocity[bi];
            bf.angle[bi] += dt * bf.angularVelocity[bi];
        }
        if (settings_.wallGuard)
            guardBodies();
        dem_->checkBodies(stepIndex, t + dt); // the DEM's own check runs only in advance()
        dem_->observe(t + dt);                // arrival monitors see the bodies once per fluid step
    }
    BodyForceFields& forces = *forces_;
    for (Label b = 0; b < bodyCount(); ++b) {
        const std::size_t bi = at(b);
        forces.contact[bi] = bf.mass[bi] * (bf.velocity[bi] - velocityProjected_[bi]) / dt;
        forces.contactTorque[bi] =
            inertia_[bi] * (bf.angularVelocity[bi] - omegaProjected_[bi]) / dt;
    }
}

void CoupledSystem::guardBodies() {
    // [ours] Without DEM only the pressure of the solid particles keeps a body off a wall, and
    // a body pushed against one (under a stack, or by the surge) can pass through the wall row;
    // behind it the dummies carry no pressure, so it would leave the tank. As the fluid's wall
    // guard does for a particle, the body is moved back rigidly until its deepest particle is
    // dl/2 in front of the row and loses its centre's velocity into the wall; its rotation is
    // kept. Up to two walls (a corner) per step; bodies in front of every wall row are untouched.
    const auto& q0 = fluid_->particles().get<Vector>(couplingField::bodyOffset);
    dem::BodyFields& bf = dem_->fields();
    const double half = 0.5 * fluid_->constants().spacing;
    bodyWallGuards_ = 0;
    for (Label b = 0; b < bodyCount(); ++b) {
        const std::size_t bi = at(b);
        bool guarded = false;
        for (int wall = 0; wall < 2; ++wall) {
            WallPenetration deepest;
            for (const Label m : particlesOf(b)) {
                const std::size_t i = at(m);
                const WallPenetration w = fluid_->wallPenetration(
                    i, Vector(bf.position[bi] + rotate(bf.angle[bi], q0[i])));
                if (w.found && w.depth < deepest.depth)
                    deepest = w;
            }
            if (!deepest.found)
                break;
            bf.position[bi] += (half - deepest.depth) * deepest.normal;
            const double into = (bf.velocity[bi] - deepest.wallVelocity).dot(deepest.normal);
            if (into < 0.0)
                bf.velocity[bi] -= into * deepest.normal;
            guarded = true;
        }
        bodyWallGuards_ += guarded ? 1 : 0;
    }
    bodyWallGuardsTotal_ += bodyWallGuards_;
}

void CoupledSystem::placeSolids(double dt) {
    ParticleSet& p = fluid_->mutableParticles();
    auto& x = p.get<Vector>(field::position);
    auto& u = p.get<Vector>(field::velocity);
    const auto& q0 = p.get<Vector>(couplingField::bodyOffset);
    const dem::BodyFields& bf = dem_->fields();
    for (Label b = 0; b < bodyCount(); ++b) {
        const std::size_t bi = at(b);
        for (const Label m : particlesOf(b)) {
            const std::size_t i = at(m);
            const Vector q = rotate(bf.angle[bi], q0[i]);
            const Vector xNew = bf.position[bi] + q;
            if (settings_.secantVelocity) {
                const Vector xOld = centreBefore_[bi] + rotate(angleBefore_[bi], q0[i]);
                u[i] = (xNew - xOld) / dt;
            } else {
                u[i] = bf.velocity[bi] + crossOmega(bf.angularVelocity[bi], q);
            }
            x[i] = xNew;
        }
    }
}

double CoupledSystem::rigidityError() const {
    const auto& x = fluid_->particles().get<Vector>(field::position);
    const auto& q0 = fluid_->particles().get<Vector>(couplingField::bodyOffset);
    double worst = 0.0;
    for (Label b = 0; b < bodyCount(); ++b) {
        const auto members = particlesOf(b);
        for (std::size_t k = 0; k < members.size(); ++k)
            for (std::size_t l = k + 1; l < members.size(); ++l) {
                const std::size_t i = at(members[k]), j = at(members[l]);
                worst = std::max(worst, std::abs((x[i] - x[j]).norm() - (q0[i] - q0[j]).norm()));
            }
    }
    return worst;
}

void CoupledSystem::printSetup(std::ostream& os) const {
    fluid_->printSetup(os);
    const dem::BodyFields& bf = dem_->fields();
    os << fmt::format("    bodies: {} rigid bodies, {} solid particles; PMS inertia {}, omega "
                      "{}, solid velocity {}\n",
                      bodyCount(), members_.size(), settings_.values.dict("pms").word("inertia"),
                      settings_.values.dict("pms").word("omega"),
                      settings_.secantVelocity ? "secant" : "rigid");
    if (bodyCount() > 0)
        os << fmt::format("    body 0: {} particles, m = {:.6g} kg/m, I = {:.6g} kg m (I/m = "
                          "{:.4f} dl^2)\n",
                          particlesOf(0).size(), bf.mass[0], inertia_[0],
                          inertia_[0] / bf.mass[0] /
                              (fluid_->constants().spacing * fluid_->constants().spacing));
    if (settings_.collisions) {
        os << "    DEM (collisions on), sub-cycled per fluid step:\n";
        dem_->printSetup(os);
    } else {
        os << fmt::format("    collisions off: no DEM; bodies move rigidly with the projected "
                          "velocities; body wall guard {}\n",
                          settings_.wallGuard ? "on" : "off");
    }
}

} // namespace fvp::coupling
