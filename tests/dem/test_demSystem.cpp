// DemSystem as a whole: contact history lifetime, sub-cycling, bitwise restart and thread
// independence in-process, errors naming the body, arrival monitors, torques.
#include "DemTestSupport.hpp"

#include "libcore/io/StateFile.hpp"
#include "libdem/functionObjects/Centroid.hpp"
#include "libdem/functionObjects/KineticEnergy.hpp"

#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

namespace fvp::dem::test {
namespace {

namespace fs = std::filesystem;

const std::string boxWalls = "walls:\n"
                             "  floor: {type: fixed, start: [0, 0], end: [0.1, 0]}\n"
                             "  left: {type: fixed, start: [0, 0], end: [0, 0.2]}\n"
                             "  right: {type: fixed, start: [0.1, 0], end: [0.1, 0.2]}\n";

/// n discs of D = 1 cm on a loose lattice in the 0.1 m box with random velocities.
std::vector<Disc> looseBox(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> kick(-0.2, 0.2);
    std::vector<Disc> discs;
    for (int k = 0; k < n; ++k) {
        const int row = k / 7, col = k % 7;
        // Sequenced draws: argument evaluation order is unspecified (gcc and clang differ);
        // y first, the order gcc used when the thresholds below were set.
        const double ky = kick(rng);
        const double kx = kick(rng);
        discs.push_back(Disc{Vector(0.01 + 0.0125 * col + 0.002 * (row % 2), 0.006 + 0.0115 * row),
                             0.0095 + 0.001 * static_cast<double>((k * 37) % 10) / 10.0,
                             Vector(kx, ky)});
    }
    return discs;
}

bool sameBits(const std::vector<Vector>& a, const std::vector<Vector>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vector)) == 0;
}
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(DemSystem, PairHistoryLivesOnlyWhileTheDiscsTouch) {
    const ParameterValues p = demProps("deltaT: 1e-6\ngravity: [0, 0]\n");
    DemSystem s(p, makeBodies({{Vector(0, 0), 0.01, Vector(0.5, 0)},
                               {Vector(0.0100004, 0), 0.01, Vector(-0.5, 0)}}));
    bool touched = false;
    double t = 0;
    for (int k = 0; k < 400; ++k, t += 1e-6) {
        s.advance(t, 1e-6);
        const auto c = s.contacts();
        if (!c.empty()) {
            touched = true;
            EXPECT_GT(c.front().history.normal, 0.0);
        }
    }
    EXPECT_TRUE(touched);
    EXPECT_TRUE(s.contacts().empty());
    // Separated and flying apart, equal and opposite velocities (momentum conserved).
    const auto& u = s.fields().velocity;
    EXPECT_LT(u[0].x(), 0.0);
    EXPECT_NEAR(u[0].x() + u[1].x(), 0.0, 1e-14);
    StateWriter w;
    s.writeState(w);
    EXPECT_TRUE(w.has("dem.contacts.pairs.bodyId"));
}

TEST(DemSystem, SubCyclesWithStepsNoLongerThanDeltaT) {
    const ParameterValues p = demProps("deltaT: 1e-5\nmaxSubSteps: 50\n");
    DemSystem s(p, makeBodies({{Vector(0, 1), 0.01}}));
    EXPECT_DOUBLE_EQ(s.maxDeltaT(0.0), 50 * 1e-5);
    s.advance(0.0, 3.5e-5);
    EXPECT_EQ(s.lastStep().subSteps, 4);
    s.advance(3.5e-5, 3e-5);
    EXPECT_EQ(s.lastStep().subSteps, 3); // 3e-5/1e-5 is 3 up to rounding
    // Free fall with symplectic Euler: u = g t exactly.
    EXPECT_NEAR(s.fields().velocity[0].y(), -9.81 * 6.5e-5, 1e-15);
}

TEST(DemSystem, StepsLandOnWallEvents) {
    const ParameterValues p =
        demProps("deltaT: 1e-5\nwalls:\n  plate: {type: removeAt, start: [0, 0], end: [0, 1], "
                 "removeAt: {time: 0}}\n");
    DemSystem s(p, makeBodies({{Vector(0.5, 0.5), 0.01}}));
    EXPECT_NEAR(s.maxDeltaT(-0.0042), 0.0042, 1e-15);
    EXPECT_DOUBLE_EQ(s.maxDeltaT(-1.0), 1000 * 1e-5);
    EXPECT_DOUBLE_EQ(s.maxDeltaT(-1e-17), 1000 * 1e-5); // reached within rounding: passed
}

