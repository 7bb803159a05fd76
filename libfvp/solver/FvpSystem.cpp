#include "libfvp/solver/FvpSystem.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/motion/PrescribedMotion.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/Strings.hpp"
#include "libcore/util/Timers.hpp"
#include "libcore/util/WorkArrays.hpp"
#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>

namespace fvp {

namespace {

inline std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}

constexpr const char* prefix = "particles";

/// The storage of v as the linear solvers' vector (no copy).
Eigen::Map<DenseVector> asVector(std::vector<double>& v) {
    return Eigen::Map<DenseVector>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<std::string> splitLines(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size() && !s.empty()) {
        const std::size_t end = s.find('\n', start);
        out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    return out;
}

bool isPrescribedType(std::int32_t t) {
    return t >= 0 && t < numParticleTypes && traits(static_cast<ParticleType>(t)).prescribedMotion;
}

/// n_i = sum_j w(|x_j - x_i|) over the pairs of `nl` with `kernel` on the positions `x`
/// (which may differ from those the list was built on: PND and blend sources, METHOD §4.2),
/// x_j - x_i the minimum image in `box`.
void numberDensityOver(const NeighbourList& nl, std::span<const std::int32_t> type,
                       const Kernel& kernel, const PeriodicBox& box, std::span<const Vector> x,
                       std::vector<double>& out) {
    const std::size_t n = x.size();
    out.assign(n, 0.0);
    const auto offsets = nl.offsets();
    const auto idx = nl.indices();
    const bool fvpParallel = useThreads(static_cast<long>(n));
    parallelFor(n, fvpParallel, [&](std::size_t i) {
        double s = 0.0;
        if (enters(Sum::NumberDensity, type[i]))
            for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
                const std::size_t j = at(idx[at(q)]);
                if (enters(Sum::NumberDensity, type[j]))
                    s += kernel.weight(box.minimumImage(x[j] - x[i]).norm());
            }
        out[i] = s;
    });
}

} // namespace

struct FvpSystem::Fields {
    std::vector<Vector>& position;
    std::vector<Vector>& velocity;
    std::vector<double>& pressure;
    std::vector<std::int32_t>& type;
    std::vector<std::int32_t>& group;
    std::vector<std::int64_t>& bodyId;
    std::vector<double>& numberDensity;
    std::vector<std::int32_t>& freeSurface;
    std::vector<double>& pressureGuess;
    std::vector<Vector>& faceNormal;

    static Fields add(ParticleSet& p) {
        const FieldFlags output{true, true};
        const FieldFlags restartOnly{true, false};
        return Fields{
            p.add<Vector>(field::position, "m", output, "position r"),
            p.add<Vector>(field::velocity, "m/s", output, "velocity u"),
            p.add<double>(field::pressure, "Pa", output, "pressure p"),
            p.add<std::int32_t>(field::type, "-", output, "particle type code"),
            p.add<std::int32_t>(fvpField::group, "-", output, "boundary group, -1 for none", -1),
            p.add<std::int64_t>(field::bodyId, "-", output, "owning body, -1 for none", -1),
            p.add<double>(fvpField::numberDensity, "", output, "number density n_i"),
            p.add<std::int32_t>(fvpField::freeSurface, "-", output, "1 on the free surface"),
            p.add<double>("pressureGuess", "Pa", restartOnly,
                          "unclipped pressure: initial guess of the next solve"),
            p.add<Vector>(fvpField::faceNormal, "-", restartOnly,
                          "wall/plate face normal into the fluid, 0: derived", Vector::Zero()),
        };
    }
};

// Inline: it is asked for every particle in most loops of the step (only this file uses it).
inline bool FvpSystem::moves(Label i) const {
    const std::int32_t t = f_->type[at(i)];
    return t == static_cast<std::int32_t>(ParticleType::Fluid) ||
           t == static_cast<std::int32_t>(ParticleType::Solid);
}

void FvpStepReport::clear() {
    std::vector<long> iterations = std::move(pressureIterations);
    std::vector<double> residuals = std::move(pressureResiduals);
    std::string limited = std::move(limitedBy);
    *this = FvpStepReport{};
    iterations.clear();
    residuals.clear();
    limited.clear();
    pressureIterations = std::move(iterations);
    pressureResiduals = std::move(residuals);
    limitedBy = std::move(limited);
}

FluidState readFluidState(const StateReader& state) {
    FluidState s;
    if (!state.has(std::string(prefix) + "@count"))
        throw IoError(fmt::format("the state file holds no fluid particle set '{}'", prefix),
                      state.file().string(),
                      "build the initial particles with particleGen (fluidBlock, tank, plate "
                      "generators); the layout is in libfvp/preprocessing/InitialParticles.hpp");
    state.getParticles(prefix, s.particles);
    for (const auto& [name, type] :
         {std::pair{field::position, FieldType::Vec}, std::pair{field::type, FieldType::Int32}}) {
        if (!s.particles.has(name))
            throw IoError(fmt::format("particle field '{}' is missing from the state file", name),
                          state.file().string(),
                          "write position (vector, m) and type (int32) for every particle");
        if (s.particles.field(name).info.type != type)
            throw IoError(fmt::format("particle field '{}' is stored as {}, expected {}", name,
                                      toString(s.particles.field(name).info.type), toString(type)),
                          state.file().string(),
                          "see the layout in libfvp/preprocessing/InitialParticles.hpp");
    }
    if (!state.has("particles.spacing"))
        throw IoError("the state file has no particle spacing 'particles.spacing'",
                      state.file().string(), "write the initial particles with particleGen");
    s.spacing = state.getReal("particles.spacing");
    if (state.has("particles.groups"))
        s.groups = splitLines(state.getString("particles.groups"));
    if (state.has("particles.lattice"))
        s.lattice = state.getString("particles.lattice");
    if (state.has("particles.domain.min") && state.has("particles.domain.max")) {
        const auto lo = state.getReals("particles.domain.min");
        const auto hi = state.getReals("particles.domain.max");
        if (lo.size() == dim && hi.size() == dim) {
            s.hasDomain = true;
            s.domainMin = Vector(lo[0], lo[1]);
            s.domainMax = Vector(hi[0], hi[1]);
        }
    }
    return s;
}

