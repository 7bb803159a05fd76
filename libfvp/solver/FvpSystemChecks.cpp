// checkCase's geometry checks of the fluid's particles (FvpSystem::checkSetup).
#include "libcore/driver/CaseCheck.hpp"
#include "libcore/neighbour/ClosePairs.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include <fmt/format.h>

namespace fvp {

namespace {

std::string describe(const ParticleSet& p, std::size_t i) {
    const auto& x = p.get<Vector>(field::position)[i];
    const auto t = static_cast<ParticleType>(p.get<std::int32_t>(field::type)[i]);
    return fmt::format("{} particle {} at ({:.6g}, {:.6g}) m", toString(t), i, x.x(), x.y());
}

} // namespace

void FvpSystem::checkSetup(CaseProblems& problems, const std::string& stateFile) const {
    const auto& x = particles_.get<Vector>(field::position);
    const auto& type = particles_.get<std::int32_t>(field::type);
    const auto inactive = static_cast<std::int32_t>(ParticleType::Inactive);
    std::vector<std::size_t> active;
    std::vector<Vector> at;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (type[i] != inactive) {
            active.push_back(i);
            at.push_back(x[i]);
        }

    // The pre-processing's rule (particleGen): no two particles closer than dl/2.
    const double dl = constants_.spacing;
    const double minDistance = 0.5 * dl * (1.0 - 1e-9);
    forEachClosePair(at, minDistance, [&](std::size_t a, std::size_t b, double d) {
        const std::size_t i = active[a], j = active[b];
        problems.addToSeries(
            "particles closer than half the spacing",
            InputError(fmt::format("{} and {} are {:.3g} m apart, closer than half the spacing "
                                   "({:.3g} m)",
                                   describe(particles_, i), describe(particles_, j), d, 0.5 * dl),
                       InputLocation{stateFile, fmt::format("particles[{}]", j), -1, -1},
                       "regenerate the case with particleGen from separate geometry (a fluid "
                       "block ends on the wall line; bodyParticles removes the fluid under a "
                       "body)"));
        return true;
    });

    if (!hasDomain_)
        return;
    const InputLocation domainAt = settings_.hasDomain
                                       ? settings_.properties.source().locationOf("domain")
                                       : InputLocation{stateFile, "particles.domain", -1, -1};
    const double tol = 1e-9 * dl;
    for (std::size_t k = 0; k < at.size(); ++k) {
        const Vector& p = at[k];
        if ((p.array() >= domainMin_.array() - tol).all() &&
            (p.array() <= domainMax_.array() + tol).all())
            continue;
        problems.addToSeries(
            "particles outside the domain",
            InputError(fmt::format("{} lies outside the domain ({:.6g}, {:.6g}) to ({:.6g}, "
                                   "{:.6g}) m",
                                   describe(particles_, active[k]), domainMin_.x(), domainMin_.y(),
                                   domainMax_.x(), domainMax_.y()),
                       domainAt,
                       "enlarge the domain to hold every particle (boundary layers included), "
                       "or regenerate the particles inside it"));
    }
}

} // namespace fvp