/// Settle a few discs in the box for `steps` driver steps of 1 ms.
void run(DemSystem& s, double& t, int steps) {
    for (int k = 0; k < steps; ++k) {
        s.advance(t, 1e-3);
        t += 1e-3;
    }
}

TEST(DemSystem, RestartFromTheStateIsBitwiseIdentical) {
    const std::string props =
        "deltaT: 1e-5\nmaxSubSteps: 100\n" + boxWalls + "search: {skin: 0.05}\n";
    const ParameterValues p = demProps(props);
    DemSystem whole(p, makeBodies(looseBox(20, 3)));
    double tw = 0.0;
    run(whole, tw, 60);

    DemSystem first(p, makeBodies(looseBox(20, 3)));
    double tb = 0.0;
    run(first, tb, 25);
    const fs::path file = fs::temp_directory_path() / "demRestartInProcess.fvp";
    StateWriter w;
    first.writeState(w);
    w.write(file);
    const StateReader r = StateReader::read(file);
    DemSystem second(p, readBodies(r));
    second.readState(r);
    run(second, tb, 35);
    fs::remove(file);

    EXPECT_GT(whole.lastStep().pairContacts, 0);
    EXPECT_TRUE(sameBits(whole.fields().position, second.fields().position));
    EXPECT_TRUE(sameBits(whole.fields().velocity, second.fields().velocity));
    EXPECT_TRUE(sameBits(whole.fields().angularVelocity, second.fields().angularVelocity));
    EXPECT_TRUE(sameBits(whole.fields().angle, second.fields().angle));
}

TEST(DemSystem, ResultsDoNotDependOnTheThreadCount) {
#ifdef _OPENMP
    const ParameterValues p =
        demProps("deltaT: 1e-5\n" + boxWalls + "search: {parallelThreshold: 0}\n");
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    DemSystem one(p, makeBodies(looseBox(35, 5)));
    double t1 = 0.0;
    run(one, t1, 40);
    omp_set_num_threads(2);
    DemSystem two(p, makeBodies(looseBox(35, 5)));
    double t2 = 0.0;
    run(two, t2, 40);
    omp_set_num_threads(saved);
    EXPECT_TRUE(sameBits(one.fields().position, two.fields().position));
    EXPECT_TRUE(sameBits(one.fields().angularVelocity, two.fields().angularVelocity));
    EXPECT_TRUE(sameBits(one.fields().force, two.fields().force));
#else
    GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(DemSystem, SerialAndThreadedCodePathsAgree) {
    // parallelThreshold 0: CellList binning and OpenMP loops; huge: serial binning and loops.
    const ParameterValues threaded =
        demProps("deltaT: 1e-5\n" + boxWalls + "search: {parallelThreshold: 0}\n");
    const ParameterValues serial =
        demProps("deltaT: 1e-5\n" + boxWalls + "search: {parallelThreshold: 1000000}\n");
    DemSystem a(threaded, makeBodies(looseBox(35, 9)));
    DemSystem b(serial, makeBodies(looseBox(35, 9)));
    double ta = 0.0, tb = 0.0;
    run(a, ta, 40);
    run(b, tb, 40);
    EXPECT_GT(a.lastStep().pairContacts, 10);
    EXPECT_TRUE(sameBits(a.fields().position, b.fields().position));
    EXPECT_TRUE(sameBits(a.fields().velocity, b.fields().velocity));
    EXPECT_TRUE(sameBits(a.fields().torque, b.fields().torque));
}

TEST(DemSystem, ABodyLeavingTheDomainIsANumericalErrorNamingIt) {
    const ParameterValues p = demProps("deltaT: 1e-5\ngravity: [0, 0]\n" + boxWalls +
                                       "domain: {min: [-0.05, -0.05], max: [0.15, 0.3]}\n");
    ParticleSet b =
        makeBodies({{Vector(0.05, 0.1), 0.01}, {Vector(0.05, 0.25), 0.01, Vector(0, 10)}});
    b.get<std::int64_t>("bodyId")[1] = 42;
    DemSystem s(p, std::move(b));
    try {
        double t = 0.0;
        run(s, t, 100);
        FAIL() << "the body should have left the domain";
    } catch (const NumericalError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("42"), std::string::npos) << m;
        EXPECT_NE(m.find("left the domain"), std::string::npos) << m;
    }
}