FvpSystem::FvpSystem(FvpSettings settings, FluidState fluid, double maxDeltaT, Timers* timers)
    : settings_(std::move(settings)), particles_(std::move(fluid.particles)),
      groups_(std::move(fluid.groups)), groupsEntry_(join(groups_, "\n")),
      lattice_(std::move(fluid.lattice)), f_(std::make_unique<Fields>(Fields::add(particles_))),
      maxDeltaT_(maxDeltaT), timers_(timers),
      controller_(settings_.courant, settings_.recoverySteps, maxDeltaT) {
    // Outside a nanometre to a kilometre the kernel's lattice sums under- or overflow, and no
    // case is at such scales: a corrupted state, not a case (found by fuzzStateReader).
    constexpr double minSpacing = 1e-9, maxSpacing = 1e3;
    if (!(fluid.spacing >= minSpacing && fluid.spacing <= maxSpacing))
        throw IoError(
            fmt::format("the particle spacing {} m of the state is outside [{:g}, {:g}] m",
                        fluid.spacing, minSpacing, maxSpacing),
            "particles.spacing", "regenerate the case with particleGen");
    kernel_ = KernelFactory::instance().create(settings_.kernel, fluid.spacing);
    // n0 is the kernel's sum over its lattice: on the other lattice every particle would be
    // "compressed" or "expanded" by a few per cent from the first step.
    if (!lattice_.empty() && (lattice_ == "triangular") != kernel_->triangularLattice())
        throw settings_.schemes.error(
            "kernel",
            fmt::format("the initial particles are on the {} lattice (particleGenDict lattice), "
                        "the kernel's n0 is that of the {} one",
                        lattice_, kernel_->triangularLattice() ? "triangular" : "square"),
            fmt::format("give the kernel lattice: {} in system/fvpSchemes.yaml (kernel: {{ type: "
                        "..., <type>: {{ lattice: {} }} }}), or regenerate the particles",
                        lattice_, lattice_));
    if (settings_.hasSurfaceKernel) {
        surfaceKernel_ = KernelFactory::instance().create(settings_.surfaceKernel, fluid.spacing);
        if (surfaceKernel_->cutoff() > kernel_->cutoff())
            throw settings_.schemes.dict("freeSurface")
                .error("kernel", "the free-surface kernel reaches further than the scheme's kernel",
                       "use a reOverDl at most the scheme kernel's");
        if (surfaceKernel_->triangularLattice() != kernel_->triangularLattice())
            throw settings_.schemes.dict("freeSurface")
                .error("kernel",
                       fmt::format("the free-surface kernel's lattice ({}) is not the scheme "
                                   "kernel's ({}): both measure n against the initial particles",
                                   surfaceKernel_->triangularLattice() ? "triangular" : "square",
                                   kernel_->triangularLattice() ? "triangular" : "square"),
                       "give both kernels the same 'lattice'");
    }
    coeffs_ = operatorCoefficients(*kernel_, settings_.laplacianNormalisation);
    verlet_.setSkin(settings_.neighbourSkin * fluid.spacing);
    constants_.spacing = fluid.spacing;
    constants_.cutoff = kernel_->cutoff();
    constants_.n0 = kernel_->n0();
    constants_.density = settings_.density;
    constants_.viscosity = settings_.viscosity;
    constants_.gravity = settings_.gravity;
    constants_.particleVolume = kernel_->controlVolume().volume;
    pressureSolver_ = LinearSolverFactory::instance().create(settings_.pressureSolver);
    viscousSolver_ = LinearSolverFactory::instance().create(settings_.viscousSolver);
    hasDomain_ = settings_.hasDomain || fluid.hasDomain;
    domainMin_ = settings_.hasDomain ? settings_.domainMin : fluid.domainMin;
    domainMax_ = settings_.hasDomain ? settings_.domainMax : fluid.domainMax;
    if (std::any_of(settings_.periodic.begin(), settings_.periodic.end(),
                    [](bool b) { return b; })) {
        // FvpSettings guarantees the domain of fvpProperties.yaml; it is the period box.
        box_ = PeriodicBox(domainMin_, domainMax_, settings_.periodic);
        const double re = kernel_->cutoff();
        for (int k = 0; k < dim; ++k)
            if (box_.periodic(k) && !(box_.length(k) >= 3.0 * re))
                throw settings_.properties.error(
                    "periodic",
                    fmt::format("the period along {} is {:g} m, shorter than 2 r_e + one cell "
                                "= 3 r_e = {:g} m (r_e = {:g} m): the minimum image of a "
                                "neighbour would not be unique",
                                k == 0 ? "x" : "y", box_.length(k), 3.0 * re, re),
                    fmt::format("lengthen the domain along {} to at least {:g} m ({:g} "
                                "spacings), or reduce the kernel's reOverDl",
                                k == 0 ? "x" : "y", 3.0 * re, std::ceil(3.0 * re / fluid.spacing)));
    }

    const std::size_t n = at(particles_.size());
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t t = f_->type[i];
        if (t < 0 || t >= numParticleTypes)
            throw IoError(fmt::format("particle {} has the unknown type code {}", i, t),
                          "particles/type",
                          fmt::format("valid codes 0..{}: {}", numParticleTypes - 1,
                                      join(particleTypeNames())));
        if (f_->group[i] >= static_cast<std::int32_t>(groups_.size()))
            throw IoError(fmt::format("particle {} is in group {}, but the state names only {} "
                                      "groups",
                                      i, f_->group[i], groups_.size()),
                          "particles/group", "regenerate the case with particleGen");
        if (box_.any() && t != static_cast<std::int32_t>(ParticleType::Inactive)) {
            const Vector& x = f_->position[i];
            if (!box_.holds(x))
                throw settings_.properties.error(
                    "periodic",
                    fmt::format("{} particle {} at ({:.6g}, {:.6g}) m lies outside the periodic "
                                "box [{:g}, {:g}] x [{:g}, {:g}] m along a periodic axis",
                                toString(static_cast<ParticleType>(t)), i, x.x(), x.y(),
                                domainMin_.x(), domainMax_.x(), domainMin_.y(), domainMax_.y()),
                    "generate the particles inside domain.min..max along periodic axes (no "
                    "walls across a periodic axis: e.g. a tank with walls: [floor, top])");
            f_->position[i] = box_.wrap(x); // a particle on the max face is the one on min
        }
    }
    if (settings_.dynamicStabilizer.enabled &&
        !(settings_.dynamicStabilizer.distance * fluid.spacing < kernel_->cutoff()))
        throw settings_.schemes.dict("dynamicStabilizer")
            .error("distance",
                   fmt::format("the dynamic stabilizer's distance {:g} dl reaches the kernel's "
                               "r_e = {:g} dl: its pairs are found in the neighbour list of r_e",
                               settings_.dynamicStabilizer.distance, kernel_->reOverDl()),
                   "use a distance below reOverDl (at most 1)");
    if (settings_.dummyUnknowns && settings_.dummyPressure)
        throw settings_.schemes.error(
            "dummyPressure",
            "dummyPressure (extrapolated dummy pressure) and ppe.dummyUnknowns (solved dummy "
            "pressure) both set the dummies' pressure",
            "choose one of them");
    setUpGroups();
    rho_.assign(n, settings_.density);
    mu_.assign(n, settings_.viscosity);
    forces_.assign(groups_.size(), BoundaryForce{});
    report_.pressureIterations.reserve(static_cast<std::size_t>(settings_.nCorrectors));
    report_.pressureResiduals.reserve(static_cast<std::size_t>(settings_.nCorrectors));
}

FvpSystem::~FvpSystem() = default;

void FvpSystem::setUpGroups() {
    motion_.clear();
    motion_.resize(groups_.size());
    for (const ModelChoice& m : settings_.motions) {
        const auto it = std::find(groups_.begin(), groups_.end(), m.instanceName);
        if (it == groups_.end())
            throw settings_.properties.error(
                "motion",
                fmt::format("motion '{}' names no boundary group of the case.{}", m.instanceName,
                            didYouMean(m.instanceName, groups_)),
                groups_.empty() ? "the case has no boundary groups"
                                : fmt::format("groups: {}", join(groups_)));
        motion_[at(it - groups_.begin())] = PrescribedMotion::Factory::instance().create(m);
    }
}

void FvpSystem::readState(const StateReader& state, double initialDeltaT) {
    removedFluid_ =
        state.has("fvp.removedFluid") ? static_cast<Label>(state.getInt("fvp.removedFluid")) : 0;
    if (state.has("fvp.timeStep.deltaT")) {
        controller_.restore(state.getReal("fvp.timeStep.deltaT"),
                            static_cast<long>(state.getInt("fvp.timeStep.quietSteps")),
                            state.getString("fvp.timeStep.limitedBy"));
    } else {
        // First start: the CFL of the initial velocities.
        buildNeighbours(f_->position, true);
        controller_.start(initialDeltaT, courantRate());
    }
}

