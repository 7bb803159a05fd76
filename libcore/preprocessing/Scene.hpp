// Pre-processing: what particleGen builds before the solver's state is written — rigid bodies
// (discs), particles (fluid, wall, dummy, plate) and the domain — and the generator family that
// fills it. Generators are registered by the physics libraries (libdem: cylinder stacks and
// packings; libfvp: fluid blocks, tanks, plates); particleGen runs them in the order of
// system/particleGenDict.yaml and refuses overlapping geometry.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libcore/util/Types.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fvp {

/// A rigid disc to be created. Its material indexes the materials of the solver's properties
/// (constant/demProperties.yaml, bodies.density); mass and inertia follow libdem's convention.
struct BodySpec {
    Vector position = Vector::Zero();
    double diameter = 0.0; ///< m
    std::int32_t material = 0;
    double angle = 0.0; ///< rad
    Vector velocity = Vector::Zero();
    double angularVelocity = 0.0;
    std::string source; ///< generator instance that made it (for error messages)
};

/// A fluid/boundary particle to be created. `type` uses libfvp's particle-type codes.
struct ParticleSpec {
    Vector position = Vector::Zero();
    Vector velocity = Vector::Zero();
    std::int32_t type = 0;
    std::int32_t group = -1;  ///< index into Scene::groups for boundary particles, -1 otherwise
    std::int64_t bodyId = -1; ///< owning body for solid particles, -1 otherwise
    Vector normal = Vector::Zero(); ///< boundary particles: unit face normal into the fluid
    std::int32_t origin = -1;       ///< index of the generator that made it (set by particleGen)
};

/// The lattice the generators place fluid and wall particles on (particleGenDict `lattice`).
enum class SceneLattice { Square, Triangular };

/// The equilateral triangular lattice of the square lattice's area dl^2 per node (2D): nearest
/// neighbours a = dl (4/3)^(1/4) apart, rows h = a sqrt(3)/2 apart, nodes
///     x = x0 + (i + 1/4 + (j mod 2)/2) a,   y = y0 + (j + 1/2) h
/// for the origin (x0, y0) (particleGenDict `latticeOrigin`): a line y = y0 + k h lies h/2 below
/// a row, as a floor line lies dl/2 below the square lattice's first row.
struct TriangularLattice {
    TriangularLattice(double dl, const Vector& origin);
    double side;   ///< a, m
    double row;    ///< h, m
    Vector origin; ///< (x0, y0), m
    /// Row index j of the first row above y (y0 + (j + 1/2) h > y).
    long firstRowAbove(double y) const;
    double rowY(long j) const;
    /// x of node i of row j.
    double nodeX(long i, long j) const;
    /// Index i of the first node of row j with nodeX > x.
    long firstNodeRightOf(double x, long j) const;

private:
    /// 1/4 + (j mod 2)/2: the row's offset along x, in sides (odd rows shifted by a/2).
    static double rowShift(long j);
};

struct Box {
    Vector min = Vector::Zero();
    Vector max = Vector::Zero();
    bool contains(const Vector& p, double margin = 0.0) const;
};

struct Scene {
    Box domain;
    double time = 0.0;    ///< time of the initial state
    double spacing = 0.0; ///< particle spacing dl, m (0: not given; needed to make particles)
    SceneLattice lattice = SceneLattice::Square;
    Vector latticeOrigin = Vector::Zero(); ///< (x0, y0) of the triangular lattice, m
    std::vector<BodySpec> bodies;
    std::vector<ParticleSpec> particles;
    std::vector<std::string> groups; ///< names of the boundary-particle groups

    /// Append a boundary group and return its index; fvp::Error if the name exists already.
    std::int32_t addGroup(const std::string& name);
    /// Index of the group `name`, -1 if there is none.
    std::int32_t findGroup(const std::string& name) const;
};

/// The first pair of bodies that overlap by more than `relativeTolerance` of the smaller
/// diameter, as indices, or {-1, -1}. Uses a cell grid (linear in the number of bodies).
std::pair<long, long> firstBodyOverlap(const std::vector<BodySpec>& bodies,
                                       double relativeTolerance = 1e-9);

/// The first pair (i < j, smallest i, then smallest j) of particles closer than `minDistance`,
/// as indices, or {-1, -1} (also when minDistance <= 0). Uses a hashed cell grid of cell size
/// minDistance (linear in the number of particles).
std::pair<long, long> firstParticleOverlap(const std::vector<ParticleSpec>& particles,
                                           double minDistance);

/// A generator adds bodies and/or particles to the scene.
/// The most particles one generator may make (10^8, several GB of state).
inline constexpr double maxGeneratorParticles = 1e8;

class SceneGenerator {
public:
    static std::string familyName() { return "particleGenerator"; }
    static std::string familyDescription() {
        return "particleGen geometry: bodies and particles placed before a run";
    }
    struct Context {
        const Scene& scene; ///< what earlier generators built (read-only)
    };
    using Factory = fvp::Factory<SceneGenerator, const Context&>;

    explicit SceneGenerator(const ModelChoice& choice)
        : name_(choice.instanceName), choice_(choice) {}
    virtual ~SceneGenerator() = default;

    /// Add to the scene. Throw InputError (located with `error()`) for impossible geometry.
    virtual void generate(Scene& scene) const = 0;

    const std::string& name() const { return name_; }

protected:
    /// An InputError at the generator's coefficient `key` (at the generator's block when the
    /// key is not one of its coefficients).
    InputError error(const std::string& key, const std::string& what,
                     const std::string& hint = {}) const;

    /// scene.spacing, or an InputError located at the generator's block when it is not set
    /// (generators that make particles call it).
    double spacing(const Scene& scene) const;

    /// Scene::addGroup with the duplicate-name error located at the generator's block.
    std::int32_t addGroup(Scene& scene, const std::string& group) const;

    /// Number of lattice cells of size dl in [from, to]: an InputError at coefficient `key`
    /// when (to - from) / dl is not a whole number within 1e-6 (saying by how much, and the
    /// nearest whole values of `toName`) or is less than one. `fromName`, `toName` name the
    /// ends in messages ("min.x", "max.x").
    long wholeCells(double from, double to, double dl, const std::string& key,
                    const std::string& fromName, const std::string& toName) const;

    /// InputError at coefficient `key` when a generator would make more than
    /// maxGeneratorParticles particles (before it tries to: a spacing in the wrong unit would
    /// otherwise exhaust the memory).
    void checkParticleCount(double count, const std::string& key) const;

private:
    std::string name_;
    ModelChoice choice_;
};

} // namespace fvp