TEST(DemSystem, ANonFiniteBodyIsANumericalErrorNamingItTheStepAndTheTime) {
    const ParameterValues p = demProps("deltaT: 1e-5\n" + boxWalls);
    ParticleSet b = makeBodies({{Vector(0.05, 0.1), 0.01}, {Vector(0.08, 0.1), 0.01}});
    b.get<std::int64_t>("bodyId")[1] = 7;
    b.get<Vector>("velocity")[1] = Vector(0.0, std::numeric_limits<double>::infinity());
    DemSystem s(p, std::move(b));
    try {
        s.advance(0.0, 1e-5, 12);
        FAIL() << "no error for an infinite velocity";
    } catch (const NumericalError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("body 7 has a non-finite position"), std::string::npos) << m;
        EXPECT_NE(m.find("bodyId 7"), std::string::npos) << m;
        EXPECT_EQ(e.step(), 12);
        EXPECT_DOUBLE_EQ(e.time(), 1e-5);
    }
}

TEST(DemSystem, ABodyAcrossAWallAtTheStartIsAnInputError) {
    // The left wall of boxWalls at x = 0 cuts through a disc centred 2 mm from it (R = 5 mm);
    // a disc touching it (centre 5 mm away) is fine.
    const ParameterValues p = demProps("deltaT: 1e-5\n" + boxWalls);
    StateWriter w;
    w.put("time.value", 0.0);
    const fs::path file = fs::temp_directory_path() / "openfvp-acrossWall.fvp";
    w.write(file);
    const StateReader start = StateReader::read(file);
    DemSystem touching(p, makeBodies({{Vector(0.005, 0.1), 0.01}}));
    EXPECT_NO_THROW(touching.readState(start));
    DemSystem across(p, makeBodies({{Vector(0.002, 0.1), 0.01}}));
    try {
        across.readState(start);
        ADD_FAILURE() << "no error for a body across a wall";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lies across wall"), std::string::npos) << e.what();
    }
    fs::remove(file);
}

TEST(DemSystem, BadBodiesAreInputErrors) {
    const ParameterValues p = demProps("deltaT: 1e-5\n");
    EXPECT_THROW(DemSystem(p, makeBodies({{Vector(0, 0), 0.0}})), InputError);
    ParticleSet twins = makeBodies({{Vector(0, 0), 0.01}, {Vector(1, 0), 0.01}});
    twins.get<std::int64_t>("bodyId")[1] = 0;
    EXPECT_THROW(DemSystem(p, std::move(twins)), InputError);
    ParticleSet alien = makeBodies({{Vector(0, 0), 0.01}});
    alien.get<std::int32_t>("material")[0] = 1;
    EXPECT_THROW(DemSystem(p, std::move(alien)), InputError);
    // A stiffness the step cannot resolve is refused with a hint.
    const ParameterValues stiff =
        demProps("deltaT: 1e-4\ncontact: {normal: {type: linearSpring, linearSpring: "
                 "{stiffness: 1e9}}}\n");
    EXPECT_THROW(DemSystem(stiff, makeBodies({{Vector(0, 0), 0.01}})), InputError);
}

TEST(DemSystem, ArrivalMonitorRecordsTheFirstTouch) {
    const ParameterValues p = demProps("deltaT: 1e-5\ngravity: [0, 0]\n" + boxWalls);
    // Gap 0.02 m to the right wall at 1 m/s: arrival at 0.02 s, to one DEM step.
    DemSystem s(p, makeBodies({{Vector(0.075, 0.1), 0.01, Vector(1, 0)},
                               {Vector(0.02, 0.1), 0.01, Vector(0.5, 0)}}));
    const std::size_t right = s.addArrivalMonitor("right", ArrivalSpec{"right", 0, 0, 0});
    const std::size_t line = s.addArrivalMonitor("line", ArrivalSpec{"", 0.04, 1e-3, 0});
    double t = 0.0;
    run(s, t, 30);
    ASSERT_TRUE(s.arrival(right).arrived);
    EXPECT_NEAR(s.arrival(right).time, 0.02, 1.01e-5);
    EXPECT_EQ(s.arrival(right).bodyId, 0);
    ASSERT_TRUE(s.arrival(line).arrived); // body 1: |x - 0.04| - R <= 1e-3 at x = 0.034
    EXPECT_NEAR(s.arrival(line).time, 0.014 / 0.5, 1.01e-5);
    EXPECT_EQ(s.arrival(line).bodyId, 1);
    EXPECT_THROW(s.addArrivalMonitor("bad", ArrivalSpec{"rigth", 0, 0, 0}), Error);

    // The records survive a restart.
    StateWriter w;
    s.writeState(w);
    const fs::path file = fs::temp_directory_path() / "demArrival.fvp";
    w.write(file);
    const StateReader r = StateReader::read(file);
    DemSystem again(p, readBodies(r));
    again.readState(r);
    const std::size_t id = again.addArrivalMonitor("right", ArrivalSpec{"right", 0, 0, 0});
    EXPECT_TRUE(again.arrival(id).arrived);
    EXPECT_EQ(again.arrival(id).time, s.arrival(right).time);
    fs::remove(file);
}