void FvpSystem::writeState(StateWriter& state) const {
    state.putParticles(prefix, particles_);
    state.put("particles.spacing", constants_.spacing);
    state.put("particles.groups", groupsEntry_);
    if (!lattice_.empty())
        state.put("particles.lattice", lattice_);
    if (hasDomain_) {
        const double lo[] = {domainMin_.x(), domainMin_.y()};
        const double hi[] = {domainMax_.x(), domainMax_.y()};
        state.put("particles.domain.min", std::span<const double>(lo));
        state.put("particles.domain.max", std::span<const double>(hi));
    }
    state.put("fvp.timeStep.deltaT", controller_.deltaT());
    state.put("fvp.timeStep.quietSteps", static_cast<std::int64_t>(controller_.quietSteps()));
    state.put("fvp.timeStep.limitedBy", controller_.limitedBy());
    state.put("fvp.removedFluid", static_cast<std::int64_t>(removedFluid_));
}

double FvpSystem::maxDeltaT(double t) const {
    double dt = controller_.deltaT();
    for (const auto& m : motion_)
        if (m) {
            const double next = m->nextEvent(t);
            if (next < great && next > t)
                dt = std::min(dt, next - t);
        }
    return dt;
}

void FvpSystem::moveBoundaries(double t, double dt) {
    const std::size_t n = at(particles_.size());
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t g = f_->group[i];
        if (!isPrescribedType(f_->type[i]))
            continue;
        const PrescribedMotion* m = g >= 0 ? motion_[at(g)].get() : nullptr;
        if (!m) {
            f_->velocity[i] = Vector::Zero();
            continue;
        }
        // Evaluated a hair after the step's start so that an event at t counts as passed.
        const double eps = 1e-9 * dt;
        if (!m->present(t + dt - eps)) {
            f_->type[i] = static_cast<std::int32_t>(ParticleType::Inactive);
            f_->velocity[i] = Vector::Zero();
            continue;
        }
        const Vector step = m->displacement(t + dt) - m->displacement(t);
        f_->position[i] = box_.wrap(f_->position[i] + step);
        f_->velocity[i] = step / dt;
        if (!insideDomain(f_->position[i])) {
            f_->type[i] = static_cast<std::int32_t>(ParticleType::Inactive);
            f_->velocity[i] = Vector::Zero();
        }
    }
}

void FvpSystem::buildNeighbours(std::span<const Vector> x, bool newOrder) {
    auto scope = timedScope(timers_, "neighbours");
    const std::size_t n = x.size();
    active_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        active_[i] = f_->type[i] != static_cast<std::int32_t>(ParticleType::Inactive) ? 1 : 0;
    verlet_.update(x, kernel_->cutoff(), box_, active_);
    resizeWithSlack(w_, at(neighbours().totalPairs()));
    ops::pairWeights(*kernel_, neighbours(), w_, weightCursor_);
    resizeWithSlack(invR_, w_.size());
    ops::inverseDistances(neighbours(), coeffs_, invR_);
    viscousCoefficientsCurrent_ = false;
    if (settings_.pressureOrderingBands && (newOrder || spatialOrder_.order().size() != n))
        spatialOrder_.compute(x, kernel_->cutoff());
}

void FvpSystem::detectSurface() {
    const Stencil st(neighbours(), w_, f_->type, invR_);
    const std::size_t n = at(particles_.size());
    n_.resize(n);
    ops::numberDensity(st, n_);
    double n0s = kernel_->n0();
    Label latticeNeighbours = kernel_->lattice().neighbours;
    std::span<const double> nDetect = n_;
    if (surfaceKernel_) {
        numberDensityOver(neighbours(), f_->type, *surfaceKernel_, box_, xStar_, nSurface_);
        nDetect = nSurface_;
        n0s = surfaceKernel_->n0();
        latticeNeighbours = surfaceKernel_->lattice().neighbours;
    }
    const double reS = surfaceKernel_ ? surfaceKernel_->cutoff() : kernel_->cutoff();
    surface_.resize(n);
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    const auto dist = neighbours().distances();
    const auto sep = neighbours().separations();
    const double dl = constants_.spacing;
    const bool fvpParallel = useThreads(static_cast<long>(n));
    parallelFor(n, fvpParallel, [&](std::size_t i) {
        const std::int32_t t = f_->type[i];
        if (!enters(Sum::Pressure, t)) {
            surface_[i] = 0;
            return;
        }
        bool flagged = nDetect[i] < settings_.beta * n0s;
        if (flagged && settings_.neighbourRatio > 0) {
            Label count = 0;
            for (Label q = offsets[i]; q < offsets[i + 1]; ++q)
                count += dist[at(q)] < reS ? 1 : 0;
            flagged = static_cast<double>(count) <
                      settings_.neighbourRatio * static_cast<double>(latticeNeighbours);
        }
        if (flagged && settings_.centroidShift > 0) {
            Vector m = Vector::Zero();
            double sw = 0.0;
            for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
                if (!enters(Sum::NumberDensity, f_->type[at(idx[at(q)])]))
                    continue;
                const double wq = w_[at(q)];
                m += wq * sep[at(q)];
                sw += wq;
            }
            flagged = sw <= 0.0 || m.norm() / sw > settings_.centroidShift * dl;
        }
        surface_[i] = flagged ? 1 : 0;
    });
    report_.surfaceParticles =
        parallelSum<Label>(n, fvpParallel, [&](std::size_t i) { return Label(surface_[i]); });
    nearSurface_.resize(n);
    parallelFor(n, fvpParallel, [&](std::size_t i) {
        std::uint8_t near = surface_[i];
        for (Label q = offsets[i]; q < offsets[i + 1] && !near; ++q)
            near = surface_[at(idx[at(q)])];
        nearSurface_[i] = near;
    });
}

void FvpSystem::setPressureTypes() {
    // With ppe.dummyUnknowns the dummy layers are pressure particles like the wall row (their
    // own free-surface flag stays 0: detectSurface looks at the true type).
    pressureTypes_.assign(f_->type.begin(), f_->type.end());
    if (!settings_.dummyUnknowns)
        return;
    const std::int32_t dummy = static_cast<std::int32_t>(ParticleType::Dummy);
    for (std::int32_t& t : pressureTypes_)
        if (t == dummy)
            t = static_cast<std::int32_t>(ParticleType::Wall);
}

void FvpSystem::provisionalVelocity(double dt, std::span<const Vector> uStar) {
    const std::size_t n = at(particles_.size());
    uTilde_.resize(n);
    visc_.assign(n, Vector::Zero());
    const Stencil st(neighbours(), w_, f_->type, invR_);
    if (settings_.viscosityTreatment != ViscosityTreatment::None && settings_.viscosity > 0.0) {
        // The coefficients serve the implicit solve of this corrector too (solveVelocity).
        resizeWithSlack(c_, w_.size());
        ops::viscousCoefficients(st, coeffs_, settings_.wallSlip, mu_, c_);
        viscousCoefficientsCurrent_ = true;
        ops::viscousTerm(st, c_, uStar, visc_);
    }
    boundaryNormals(normal_);
    for (std::size_t i = 0; i < n; ++i)
        uTilde_[i] = moves(static_cast<Label>(i))
                         ? Vector(uStart_[i] + dt * settings_.gravity + (dt / rho_[i]) * visc_[i])
                         : normalVelocity(i);
}

