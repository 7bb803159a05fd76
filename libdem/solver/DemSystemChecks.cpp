// checkCase's checks of the DEM bodies (DemSystem::checkSetup, checkStep).
#include "libcore/driver/CaseCheck.hpp"
#include "libcore/neighbour/ClosePairs.hpp"
#include "libcore/time/Time.hpp"
#include "libdem/solver/DemSystem.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace fvp::dem {

namespace {

/// Overlaps below this fraction of the smaller diameter are contact resolution, not a setup
/// error (a perturbed ensemble member's bodies touch by up to twice the amplitude).
constexpr double overlapTolerance = 1e-4;

double distanceToSegment(const Vector& p, const Vector& a, const Vector& b) {
    const Vector ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + s * ab)).norm();
}

} // namespace

void DemSystem::checkSetup(CaseProblems& problems, const std::string& stateFile, double t) const {
    const std::size_t n = static_cast<std::size_t>(bodies_.size());
    auto describe = [&](std::size_t i) {
        return fmt::format("body {} (bodyId {}, diameter {:.6g} m) at ({:.6g}, {:.6g}) m", i,
                           f_.bodyId[i], f_.diameter[i], f_.position[i].x(), f_.position[i].y());
    };
    forEachClosePair(f_.position, maxDiameter_, [&](std::size_t i, std::size_t j, double d) {
        const double smaller = std::min(f_.diameter[i], f_.diameter[j]);
        const double overlap = radius_[i] + radius_[j] - d;
        if (overlap > overlapTolerance * smaller)
            problems.addToSeries(
                "overlapping bodies",
                InputError(fmt::format("{} and {} overlap by {:.3g} m ({:.3g} % of the smaller "
                                       "diameter)",
                                       describe(i), describe(j), overlap, 100 * overlap / smaller),
                           InputLocation{stateFile, fmt::format("bodies[{}]", j), -1, -1},
                           "regenerate the bodies with clearance between them (particleGen), "
                           "or reduce the perturbation amplitude"));
        return true;
    });
    for (std::size_t i = 0; i < n; ++i)
        if (outsideDomain(i))
            problems.addToSeries("bodies outside the domain", outsideDomainError(i));
    for (const Wall& w : walls_) {
        if (!w.motion->present(t))
            continue;
        const Vector a = w.startAt(t), b = w.endAt(t);
        for (std::size_t i = 0; i < n; ++i) {
            const double overlap = radius_[i] - distanceToSegment(f_.position[i], a, b);
            if (overlap > overlapTolerance * f_.diameter[i])
                problems.addToSeries(
                    "bodies in walls",
                    InputError(
                        fmt::format("{} crosses the wall '{}' from ({:.6g}, {:.6g}) to "
                                    "({:.6g}, {:.6g}) m at t = {:g} s by {:.3g} m",
                                    describe(i), w.name, a.x(), a.y(), b.x(), b.y(), t, overlap),
                        InputLocation{"constant/demProperties.yaml", "walls." + w.name, -1, -1},
                        "move the wall, or regenerate the bodies clear of it"));
        }
    }
}

void DemSystem::checkStep(CaseProblems& problems, const ParameterValues& props,
                          const Time& time) const {
    const double driverStep = time.adjustTimeStep() ? time.maxDeltaT() : time.deltaTSetting();
    const std::string driverStepName = time.adjustTimeStep()
                                           ? "maxDeltaT of system/controlDict.yaml"
                                           : "deltaT of system/controlDict.yaml, adjustTimeStep: "
                                             "false";
    if (dtDem_ > driverStep * (1.0 + 1e-9))
        problems.add(props.error(
            "deltaT",
            fmt::format("the DEM step deltaT {:g} s is longer than the run's step {:g} s ({}): "
                        "the DEM would run at the run's step, not at deltaT",
                        dtDem_, driverStep, driverStepName),
            fmt::format("make deltaT in constant/demProperties.yaml at most {:g} s (the DEM "
                        "sub-cycles K = ceil(dt / deltaT) times per step)",
                        driverStep)));
}

} // namespace fvp::dem