TEST(DemSystem, RemovedWallReleasesTheBodies) {
    // A disc resting against a plate under sideways gravity; the plate goes at t = 0.
    const ParameterValues p = demProps(
        "deltaT: 1e-5\ngravity: [9.81, 0]\nwalls:\n  plate: {type: removeAt, start: [0.1, 0], "
        "end: [0.1, 0.2], removeAt: {time: 0}}\n");
    DemSystem s(p, makeBodies({{Vector(0.095, 0.1), 0.01}}));
    double t = -0.05;
    while (t < -1e-12) {
        const double dt = std::min(1e-3, s.maxDeltaT(t));
        s.advance(t, dt);
        t += dt;
    }
    EXPECT_NEAR(s.fields().position[0].x(), 0.095, 1e-4); // held
    EXPECT_EQ(s.lastStep().wallContacts, 1);
    for (int k = 0; k < 20; ++k, t += 1e-3)
        s.advance(t, 1e-3);
    EXPECT_GT(s.fields().position[0].x(), 0.096); // falls through where the plate was
    EXPECT_EQ(s.lastStep().wallContacts, 0);
}

TEST(DemSystem, MovingWallVelocityEntersTheContact) {
    // Frictionless plate moving up at 2 m/s beside a disc held against it: with friction the
    // plate drags the disc up and spins it; without, it does not.
    for (const bool friction : {true, false}) {
        const ParameterValues p = demProps(
            std::string("deltaT: 1e-6\ngravity: [1, 0]\n") +
            "walls:\n  plate:\n    type: translate\n    start: [0.1, -1]\n    end: [0.1, 1]\n"
            "    translate: {velocity: [0, 2]}\n" +
            (friction ? "" : "    contact: {tangential: none}\n"));
        DemSystem s(p, makeBodies({{Vector(0.095, 0.0), 0.01}}));
        double t = 0.0;
        for (int k = 0; k < 20; ++k, t += 1e-3)
            s.advance(t, 1e-3);
        if (friction) {
            EXPECT_GT(s.fields().velocity[0].y(), 0.0);
            EXPECT_GT(s.fields().angularVelocity[0], 0.0); // contact on the right, dragged up
        } else {
            EXPECT_EQ(s.fields().velocity[0].y(), 0.0);
            EXPECT_EQ(s.fields().angularVelocity[0], 0.0);
        }
    }
}

TEST(DemSystem, TorquesOpposeTheSlipOnBothDiscs) {
    // Two discs touching side by side, the left one spinning anticlockwise: its contact point
    // (on its right) moves up, so friction pushes it down there: T_i < 0, and the right disc is
    // driven clockwise (T_j < 0), METHOD §10.4.
    const ParameterValues p = demProps("deltaT: 1e-6\ngravity: [0, 0]\n");
    DemSystem s(p, makeBodies({{Vector(0, 0), 0.01, Vector(1e-3, 0), 50.0},
                               {Vector(0.0099999, 0), 0.01, Vector(-1e-3, 0)}}));
    s.advance(0.0, 2e-6);
    ASSERT_FALSE(s.contacts().empty());
    EXPECT_LT(s.fields().torque[0], 0.0);
    EXPECT_LT(s.fields().torque[1], 0.0);
    EXPECT_DOUBLE_EQ(s.fields().torque[0], s.fields().torque[1]); // equal radii
}

TEST(DemFunctionObjects, CentroidAndKineticEnergy) {
    const Vector c = Centroid::centroid({Vector(1, 2), Vector(3, 6)}, Vector(1, 0));
    EXPECT_EQ(c, Vector(1, 4));
    const ParameterValues p = demProps("deltaT: 1e-5\n");
    DemSystem s(p, makeBodies({{Vector(0, 0), 0.01, Vector(3, 4), 2.0}}));
    const auto e = KineticEnergy::of(s.fields());
    const double m = s.fields().mass[0];
    EXPECT_DOUBLE_EQ(e.translational, 0.5 * m * 25);
    EXPECT_DOUBLE_EQ(e.rotational, 0.5 * m * 1e-4 / 8 * 4);
    EXPECT_DOUBLE_EQ(e.maxSpeed, 5.0);
}

} // namespace
} // namespace fvp::dem::test