void FvpSystem::boundaryNormals(std::vector<Vector>& out) const {
    // n_i of a wall or plate particle, the unit normal of its face into the fluid: the one the
    // generator wrote (faceNormal; exact also at the ends of a plate, where the fluid and the
    // dummies lie to one side), else away from the w-weighted mean of the dummy particles of
    // its own group (the layers behind the face, METHOD §5.3), else towards its moving
    // neighbours. Zero when none exists. Boundary motion is a translation, so a written normal
    // stays valid.
    const std::size_t n = at(particles_.size());
    out.assign(n, Vector::Zero());
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    const auto sep = neighbours().separations();
    const std::int32_t dummy = static_cast<std::int32_t>(ParticleType::Dummy);
    for (std::size_t i = 0; i < n; ++i) {
        if (moves(static_cast<Label>(i)) || !isPrescribedType(f_->type[i]))
            continue;
        if (f_->faceNormal[i].squaredNorm() > 0.0) {
            out[i] = f_->faceNormal[i].normalized();
            continue;
        }
        if (f_->type[i] == dummy)
            continue;
        Vector behind = Vector::Zero(), towardsFluid = Vector::Zero();
        for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
            const std::size_t j = at(idx[at(q)]);
            if (f_->type[j] == dummy && f_->group[j] == f_->group[i])
                behind += w_[at(q)] * sep[at(q)];
            else if (moves(static_cast<Label>(j)))
                towardsFluid += w_[at(q)] * sep[at(q)];
        }
        const Vector dir = behind.norm() > 0.0 ? Vector(-behind) : towardsFluid;
        const double norm = dir.norm();
        if (norm > 0.0)
            out[i] = dir / norm;
    }
}

Vector FvpSystem::normalVelocity(std::size_t i) const {
    // A wall moving along itself (the plate pulled up along its face, METHOD §5.4) does not
    // push fluid: only the face-normal part of its velocity is a volume flux, so only that part
    // enters the velocity-based PPE sources. The full velocity stays in the viscous terms
    // (no-slip drag).
    const Vector& u = f_->velocity[i];
    const Vector& nf = normal_[i];
    return u.dot(nf) * nf;
}

void FvpSystem::ppeSource(double dt, long corrector) {
    const std::size_t n = at(particles_.size());
    const Stencil st(neighbours(), w_, pressureTypes_, invR_);
    source_.assign(n, 0.0);
    const double n0 = kernel_->n0();
    const PpeSource kind = settings_.ppeSource;
    auto densityOn = [&](std::span<const Vector> x, std::vector<double>& out) {
        numberDensityOver(neighbours(), f_->type, *kernel_, box_, x, out);
    };
    switch (kind) {
    case PpeSource::DivPaper: {
        std::vector<Vector>& u = sourceWork_;
        u.assign(uStart_.begin(), uStart_.end());
        for (std::size_t i = 0; i < n; ++i)
            if (!moves(static_cast<Label>(i)))
                u[i] = normalVelocity(i);
        ops::divergence(st, coeffs_, u, source_);
        for (double& s : source_)
            s /= dt;
        break;
    }
    case PpeSource::DivProj:
    case PpeSource::Blend: {
        ops::divergence(st, coeffs_, uTilde_, source_);
        for (double& s : source_)
            s /= dt;
        if (kind == PpeSource::Blend) {
            if (corrector == 0)
                densityOn(xStart_, nStart_);
            for (std::size_t i = 0; i < n; ++i)
                source_[i] -= settings_.ppeGamma / (dt * dt) * (nStart_[i] - n0) / n0;
        }
        break;
    }
    case PpeSource::Pnd: {
        if (corrector == 0) {
            std::vector<Vector>& x = sourceWork_;
            x.assign(xStart_.begin(), xStart_.end());
            for (std::size_t i = 0; i < n; ++i)
                x[i] = moves(static_cast<Label>(i)) ? Vector(xStart_[i] + dt * uTilde_[i])
                                                    : f_->position[i];
            densityOn(x, nStart_); // n~ on r~, fixed during PISO
        }
        for (std::size_t i = 0; i < n; ++i)
            source_[i] = -settings_.ppeGamma / (dt * dt) * (nStart_[i] - n0) / n0;
        break;
    }
    case PpeSource::Hs:
    case PpeSource::HsEcs: {
        std::vector<double>& rate = rate_;
        rate.resize(n);
        ops::numberDensityRate(st, *kernel_, coeffs_, uTilde_, rate);
        if (kind == PpeSource::HsEcs && corrector == 0)
            densityOn(xStart_, nStart_);
        for (std::size_t i = 0; i < n; ++i) {
            double r = rate[i];
            if (kind == PpeSource::HsEcs) {
                const double eps = (nStart_[i] - n0) / n0;
                r += std::abs(eps) * rate[i] + std::abs(rate[i]) * eps;
            }
            source_[i] = -r / (n0 * dt);
        }
        break;
    }
    }
    if (settings_.projection == Projection::Consistent &&
        (kind == PpeSource::DivPaper || kind == PpeSource::DivProj || kind == PpeSource::Blend))
        addProjectionDefect();
}

NumericalError FvpSystem::solverError(const char* system, const LinearSolveReport& r, double t,
                                      long stepIndex, long corrector) const {
    return NumericalError(
        fmt::format("the {} system did not converge: relative residual {:.3e} after {} "
                    "iterations (tolerance {:.1e}) in PISO corrector {}",
                    system, r.residual, r.iterations,
                    std::string(system) == "pressure" ? pressureSolver_->tolerance()
                                                      : viscousSolver_->tolerance(),
                    corrector + 1),
        fmt::format("{} solver '{}'", system,
                    std::string(system) == "pressure" ? pressureSolver_->name()
                                                      : viscousSolver_->name()),
        stepIndex, t,
        "raise maxIterations in system/fvpSolution.yaml, reduce deltaT, or enable "
        "ppe.compressibility (a fluid region without free surface makes the PPE singular)");
}

NumericalError FvpSystem::noReferencePressureError(double t, long stepIndex, long corrector) const {
    return NumericalError(
        fmt::format("no particle of the pressure system is on the free surface in PISO "
                    "corrector {} (n_i >= beta n0 everywhere): without a p = 0 particle the "
                    "PPE fixes the pressure only up to a constant and is singular",
                    corrector + 1),
        "pressure system", stepIndex, t,
        "a fluid without a free surface (a closed box) needs ppe.compressibility > 0 (e.g. "
        "tutorials/fvp/poiseuille); a free surface whose top row was compressed above beta n0 "
        "needs the 2.1 dl surface kernel (freeSurface.kernel, METHOD §5.1) or a larger "
        "freeSurface.beta");
}

