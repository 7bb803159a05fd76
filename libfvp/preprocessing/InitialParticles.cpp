#include "libfvp/preprocessing/InitialParticles.hpp"

#include "libcore/io/StateFile.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/solver/FvpProvider.hpp"

namespace fvp {

ParticleSet initialParticleSet(const Scene& scene) {
    ParticleSet set;
    auto& position = set.add<Vector>(field::position, "m", {}, "particle position", Vector::Zero());
    auto& velocity = set.add<Vector>(field::velocity, "m/s", {}, "velocity", Vector::Zero());
    auto& pressure = set.add<double>(field::pressure, "Pa", {}, "pressure", 0.0);
    auto& type = set.add<std::int32_t>(field::type, "-", {}, "ParticleType code", 0);
    auto& group = set.add<std::int32_t>(fvpField::group, "-", {},
                                        "index into particles.groups, -1: none", -1);
    auto& bodyId =
        set.add<std::int64_t>(field::bodyId, "-", {}, "owning body, -1: none", std::int64_t{-1});
    auto& normal =
        set.add<Vector>(fvpField::faceNormal, "-", {},
                        "wall/plate face normal into the fluid, 0: none", Vector::Zero());
    set.resize(static_cast<Label>(scene.particles.size()));
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
        const ParticleSpec& p = scene.particles[i];
        position[i] = p.position;
        velocity[i] = p.velocity;
        pressure[i] = 0.0;
        type[i] = p.type;
        group[i] = p.group;
        bodyId[i] = p.bodyId;
        normal[i] = p.normal;
    }
    return set;
}

void writeInitialParticles(const Scene& scene, StateWriter& state) {
    state.putParticles(initialParticles::prefix, initialParticleSet(scene));
    state.put(initialParticles::spacingKey, scene.spacing);
    std::string groups;
    for (std::size_t g = 0; g < scene.groups.size(); ++g)
        groups += (g ? "\n" : "") + scene.groups[g];
    state.put(initialParticles::groupsKey, groups);
    const double lo[] = {scene.domain.min.x(), scene.domain.min.y()};
    const double hi[] = {scene.domain.max.x(), scene.domain.max.y()};
    state.put(initialParticles::domainMinKey, std::span<const double>(lo));
    state.put(initialParticles::domainMaxKey, std::span<const double>(hi));
    state.put(initialParticles::latticeKey,
              std::string(scene.lattice == SceneLattice::Triangular ? "triangular" : "square"));
}

} // namespace fvp
