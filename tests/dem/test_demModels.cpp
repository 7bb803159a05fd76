// Bodies (mass conventions, state layout), walls (segment distance, their prescribedMotion).
// prescribedMotion).
#include "DemTestSupport.hpp"

#include "libcore/io/StateFile.hpp"
#include "libdem/walls/Wall.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace fvp::dem::test {
namespace {

TEST(DemBodies, LatticeDiscHas69NodesForD10dl) {
    // METHOD §13.2 / §9 item 3: 69 nodes strictly inside, sum |q|^2 = 752 dl^2.
    const LatticeDisc l = latticeDisc(0.01, 0.001);
    EXPECT_EQ(l.count, 69);
    EXPECT_DOUBLE_EQ(l.sumRadiusSquared, 752.0);
}

TEST(DemBodies, MassConventions) {
    const ParameterValues disc = demProps("bodies: {density: [2700]}\n");
    const BodyMassModel m1(disc.dict("bodies"));
    EXPECT_NEAR(m1.mass(0.01, 2700), 2700 * std::numbers::pi * 1e-4 / 4, 1e-15);
    EXPECT_NEAR(m1.inertia(0.01, 2700), m1.mass(0.01, 2700) * 1e-4 / 8, 1e-18);

    const ParameterValues particles =
        demProps("bodies: {density: [2700], massModel: particles, inertiaModel: particles, "
                 "particleSpacing: 1e-3}\n");
    const BodyMassModel m2(particles.dict("bodies"));
    EXPECT_NEAR(m2.mass(0.01, 2700), 0.1863, 1e-12); // METHOD §10.5
    EXPECT_NEAR(m2.inertia(0.01, 2700) / m2.mass(0.01, 2700), 10.90e-6, 0.005e-6);

    EXPECT_THROW(
        {
            const ParameterValues p = demProps("bodies: {density: [2700], massModel: particles}\n");
            BodyMassModel m(p.dict("bodies"));
            (void)m;
        },
        InputError);
}

TEST(DemBodies, StateLayoutRoundTripsWithOptionalFields) {
    namespace fs = std::filesystem;
    const fs::path file = fs::temp_directory_path() / "demBodiesLayout.fvp";
    // Minimal layout (what particleGen may write): position and diameter, int32 bodyId.
    ParticleSet ps;
    auto& x = ps.add<Vector>("position", "m", {}, "", Vector::Zero());
    auto& d = ps.add<double>("diameter", "m");
    auto& id = ps.add<std::int32_t>("bodyId", "-");
    auto& layer = ps.add<std::int32_t>("layer", "-");
    ps.resize(2);
    x[0] = Vector(0.005, 0.005);
    x[1] = Vector(0.015, 0.005);
    d[0] = d[1] = 0.01;
    id[0] = 7;
    id[1] = 3;
    layer[0] = 0;
    layer[1] = 1;
    StateWriter w;
    w.put("time.value", -1.0);
    w.putParticles("bodies", ps);
    w.write(file);

    const ParticleSet b = readBodies(StateReader::read(file));
    ASSERT_EQ(b.size(), 2);
    EXPECT_EQ(b.get<std::int64_t>("bodyId")[0], 7);
    EXPECT_EQ(b.get<Vector>("velocity")[1], Vector::Zero());
    EXPECT_EQ(b.get<std::int32_t>("layer")[1], 1); // extra fields travel along
    EXPECT_FALSE(b.field("mass").info.flags.restart);
    EXPECT_FALSE(b.field("force").info.flags.restart);
    EXPECT_TRUE(b.field("angularVelocity").info.flags.restart);

    // A missing diameter is refused with the field's name.
    ParticleSet bad;
    bad.add<Vector>("position", "m", {}, "", Vector::Zero());
    bad.resize(1);
    StateWriter w2;
    w2.putParticles("bodies", bad);
    w2.write(file);
    try {
        readBodies(StateReader::read(file));
        FAIL();
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("diameter"), std::string::npos);
    }
    fs::remove(file);
}

TEST(DemWalls, ClosestPointHandlesTheSegmentEnds) {
    const Vector a(0, 0), b(1, 0);
    EXPECT_EQ(closestPointOnSegment(a, b, Vector(0.3, 0.5)), Vector(0.3, 0.0));
    EXPECT_EQ(closestPointOnSegment(a, b, Vector(-0.5, 0.5)), a);
    EXPECT_EQ(closestPointOnSegment(a, b, Vector(2.0, -1.0)), b);
    EXPECT_EQ(closestPointOnSegment(a, a, Vector(2.0, -1.0)), a);
}

TEST(DemWalls, WallTypesArePrescribedMotions) {
    // The wall's `type:` selects a prescribedMotion of libcore; the motions themselves are tested
    // in tests/unit/test_prescribedMotion.cpp.
    const ParameterValues p =
        demProps("walls:\n"
                 "  left: {type: fixed, start: [0, 0], end: [0, 1]}\n"
                 "  plate: {type: removeAt, start: [0.06, 0], end: [0.06, 0.26], removeAt: {time: "
                 "0}}\n"
                 "  lift:\n"
                 "    type: translate\n"
                 "    start: [0.06, 0]\n"
                 "    end: [0.06, 0.26]\n"
                 "    translate: {velocity: [0, 2], startTime: 0, endTime: 0.1}\n");
    const auto& walls = p.models("walls");
    ASSERT_EQ(walls.size(), 3u);
    EXPECT_EQ(walls[0].instanceName, "left");
    for (const ModelChoice& w : walls)
        EXPECT_EQ(w.family, "prescribedMotion");
    EXPECT_EQ(walls[2].wrapper->vector("end"), Vector(0.06, 0.26));
    const auto fixed = PrescribedMotion::Factory::instance().create(walls[0]);
    const auto removed = PrescribedMotion::Factory::instance().create(walls[1]);
    const auto lift = PrescribedMotion::Factory::instance().create(walls[2]);
    EXPECT_EQ(fixed->summary(), "fixed");
    EXPECT_FALSE(removed->present(0.0));
    EXPECT_EQ(removed->nextEvent(-1.0), 0.0);
    EXPECT_EQ(lift->velocity(0.0), Vector(0, 2));
    EXPECT_EQ(lift->nextEvent(0.0), 0.1);
}

TEST(DemWalls, BadWallsAreInputErrors) {
    EXPECT_THROW(demProps("walls:\n  w: {type: fixed, start: [0, 0]}\n"), InputError);
    try {
        (void)demProps("walls:\n  w: {type: sliding, start: [0, 0], end: [1, 0]}\n");
        FAIL() << "an unknown wall type was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(e.message().find("unknown prescribedMotion model 'sliding'"), std::string::npos)
            << e.message();
    }
    EXPECT_THROW(demProps("walls:\n  w: {type: fixed, start: [0, 0], end: [1, 0], startt: 1}\n"),
                 InputError);
}

} // namespace
} // namespace fvp::dem::test