void FvpSystem::solvePressure(double dt, double t, long stepIndex, long corrector) {
    const std::size_t n = at(particles_.size());
    const Stencil st(neighbours(), w_, pressureTypes_, invR_);
    {
        auto scope = timedScope(timers_, "assembly");
        resizeWithSlack(a_, w_.size());
        ops::ppeCoefficients(st, coeffs_, rho_, a_);
        unknown_.resize(n);
        bool anyDirichlet = false, anyUnknown = false;
        for (std::size_t i = 0; i < n; ++i) {
            const std::int32_t ty = pressureTypes_[i];
            const bool inPpe = ty >= 0 && ty < numParticleTypes &&
                               traits(static_cast<ParticleType>(ty)).ppeUnknown;
            unknown_[i] = inPpe && !surface_[i] ? 1 : 0;
            anyDirichlet = anyDirichlet || (inPpe && surface_[i]);
            anyUnknown = anyUnknown || unknown_[i];
        }
        // (No unknown at all, every fluid particle gone: nothing to solve, nothing singular.)
        if (anyUnknown && !anyDirichlet && settings_.compressibility == 0.0)
            throw noReferencePressureError(t + dt, stepIndex, corrector);
        if (settings_.pressureOrderingBands)
            pressureMap_.build(unknown_, spatialOrder_.order());
        else
            pressureMap_.build(unknown_);
        diag_.assign(n, settings_.compressibility / (dt * dt));
        assembleSymmetric(neighbours(), pressureMap_, a_, diag_, A_, assemblyScratch_);
        const int m = pressureMap_.size();
        resizeWithSlack(b_, at(m));
        resizeWithSlack(x_, at(m));
        for (int k = 0; k < m; ++k) {
            const std::size_t i = at(pressureMap_.particle(k));
            b_[k] = -source_[i];
            x_[k] = f_->pressureGuess[i];
        }
    }
    report_.unknowns = pressureMap_.size();
    LinearSolveReport r;
    {
        // The preconditioner, apart from the iterations: correctors after the first may keep
        // the one built for their step (iccg reuseFactor, boomerAMG reuseHierarchy) when the
        // unknowns are those it was built for.
        auto scope = timedScope(timers_, "pressure setup");
        const auto unknowns = pressureMap_.particles();
        if (corrector > 0 && std::ranges::equal(unknowns, factoredUnknowns_)) {
            pressureSolver_->updateMatrix(A_.view());
        } else {
            pressureSolver_->setMatrix(A_.view());
            assignWithSlack(factoredUnknowns_, unknowns.begin(), unknowns.end());
        }
    }
    {
        auto scope = timedScope(timers_, "pressure solve");
        r = pressureSolver_->solve(asVector(b_), asVector(x_));
    }
    report_.pressureIterations.push_back(r.iterations);
    report_.pressureResiduals.push_back(r.residual);
    if (!r.converged || !std::isfinite(r.residual))
        throw solverError("pressure", r, t + dt, stepIndex, corrector); // the step's end
    for (std::size_t i = 0; i < n; ++i) {
        f_->pressureGuess[i] = 0.0;
        f_->pressure[i] = 0.0;
    }
    for (int k = 0; k < pressureMap_.size(); ++k) {
        const std::size_t i = at(pressureMap_.particle(k));
        f_->pressureGuess[i] = x_[k];
        f_->pressure[i] = settings_.clipNegative ? std::max(x_[k], 0.0) : x_[k];
    }
}

void FvpSystem::solveVelocity(double dt, double t, long stepIndex) {
    const std::size_t n = at(particles_.size());
    const Stencil st(neighbours(), w_, f_->type, invR_);
    accel_.resize(n);
    {
        auto scope = timedScope(timers_, "assembly");
        pressureAccelerationOf(f_->pressure, accel_);
    }
    const bool viscous = settings_.viscosity > 0.0;
    if (settings_.viscosityTreatment != ViscosityTreatment::Implicit || !viscous) {
        // Explicit (or no) viscosity: the viscous term of u~ is already in visc_.
        const bool explicitVisc =
            settings_.viscosityTreatment == ViscosityTreatment::Explicit && viscous;
        for (std::size_t i = 0; i < n; ++i)
            if (moves(static_cast<Label>(i)))
                uStar_[i] = uStart_[i] +
                            dt * (accel_[i] + settings_.gravity +
                                  (explicitVisc ? Vector(visc_[i] / rho_[i]) : Vector::Zero()));
        return;
    }
    {
        auto scope = timedScope(timers_, "assembly");
        if (!viscousCoefficientsCurrent_) {
            resizeWithSlack(c_, w_.size());
            ops::viscousCoefficients(st, coeffs_, settings_.wallSlip, mu_, c_);
            viscousCoefficientsCurrent_ = true;
        }
        unknown_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            unknown_[i] = moves(static_cast<Label>(i)) &&
                                  f_->type[i] != static_cast<std::int32_t>(ParticleType::Inactive)
                              ? 1
                              : 0;
        velocityMap_.build(unknown_);
        diag_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            diag_[i] = rho_[i] / dt;
        assembleSymmetric(neighbours(), velocityMap_, c_, diag_, M_, assemblyScratch_);
        viscousSolver_->setMatrix(M_.view());
    }
    const int m = velocityMap_.size();
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    resizeWithSlack(rhs_, at(m));
    resizeWithSlack(sol_, at(m));
    for (int d = 0; d < dim; ++d) {
        {
            auto scope = timedScope(timers_, "assembly");
            parallelFor(m, useThreads(m), [&](int k) {
                const std::size_t i = at(velocityMap_.particle(k));
                double r =
                    rho_[i] / dt * uStart_[i][d] + rho_[i] * (accel_[i][d] + settings_.gravity[d]);
                // Dirichlet neighbours (prescribed velocities) move to the right-hand side.
                for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
                    const std::size_t j = at(idx[at(q)]);
                    if (velocityMap_.index(static_cast<Label>(j)) < 0 && c_[at(q)] != 0.0)
                        r += c_[at(q)] * f_->velocity[j][d];
                }
                rhs_[at(k)] = r;
                sol_[at(k)] = uStar_[i][d];
            });
        }
        LinearSolveReport r;
        {
            auto scope = timedScope(timers_, "viscous solve");
            r = viscousSolver_->solve(asVector(rhs_), asVector(sol_));
        }
        report_.viscousIterations += r.iterations;
        report_.viscousResidual = std::max(report_.viscousResidual, r.residual);
        if (!r.converged || !std::isfinite(r.residual))
            throw solverError("viscous", r, t + dt, stepIndex,
                              static_cast<long>(report_.pressureIterations.size()) - 1);
        for (int k = 0; k < m; ++k)
            uStar_[at(velocityMap_.particle(k))][d] = sol_[k];
    }
}

void FvpSystem::pressureAccelerationOf(std::span<const double> p, std::vector<Vector>& a) {
    a.resize(p.size());
    std::span<const double> pg = p;
    std::span<const std::int32_t> types = f_->type;
    if (settings_.dummyUnknowns) {
        types = pressureTypes_; // the dummies' solved pressures enter as wall particles'
    } else if (settings_.dummyPressure) {
        extrapolateDummyPressure(p);
        pg = gradientPressure_;
        types = gradientTypes_;
    }
    const Stencil st(neighbours(), w_, types, invR_);
    if (settings_.hydrostaticSplit) {
        // p = q + h, h = rho_l g.r on the current positions r*: the form acts on q, the
        // corrected gradient on h (rho_l g exactly wherever B_i is regular).
        const std::size_t n = pg.size();
        pDynamic_.resize(n);
        pHydro_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            pHydro_[i] = settings_.density * settings_.gravity.dot(xStar_[i]);
            pDynamic_[i] = pg[i] - pHydro_[i];
        }
        accelHydro_.resize(n);
        ops::pressureAcceleration(st, coeffs_, GradientForm::Corrected, settings_.gradientDensity,
                                  pHydro_, rho_, accelHydro_);
        ops::pressureAcceleration(st, coeffs_, settings_.pressureGradient,
                                  settings_.gradientDensity, pDynamic_, rho_, a);
        for (std::size_t i = 0; i < n; ++i)
            a[i] += accelHydro_[i];
    } else {
        ops::pressureAcceleration(st, coeffs_, settings_.pressureGradient,
                                  settings_.gradientDensity, pg, rho_, a);
    }
    if (settings_.hasSurfaceGradient &&
        (settings_.hydrostaticSplit || settings_.surfaceGradient != settings_.pressureGradient)) {
        accelSurface_.resize(p.size());
        ops::pressureAcceleration(st, coeffs_, settings_.surfaceGradient, settings_.gradientDensity,
                                  pg, rho_, accelSurface_);
        for (std::size_t i = 0; i < a.size(); ++i)
            if (nearSurface_[i])
                a[i] = accelSurface_[i];
    }
}

