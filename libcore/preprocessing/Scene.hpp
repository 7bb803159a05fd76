// Pre-processing: what particleGen builds before the solver's state is written — rigid bodies
// (discs), particles (fluid, wall, dummy, plate) and the domain — and the generator family that
// fills it. Generators are registered by the physics libraries (libdem: cylinder stacks and
// packings; libfvp: fluid blocks, tanks, plates); particleGen runs them in the order of
// system/particleGenDict.yaml and refuses overlapping geometry.
#pragma once

#include "libcore/selection/Factory.hpp"
#include "libcore/util/Types.hpp"

#include <string>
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
    std::int32_t type = 0;
    std::int64_t bodyId = -1; ///< owning body for solid particles, -1 otherwise
};

struct Box {
    Vector min = Vector::Zero();
    Vector max = Vector::Zero();
    bool contains(const Vector& p, double margin = 0.0) const;
};

struct Scene {
    Box domain;
    double time = 0.0; ///< time of the initial state
    std::vector<BodySpec> bodies;
    std::vector<ParticleSpec> particles;
};

/// The first pair of bodies that overlap by more than `relativeTolerance` of the smaller
/// diameter, as indices, or {-1, -1}. Uses a cell grid (linear in the number of bodies).
std::pair<long, long> firstBodyOverlap(const std::vector<BodySpec>& bodies,
                                       double relativeTolerance = 1e-9);

/// A generator adds bodies and/or particles to the scene.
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
    /// An InputError at the generator's coefficient `key`.
    InputError error(const std::string& key, const std::string& what,
                     const std::string& hint = {}) const;

private:
    std::string name_;
    ModelChoice choice_;
};

} // namespace fvp
