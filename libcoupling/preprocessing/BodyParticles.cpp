#include "libcoupling/preprocessing/BodyParticles.hpp"

#include "libcoupling/pms/RigidProjection.hpp"
#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace fvp::coupling {

std::vector<Vector> bodyLattice(double diameter, double spacing) {
    // The same node test as dem::latticeDisc (the particle mass convention): the radius in
    // lattice units is snapped to an integer when it is one up to rounding, so that nodes on the
    // circle are reliably excluded.
    double r = 0.5 * diameter / spacing;
    if (std::abs(r - std::round(r)) < 1e-9 * std::max(1.0, r))
        r = std::round(r);
    const long n = static_cast<long>(std::ceil(r));
    std::vector<Vector> q;
    for (long j = -n; j <= n; ++j)
        for (long i = -n; i <= n; ++i)
            if (static_cast<double>(i * i + j * j) < r * r)
                q.emplace_back(static_cast<double>(i) * spacing, static_cast<double>(j) * spacing);
    return q;
}

ParameterSchema BodyParticles::schema() {
    ParameterSchema s("bodyParticles");
    s.real("clearance")
        .defaultValue(0.75)
        .positive()
        .doc("fluid particles closer than clearance * dl to a solid particle are deleted (METHOD "
             "§13.2)");
    return s;
}

BodyParticles::BodyParticles(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), clearance_(choice.coeffs->real("clearance")) {}

void BodyParticles::generate(Scene& scene) const {
    const double dl = spacing(scene);
    if (scene.bodies.empty())
        throw error("bodies", "there are no bodies to make particles for",
                    "list a body generator (e.g. cylinderLayers) before bodyParticles");
    for (const ParticleSpec& p : scene.particles)
        if (p.bodyId >= 0)
            throw error("bodies", fmt::format("body {} has particles already", p.bodyId),
                        "list bodyParticles once, after every body generator");

    std::vector<ParticleSpec> solids;
    for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
        const BodySpec& body = scene.bodies[b];
        for (const Vector& q : bodyLattice(body.diameter, dl)) {
            ParticleSpec p;
            p.position = body.position + rotate(body.angle, q);
            p.velocity = body.velocity + crossOmega(body.angularVelocity, rotate(body.angle, q));
            p.type = static_cast<std::int32_t>(ParticleType::Solid);
            p.bodyId = static_cast<std::int64_t>(b);
            solids.push_back(p);
        }
    }

    // Delete displaced fluid: a hashed grid of the solid particles, cell = clearance dl.
    const double reach = clearance_ * dl;
    auto cellOf = [&](const Vector& x) {
        return std::pair<long, long>(static_cast<long>(std::floor(x.x() / reach)),
                                     static_cast<long>(std::floor(x.y() / reach)));
    };
    auto key = [](long i, long j) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
               static_cast<std::uint32_t>(j);
    };
    std::unordered_multimap<std::uint64_t, std::size_t> grid;
    for (std::size_t k = 0; k < solids.size(); ++k) {
        const auto [i, j] = cellOf(solids[k].position);
        grid.emplace(key(i, j), k);
    }
    const std::int32_t fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    std::vector<ParticleSpec> kept;
    kept.reserve(scene.particles.size() + solids.size());
    for (const ParticleSpec& p : scene.particles) {
        bool displaced = false;
        if (p.type == fluid) {
            for (const BodySpec& body : scene.bodies)
                if ((p.position - body.position).norm() < 0.5 * body.diameter) {
                    displaced = true;
                    break;
                }
            const auto [ci, cj] = cellOf(p.position);
            for (long di = -1; di <= 1 && !displaced; ++di)
                for (long dj = -1; dj <= 1 && !displaced; ++dj) {
                    const auto range = grid.equal_range(key(ci + di, cj + dj));
                    for (auto it = range.first; it != range.second; ++it)
                        if ((solids[it->second].position - p.position).norm() < reach) {
                            displaced = true;
                            break;
                        }
                }
        }
        if (!displaced)
            kept.push_back(p);
    }
    kept.insert(kept.end(), solids.begin(), solids.end());
    scene.particles = std::move(kept);
}

} // namespace fvp::coupling