void FvpSystem::addProjectionDefect() {
    // Consistent projection [ours, the corrector of Issa's PISO, METHOD §6.3]: the PPE operator
    // L (eq. 20) is not the divergence of the pressure acceleration that moves the particles
    // (L != D G: kappa_L, the wider stencil of D G, and at walls the flux of L is r/R times
    // that of D G), so L p = div(u~)/dt leaves a residual divergence div(u~ + dt a^p(p)) != 0
    // every step; at a floor it is a steady inflow of ~0.6 g dt that compresses the fluid.
    // Solving L p_new = div(u~)/dt + [L p_k + div a^p(p_k)] with the latest pressure p_k
    // (the previous corrector's, or the previous step's in the first corrector) is a defect
    // correction whose fixed point satisfies div(u~ + dt a^p(p)) = 0 with the operators used.
    const std::size_t n = at(particles_.size());
    const Stencil st(neighbours(), w_, f_->type, invR_);
    pLatest_.assign(f_->pressure.begin(), f_->pressure.end());
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t ty = f_->type[i];
        const bool unknown = ty >= 0 && ty < numParticleTypes &&
                             traits(static_cast<ParticleType>(ty)).ppeUnknown && !surface_[i];
        if (!unknown)
            pLatest_[i] = 0.0; // Dirichlet (or absent) under the current flags
    }
    pressureAccelerationOf(pLatest_, accelLatest_);
    for (std::size_t i = 0; i < n; ++i)
        if (!moves(static_cast<Label>(i)))
            accelLatest_[i] = Vector::Zero(); // prescribed velocities do not feel p
    defect_.resize(n);
    ops::divergence(st, coeffs_, accelLatest_, defect_);
    for (std::size_t i = 0; i < n; ++i)
        source_[i] += defect_[i];
    ops::ppeOperator(st, coeffs_, rho_, pLatest_, defect_);
    for (std::size_t i = 0; i < n; ++i)
        source_[i] += defect_[i];
}

void FvpSystem::extrapolateDummyPressure(std::span<const double> p) {
    // METHOD §5.3 option [lit: PolyMPS]: a dummy particle takes the pressure of its nearest
    // wall (or plate) particle plus the hydrostatic difference, p_D = p_W + rho g.(r_D - r_W),
    // and enters the pressure gradient as a wall particle would (not the PPE or div u).
    const std::size_t n = at(particles_.size());
    gradientPressure_.assign(p.begin(), p.end());
    gradientTypes_.assign(f_->type.begin(), f_->type.end());
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    const auto dist = neighbours().distances();
    const auto sep = neighbours().separations();
    const std::int32_t dummy = static_cast<std::int32_t>(ParticleType::Dummy);
    const std::int32_t wall = static_cast<std::int32_t>(ParticleType::Wall);
    const std::int32_t plate = static_cast<std::int32_t>(ParticleType::Plate);
    for (std::size_t i = 0; i < n; ++i) {
        if (f_->type[i] != dummy)
            continue;
        double best = great;
        Label nearest = -1;
        for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
            const std::int32_t tj = f_->type[at(idx[at(q)])];
            if ((tj == wall || tj == plate) && dist[at(q)] < best) {
                best = dist[at(q)];
                nearest = q;
            }
        }
        if (nearest < 0)
            continue; // no wall particle within r_e: stays out of the gradient
        const std::size_t j = at(idx[at(nearest)]);
        // sep = r_j - r_i = r_W - r_D.
        gradientPressure_[i] = p[j] - settings_.density * settings_.gravity.dot(sep[at(nearest)]);
        gradientTypes_[i] = wall;
    }
}

void FvpSystem::shiftParticles(double dt) {
    // METHOD §12, ParticleShifting.hpp: every shift from the unmodified positions and
    // velocities, then applied (the result is independent of the order and thread count), over
    // the step's neighbour list (the last corrector's r*, within r_e), on r^{n+1}.
    const std::size_t n = at(particles_.size());
    const ShiftingOptions& o = settings_.shifting;
    resizeWithSlack(shift_, n);
    if (o.velocityCorrection)
        resizeWithSlack(shiftVelocity_, n);
    const ShiftingStats stats =
        particleShifts(neighbours(), *kernel_, box_, f_->position, f_->velocity, f_->type, surface_,
                       dt, o, shift_, shiftVelocity_);
    const std::int32_t fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    parallelFor(n, useThreads(static_cast<long>(n)), [&](std::size_t i) {
        if (f_->type[i] != fluid)
            return;
        f_->position[i] = box_.wrap(f_->position[i] + shift_[i]);
        if (o.velocityCorrection)
            f_->velocity[i] += shiftVelocity_[i];
    });
    report_.shifted = stats.shifted;
    report_.maxShift = stats.maxShift;
}

void FvpSystem::stabilize(double dt) {
    // METHOD §12, DynamicStabilizer.hpp: the corrections depend on the positions only, so all
    // are computed from the unmodified state before any velocity changes.
    const std::size_t n = at(particles_.size());
    resizeWithSlack(stabilizerVelocity_, n);
    report_.stabilized = dynamicStabilizerCorrections(
        neighbours(), box_, f_->position, f_->type, rho_,
        settings_.dynamicStabilizer.distance * constants_.spacing, dt, stabilizerVelocity_);
    const std::int32_t fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    parallelFor(n, useThreads(static_cast<long>(n)), [&](std::size_t i) {
        if (f_->type[i] == fluid)
            f_->velocity[i] += stabilizerVelocity_[i];
    });
}

void FvpSystem::collide() {
    // METHOD §12 [lit: Koshizuka & Oka 1996; MPS-Basic]: pairs closer than distance*dl that
    // approach exchange an inelastic impulse along e_ij; velocities are read from a copy so
    // the result does not depend on the particle order or the thread count.
    const std::size_t n = at(particles_.size());
    const double dmin = settings_.collisionDistance * constants_.spacing;
    const double e = settings_.collisionRestitution;
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    // Old values from the step's work arrays (no allocation in the step loop).
    const std::vector<Vector>& u0 = uStar_; // = velocities before the collision pass
    collisionX_.assign(f_->position.begin(), f_->position.end());
    const std::vector<Vector>& x0 = collisionX_;
    // Each particle writes only its own velocity and position: any thread, the same result.
    report_.collisions =
        parallelSum<Label>(n, useThreads(static_cast<long>(n)), [&](std::size_t i) {
            if (f_->type[i] != static_cast<std::int32_t>(ParticleType::Fluid))
                return Label(0);
            Label count = 0;
            Vector du = Vector::Zero(), dx = Vector::Zero();
            for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
                const std::size_t j = at(idx[at(q)]);
                if (f_->type[j] == static_cast<std::int32_t>(ParticleType::Inactive))
                    continue;
                const Vector rij = box_.minimumImage(x0[j] - x0[i]);
                const double r = rij.norm();
                if (r >= dmin || r <= 1e-12 * constants_.spacing)
                    continue;
                const Vector eij = rij / r;
                const bool partnerMoves = moves(static_cast<Label>(j));
                const double share = partnerMoves ? rho_[j] / (rho_[i] + rho_[j]) : 1.0;
                const double approach = (u0[j] - u0[i]).dot(eij); // < 0: approaching
                if (approach < 0.0)
                    du += (1.0 + e) * share * approach * eij;
                dx -= 0.5 * share * (dmin - r) * eij;
                ++count;
            }
            f_->velocity[i] += du;
            f_->position[i] = box_.wrap(f_->position[i] + dx);
            return count;
        });
}

