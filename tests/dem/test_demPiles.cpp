// Verification of static friction and of rest:
//  - three-disc pyramid of ../shared/validation/dem_static_friction_thresholds.csv (case A):
//    two touching discs on a floor, a third on top. Static equilibrium needs mu >= 2 - sqrt(3)
//    = 0.268 between discs; the tangential spring must hold it at mu = 0.28 and let it collapse
//    at mu = 0.25;
//  - a resting pile of 30 discs in a box loses its kinetic energy and no body creeps.
#include "DemTestSupport.hpp"

#include "libdem/functionObjects/KineticEnergy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fvp::dem::test {
namespace {

constexpr double D = 0.01;
constexpr double R = 0.5 * D;

struct PyramidEnd {
    double topDrop;   ///< m, descent of the top disc
    double bottomGap; ///< m, gap opened between the bottom discs
    double maxSpeed;  ///< m/s at the end
};

PyramidEnd pyramid(double mu, double duration) {
    const ParameterValues p = demProps(
        "deltaT: 1e-5\ncontact:\n  tangential: {type: incrementalCoulomb, incrementalCoulomb: "
        "{friction: " +
        std::to_string(mu) + "}}\nwalls:\n  floor: {type: fixed, start: [-1, 0], end: [1, 0]}\n");
    const double yTop = R + std::sqrt(3.0) * R;
    DemSystem s(p, makeBodies({{Vector(-R, R), D}, {Vector(R, R), D}, {Vector(0, yTop), D}}));
    double t = 0.0;
    while (t < duration - 1e-12) {
        s.advance(t, 1e-3);
        t += 1e-3;
    }
    const auto& x = s.fields().position;
    return PyramidEnd{yTop - x[2].y(), (x[1].x() - x[0].x()) - D,
                      KineticEnergy::of(s.fields()).maxSpeed};
}

TEST(DemPiles, PyramidThresholdIsTwoMinusSqrtThree) {
    const auto rows = readCsv("dem_static_friction_thresholds.csv");
    ASSERT_FALSE(rows.empty());
    EXPECT_NEAR(std::stod(rows.front().at("value")), 2.0 - std::sqrt(3.0), 1e-6);

    const PyramidEnd holds = pyramid(0.28, 0.6);
    EXPECT_LT(holds.topDrop, 1e-3 * D) << "mu = 0.28 must hold";
    EXPECT_LT(holds.bottomGap, 1e-3 * D);
    EXPECT_LT(holds.maxSpeed, 1e-4);

    const PyramidEnd collapses = pyramid(0.25, 0.6);
    EXPECT_GT(collapses.topDrop, 0.05 * D) << "mu = 0.25 must collapse";
    EXPECT_GT(collapses.bottomGap, 0.05 * D);
}

TEST(DemPiles, RestingPileLosesItsEnergyAndDoesNotCreep) {
    const ParameterValues p =
        demProps("deltaT: 1e-5\n"
                 "walls:\n"
                 "  floor: {type: fixed, start: [0, 0], end: [0.06, 0]}\n"
                 "  left: {type: fixed, start: [0, 0], end: [0, 0.3]}\n"
                 "  right: {type: fixed, start: [0.06, 0], end: [0.06, 0.3]}\n");
    // 30 discs, 5 per row on a loose lattice, dropped with random velocities.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> kick(-0.1, 0.1);
    std::vector<Disc> discs;
    for (int k = 0; k < 30; ++k) {
        const double ky = kick(rng); // sequenced (argument order is unspecified), gcc's order
        const double kx = kick(rng);
        discs.push_back(
            Disc{Vector(0.007 + 0.0115 * (k % 5) + 0.001 * ((k / 5) % 2), 0.006 + 0.011 * (k / 5)),
                 D, Vector(kx, ky)});
    }
    DemSystem s(p, makeBodies(discs));
    const double potentialScale = 30 * s.fields().mass[0] * 9.81 * D;
    double t = 0.0;
    auto runTo = [&](double end) {
        while (t < end - 1e-12) {
            s.advance(t, 1e-3);
            t += 1e-3;
        }
    };
    runTo(1.5);
    const auto settled = s.fields().position;
    const auto e1 = KineticEnergy::of(s.fields());
    runTo(2.0);
    const auto e2 = KineticEnergy::of(s.fields());
    double creep = 0.0;
    for (std::size_t i = 0; i < settled.size(); ++i)
        creep = std::max(creep, (s.fields().position[i] - settled[i]).norm());
    EXPECT_LT(e1.translational + e1.rotational, 1e-8 * potentialScale);
    EXPECT_LT(e2.translational + e2.rotational, 1e-8 * potentialScale);
    EXPECT_LT(creep, 1e-5 * D) << "bodies creep over the last 0.5 s";
    EXPECT_LT(s.lastStep().maxRelativeOverlap, 0.01);
    EXPECT_GE(s.lastStep().pairContacts, 40);
}

} // namespace
} // namespace fvp::dem::test
