#include "libdem/preprocessing/InitialBodies.hpp"

#include "libcore/io/StateFile.hpp"
#include "libdem/bodies/Bodies.hpp"

namespace fvp::dem {

void writeInitialBodies(const std::vector<BodySpec>& bodies, StateWriter& state) {
    ParticleSet set;
    BodyFields f = BodyFields::add(set);
    set.resize(static_cast<Label>(bodies.size()));
    for (std::size_t i = 0; i < bodies.size(); ++i) {
        const BodySpec& b = bodies[i];
        f.position[i] = b.position;
        f.velocity[i] = b.velocity;
        f.angle[i] = b.angle;
        f.angularVelocity[i] = b.angularVelocity;
        f.diameter[i] = b.diameter;
        f.bodyId[i] = static_cast<std::int64_t>(i);
        f.material[i] = b.material;
    }
    state.putParticles(bodiesPrefix, set);
}

} // namespace fvp::dem