WallPenetration FvpSystem::wallPenetration(std::size_t i, const Vector& x) const {
    // A step moves a particle less than dl/2, so a crossing of a wall row is caught within dl
    // behind its face line; what lies beyond the dummy layers of a plate (d <= -2.5 dl) is on
    // the plate's far side and is not a crossing.
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    WallPenetration deepest;
    for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
        const std::size_t j = at(idx[at(q)]);
        if (f_->type[j] == static_cast<std::int32_t>(ParticleType::Inactive) ||
            !enters(Sum::Pressure, f_->type[j]) || moves(static_cast<Label>(j)) ||
            normal_[j].squaredNorm() == 0.0)
            continue;
        const double d = box_.minimumImage(x - f_->position[j]).dot(normal_[j]);
        if (d < deepest.depth && d > -constants_.spacing) {
            deepest.depth = d;
            deepest.normal = normal_[j];
            deepest.wallVelocity = f_->velocity[j];
            deepest.found = true;
        }
    }
    return deepest;
}

void FvpSystem::guardWalls() {
    // [ours] A fluid particle behind the face line of a wall or plate particle has gone through
    // the wall row (squeezed between a body and the wall, or too fast for one step); behind the
    // row the dummies carry no pressure, so nothing would bring it back and it would leave the
    // tank. It is put back dl/2 in front of the deepest such wall particle and loses its
    // velocity into the wall (relative to the wall's). A particle in front of every wall row is
    // never touched, so runs without penetration are unchanged. Uses the step's neighbour list
    // and normals.
    const std::size_t n = at(particles_.size());
    const std::int32_t fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    const double half = 0.5 * constants_.spacing;
    // A fluid particle writes only itself and reads only walls and plates, which do not move
    // here: any thread, the same result.
    report_.wallGuards =
        parallelSum<Label>(n, useThreads(static_cast<long>(n)), [&](std::size_t i) {
            if (f_->type[i] != fluid)
                return Label(0);
            const WallPenetration w = wallPenetration(i, f_->position[i]);
            if (!w.found)
                return Label(0);
            f_->position[i] = box_.wrap(f_->position[i] + (half - w.depth) * w.normal);
            const double into = (f_->velocity[i] - w.wallVelocity).dot(w.normal);
            if (into < 0.0)
                f_->velocity[i] -= into * w.normal;
            return Label(1);
        });
}

void FvpSystem::computeBoundaryForces() {
    // Force of the fluid on each boundary group, per unit depth:
    //   pressure: the pressure of each wall/plate particle acting on its cell face,
    //             F = sum_i p_i dl^(d-1) n_i, n_i = direction from the w-weighted mean of its
    //             moving neighbours to the particle (the pmin pair terms are not antisymmetric,
    //             so their reaction is not the wall load; the face integral is);
    //   viscous:  minus the viscous pair terms sum_j V c_ij (u_j - u_i) the group gave the
    //             moving particles (antisymmetric, so this is the exact reaction).
    for (auto& fg : forces_)
        fg = BoundaryForce{};
    if (groups_.empty())
        return;
    const std::size_t n = at(particles_.size());
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    const double V = constants_.particleVolume;
    const double face = V / constants_.spacing; // dl^(d-1)
    const bool viscous =
        !c_.empty() && settings_.viscosityTreatment == ViscosityTreatment::Implicit;
    for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t g = f_->group[i];
        if (g < 0 || moves(static_cast<Label>(i)) ||
            f_->type[i] == static_cast<std::int32_t>(ParticleType::Inactive))
            continue;
        Vector viscousForce = Vector::Zero();
        if (viscous)
            for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
                const std::size_t j = at(idx[at(q)]);
                if (moves(static_cast<Label>(j)))
                    viscousForce += V * c_[at(q)] * (f_->velocity[j] - f_->velocity[i]);
            }
        if (enters(Sum::Pressure, f_->type[i]))
            forces_[at(g)].pressure -= (f_->pressure[i] * face) * normal_[i];
        forces_[at(g)].viscous += viscousForce;
    }
}

double FvpSystem::courantRate() const {
    // max |u_ij . e_ij| / rbar over listed pairs with a moving particle, on the current
    // positions (eq. 21); plus |u| / dl for the optional advection limit.
    const std::size_t n = at(particles_.size());
    const auto offsets = neighbours().offsets();
    const auto idx = neighbours().indices();
    const double R = coeffs_.radius;
    // A maximum is exact in any order: the same rate for any thread count.
    double rate = parallelMax(n, useThreads(static_cast<long>(n)), 0.0, [&](std::size_t i) {
        double ri = 0.0;
        if (!moves(static_cast<Label>(i)) &&
            f_->type[i] != static_cast<std::int32_t>(ParticleType::Plate))
            return ri;
        for (Label q = offsets[i]; q < offsets[i + 1]; ++q) {
            const std::size_t j = at(idx[at(q)]);
            const Vector rij = box_.minimumImage(f_->position[j] - f_->position[i]);
            const double r = rij.norm();
            if (r <= 1e-12 * constants_.spacing)
                continue;
            const double v = std::abs((f_->velocity[j] - f_->velocity[i]).dot(rij)) / r;
            ri = std::max(ri, v / std::max(r, R));
        }
        return ri;
    });
    if (settings_.advectionLimit > 0.0) {
        double umax = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            if (moves(static_cast<Label>(i)))
                umax = std::max(umax, f_->velocity[i].norm());
        rate = std::max(rate,
                        umax / (settings_.advectionLimit * constants_.spacing) * settings_.courant);
    }
    return rate;
}

void FvpSystem::updateController(double dt) {
    const double rate = courantRate();
    report_.courant = rate * dt;
    controller_.update(rate);
    report_.limitedBy = controller_.limitedBy();
}

void FvpSystem::checkFinite(double t, long stepIndex) const {
    const std::size_t n = at(particles_.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!moves(static_cast<Label>(i)))
            continue;
        const Vector& x = f_->position[i];
        const Vector& u = f_->velocity[i];
        if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(u.x()) ||
            !std::isfinite(u.y()) || !std::isfinite(f_->pressure[i]))
            throw NumericalError(
                fmt::format("particle {} has a non-finite position, velocity or pressure", i),
                fmt::format("{} particle {}", toString(static_cast<ParticleType>(f_->type[i])), i),
                stepIndex, t, "reduce deltaT or the CFL number (timeStep.courant)");
        if (!insideDomain(x))
            throw NumericalError(
                fmt::format("particle {} left the domain at ({:.6g}, {:.6g}) m", i, x.x(), x.y()),
                fmt::format("{} particle {}", toString(static_cast<ParticleType>(f_->type[i])), i),
                stepIndex, t,
                f_->type[i] == static_cast<std::int32_t>(ParticleType::Fluid)
                    ? "enlarge the domain (constant/fvpProperties.yaml domain, or particleGen's), "
                      "close the tank, or let such fluid go: leavingDomain: { fluid: remove } in "
                      "constant/fvpProperties.yaml"
                    : "enlarge the domain (constant/fvpProperties.yaml domain, or particleGen's), "
                      "or keep the bodies in the tank");
    }
}

double FvpSystem::removedFluidFraction() const {
    const auto remaining = static_cast<Label>(std::count(
        f_->type.begin(), f_->type.end(), static_cast<std::int32_t>(ParticleType::Fluid)));
    return static_cast<double>(removedFluid_) / static_cast<double>(remaining + removedFluid_);
}

bool FvpSystem::insideDomain(const Vector& x) const {
    return !hasDomain_ ||
           ((x.array() >= domainMin_.array()).all() && (x.array() <= domainMax_.array()).all());
}

void FvpSystem::removeLeavingFluid(double t, long stepIndex) {
    report_.removedTotal = removedFluid_;
    if (!hasDomain_ || !settings_.removeLeavingFluid)
        return;
    const auto fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    const std::size_t n = at(particles_.size());
    Label removed = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector& x = f_->position[i];
        // A non-finite particle is checkFinite's error, not an outflow.
        if (f_->type[i] != fluid || !x.allFinite() || insideDomain(x))
            continue;
        f_->type[i] = static_cast<std::int32_t>(ParticleType::Inactive);
        f_->velocity[i] = Vector::Zero();
        f_->pressure[i] = 0.0;
        f_->pressureGuess[i] = 0.0;
        report_.removedAt = x;
        ++removed;
    }
    if (removed == 0)
        return;
    removedFluid_ += removed;
    report_.removed = removed;
    report_.removedTotal = removedFluid_;
    const double fraction = removedFluidFraction();
    if (fraction > settings_.maxRemovedFraction)
        throw NumericalError(
            fmt::format("{} fluid particles ({:.3g} % of the fluid) have left the domain, more "
                        "than leavingDomain.maxFraction = {:g} %; the last at ({:.6g}, {:.6g}) m",
                        removedFluid_, 100.0 * fraction, 100.0 * settings_.maxRemovedFraction,
                        report_.removedAt.x(), report_.removedAt.y()),
            "fluid", stepIndex, t,
            "raise the walls or enlarge the domain (constant/fvpProperties.yaml domain, or "
            "particleGen's), or accept the loss: a larger leavingDomain.maxFraction");
}

void FvpSystem::setDensities(std::span<const double> rho) {
    FVP_CHECK(rho.size() == rho_.size(),
              InternalError(fmt::format("FvpSystem::setDensities with {} values for {} particles",
                                        rho.size(), rho_.size())));
    for (std::size_t i = 0; i < rho.size(); ++i)
        FVP_CHECK(rho[i] > 0.0 && std::isfinite(rho[i]),
                  InternalError(fmt::format("density {} of particle {}", rho[i], i)));
    rho_.assign(rho.begin(), rho.end());
}

void FvpSystem::advance(double t, double dt, long stepIndex) {
    advanceFluid(t, dt, stepIndex);
    finishStep(t, dt, stepIndex);
}

void FvpSystem::advanceFluid(double t, double dt, long stepIndex) {
    try {
        fluidStep(t, dt, stepIndex);
    } catch (const NumericalError& e) {
        if (e.step() >= 0)
            throw;
        // The linear solvers do not know the step: a factorisation or a non-finite matrix
        // entry is reported with the step and the time it ends at.
        throw NumericalError(e.message(), e.entity(), stepIndex, t + dt, e.hint());
    }
}

void FvpSystem::fluidStep(double t, double dt, long stepIndex) {
    FVP_CHECK(dt > 0.0, InternalError("FvpSystem::advance with a non-positive step"));
    report_.clear();
    report_.deltaT = dt;
    const std::size_t n = at(particles_.size());
    xStart_ = f_->position;
    uStart_ = f_->velocity;
    moveBoundaries(t, dt); // prescribed particles now hold r^{n+1}, u^{n+1}
    uStar_ = uStart_;
    for (std::size_t i = 0; i < n; ++i)
        if (!moves(static_cast<Label>(i)))
            uStar_[i] = f_->velocity[i];
    xStar_.resize(n);
    for (long k = 0; k < settings_.nCorrectors; ++k) {
        for (std::size_t i = 0; i < n; ++i)
            xStar_[i] = moves(static_cast<Label>(i)) ? box_.wrap(xStart_[i] + dt * uStar_[i])
                                                     : f_->position[i];
        // A NaN or Inf velocity shows here first, before the neighbour search would trip on it.
        for (std::size_t i = 0; i < n; ++i)
            if (!xStar_[i].allFinite())
                throw NumericalError(
                    fmt::format("particle {} has a non-finite position or velocity in PISO "
                                "corrector {}",
                                i, k + 1),
                    fmt::format("{} particle {}", toString(static_cast<ParticleType>(f_->type[i])),
                                i),
                    stepIndex, t + dt, "reduce deltaT or the CFL number (timeStep.courant)");
        // The unknowns keep the first corrector's numbering for the whole step (a function of
        // the step's initial state), so that a preconditioner may serve all correctors.
        buildNeighbours(xStar_, k == 0);
        {
            auto scope = timedScope(timers_, "assembly");
            detectSurface();
            setPressureTypes();
            provisionalVelocity(dt, uStar_);
            ppeSource(dt, k);
        }
        solvePressure(dt, t, stepIndex, k);
        solveVelocity(dt, t, stepIndex);
    }
    for (std::size_t i = 0; i < n; ++i) {
        f_->numberDensity[i] = n_[i];
        f_->freeSurface[i] = surface_[i];
        if (moves(static_cast<Label>(i))) {
            f_->position[i] = box_.wrap(xStart_[i] + dt * uStar_[i]);
            f_->velocity[i] = uStar_[i];
        }
    }
    {
        auto scope = timedScope(timers_, "forces");
        computeBoundaryForces();
    }
}

void FvpSystem::finishStep(double t, double dt, long stepIndex) {
    const std::size_t n = at(particles_.size());
    // The order is FvpSystem.hpp's (the end of the step): shifting, collision, stabilizer,
    // wall guard.
    if (settings_.shifting.type != Shifting::Off)
        shiftParticles(dt);
    // The collision pass reads the velocities before it from uStar_: now those of the end of
    // the step (solids: their rigid velocities from the coupling).
    std::copy(f_->velocity.begin(), f_->velocity.end(), uStar_.begin());
    if (settings_.collision)
        collide();
    if (settings_.dynamicStabilizer.enabled)
        stabilize(dt);
    if (settings_.wallGuard)
        guardWalls();
    removeLeavingFluid(t + dt, stepIndex);
    checkFinite(t + dt, stepIndex);
    double umax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (moves(static_cast<Label>(i)) && f_->velocity[i].norm() > umax) {
            umax = f_->velocity[i].norm();
            report_.maxSpeedAt = f_->position[i];
        }
    report_.maxSpeed = umax;
    updateController(dt);
}

void FvpSystem::printSetup(std::ostream& os) const {
    std::vector<Label> counts(numParticleTypes, 0);
    for (const std::int32_t t : f_->type)
        ++counts[at(t)];
    os << fmt::format("    particles: {} (", particles_.size());
    bool first = true;
    for (int t = 0; t < numParticleTypes; ++t)
        if (counts[at(t)] > 0) {
            os << (first ? "" : ", ") << counts[at(t)] << " "
               << toString(static_cast<ParticleType>(t));
            first = false;
        }
    os << ")\n";
    os << fmt::format("    spacing dl = {:g} m, kernel {} with r_e = {:g} m, n0 = {:.6f}, "
                      "kappa_L = {:.6f}\n",
                      constants_.spacing, kernel_->name(), kernel_->cutoff(), kernel_->n0(),
                      coeffs_.kappaL);
    os << fmt::format("    pressure solver {}, viscous solver {}, {} PISO correctors, PPE "
                      "source {}\n",
                      pressureSolver_->name(), viscousSolver_->name(), settings_.nCorrectors,
                      toString(settings_.ppeSource));
    for (std::size_t g = 0; g < groups_.size(); ++g)
        os << fmt::format("    group {:<16} {}\n", groups_[g],
                          motion_[g] ? motion_[g]->summary() : std::string("fixed"));
    if (hasDomain_)
        os << fmt::format("    domain [{:g}, {:g}] x [{:g}, {:g}] m{}\n", domainMin_.x(),
                          domainMax_.x(), domainMin_.y(), domainMax_.y(),
                          !box_.any()                            ? ""
                          : box_.periodic(0) && box_.periodic(1) ? ", periodic in x and y"
                          : box_.periodic(0)                     ? ", periodic in x"
                                                                 : ", periodic in y");
}

} // namespace fvp
