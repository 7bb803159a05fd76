// Prescribed motions (libcore/motion/, family prescribedMotion): fixed, removeAt and translate are
// pure functions of time; presence, displacement, velocity and the next event at and around the
// event times; their blocks are validated. The family belongs to libcore (no libdem needed).
#include "libcore/config/Parameters.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/motion/PrescribedMotion.hpp"
#include "libcore/registerCoreModels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

namespace fvp {
namespace {

/// The motion chosen by `motion:` in a block (the shape of an FVP group's `motion:`).
std::unique_ptr<PrescribedMotion> motionOf(const std::string& yaml) {
    registerCoreModels();
    ParameterSchema s("test");
    s.model("motion", PrescribedMotion::familyName()).required();
    const ParameterValues p = s.read(Dictionary::fromString(yaml, "motion.yaml"));
    EXPECT_EQ(p.model("motion").family, "prescribedMotion");
    return PrescribedMotion::Factory::instance().create(p.model("motion"));
}

std::optional<InputError> errorOf(const std::string& yaml) {
    try {
        (void)motionOf(yaml);
    } catch (const InputError& e) {
        return e;
    }
    return std::nullopt;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

TEST(PrescribedMotion, FamilyIsRegisteredByLibcore) {
    registerCoreModels();
    const auto& factory = PrescribedMotion::Factory::instance();
    EXPECT_EQ(PrescribedMotion::familyName(), "prescribedMotion");
    for (const char* name : {"fixed", "removeAt", "translate"})
        EXPECT_TRUE(factory.has(name)) << name;
    for (const ModelInfo& info : factory.infos()) {
        if (info.name == "fixed" || info.name == "removeAt" || info.name == "translate") {
            EXPECT_EQ(info.origin, "libcore") << info.name;
        }
    }
}

TEST(PrescribedMotion, FixedIsPresentAndAtRestForEver) {
    const auto m = motionOf("motion: {type: fixed}\n");
    for (const double t : {-1e9, -1.0, 0.0, 1e-12, 1e9}) {
        EXPECT_TRUE(m->present(t)) << t;
        EXPECT_EQ(m->displacement(t), Vector::Zero()) << t;
        EXPECT_EQ(m->velocity(t), Vector::Zero()) << t;
        EXPECT_EQ(m->nextEvent(t), great) << t;
    }
    EXPECT_EQ(m->summary(), "fixed");
    EXPECT_EQ(motionOf("motion: fixed\n")->summary(), "fixed"); // shorthand
}

TEST(PrescribedMotion, RemoveAtIsGoneFromItsTimeOn) {
    const auto m = motionOf("motion: {type: removeAt, removeAt: {time: 0.5}}\n");
    EXPECT_TRUE(m->present(-1.0));
    EXPECT_TRUE(m->present(0.5 - 1e-12));
    EXPECT_FALSE(m->present(0.5)); // removed at the event time itself
    EXPECT_FALSE(m->present(0.5 + 1e-12));
    EXPECT_FALSE(m->present(1e9));
    EXPECT_EQ(m->nextEvent(-1.0), 0.5);
    EXPECT_EQ(m->nextEvent(0.5 - 1e-12), 0.5);
    EXPECT_EQ(m->nextEvent(0.5), great);
    EXPECT_EQ(m->nextEvent(2.0), great);
    for (const double t : {-1.0, 0.5, 2.0}) {
        EXPECT_EQ(m->displacement(t), Vector::Zero()) << t;
        EXPECT_EQ(m->velocity(t), Vector::Zero()) << t;
    }
    EXPECT_EQ(m->summary(), "removeAt t = 0.5 s");

    // Default time 0 (the paper's plate removed at t = 0 after settling from t = -1 s).
    const auto plate = motionOf("motion: removeAt\n");
    EXPECT_TRUE(plate->present(-1e-9));
    EXPECT_FALSE(plate->present(0.0));
    EXPECT_EQ(plate->nextEvent(-1.0), 0.0);
    EXPECT_EQ(plate->nextEvent(0.0), great);
}

TEST(PrescribedMotion, TranslateMovesBetweenStartAndEndTime) {
    const auto m = motionOf(
        "motion: {type: translate, translate: {velocity: [0, 2], startTime: 0, endTime: 0.1}}\n");
    // Before the start: at rest at the reference position.
    EXPECT_EQ(m->displacement(-0.5), Vector::Zero());
    EXPECT_EQ(m->velocity(-1e-9), Vector::Zero());
    EXPECT_EQ(m->nextEvent(-1.0), 0.0);
    // From the start (inclusive) to the end (exclusive): moving.
    EXPECT_EQ(m->displacement(0.0), Vector::Zero());
    EXPECT_EQ(m->velocity(0.0), Vector(0, 2));
    EXPECT_EQ(m->nextEvent(0.0), 0.1);
    EXPECT_NEAR(m->displacement(0.05).y(), 0.1, 1e-15);
    EXPECT_EQ(m->displacement(0.05).x(), 0.0);
    EXPECT_EQ(m->velocity(0.1 - 1e-12), Vector(0, 2));
    EXPECT_EQ(m->nextEvent(0.05), 0.1);
    // From the end on: stopped where it arrived.
    EXPECT_EQ(m->velocity(0.1), Vector::Zero());
    EXPECT_NEAR(m->displacement(0.1).y(), 0.2, 1e-15);
    EXPECT_NEAR(m->displacement(0.5).y(), 0.2, 1e-15);
    EXPECT_EQ(m->nextEvent(0.1), great);
    EXPECT_TRUE(m->present(-1.0));
    EXPECT_TRUE(m->present(1.0));
    EXPECT_EQ(m->summary(), "translate with (0, 2) m/s from t = 0 s to 0.1 s");
}

TEST(PrescribedMotion, TranslateWithoutEndTimeNeverStops) {
    // The plate pulled up at 2 m/s from t = 0 (METHOD §5.4).
    const auto m = motionOf("motion: {type: translate, translate: {velocity: [0, 2]}}\n");
    EXPECT_EQ(m->velocity(-1e-9), Vector::Zero());
    EXPECT_EQ(m->velocity(0.0), Vector(0, 2));
    EXPECT_EQ(m->velocity(1e3), Vector(0, 2));
    EXPECT_NEAR(m->displacement(10.0).y(), 20.0, 1e-12);
    EXPECT_EQ(m->nextEvent(-1.0), 0.0);
    EXPECT_EQ(m->nextEvent(0.0), great);
    EXPECT_EQ(m->summary(), "translate with (0, 2) m/s from t = 0 s");

    const auto late =
        motionOf("motion: {type: translate, translate: {velocity: [1, 0], startTime: 0.25}}\n");
    EXPECT_EQ(late->nextEvent(0.0), 0.25);
    EXPECT_EQ(late->velocity(0.25 - 1e-12), Vector::Zero());
    EXPECT_EQ(late->velocity(0.25), Vector(1, 0));
    EXPECT_NEAR(late->displacement(1.25).x(), 1.0, 1e-15);
}

TEST(PrescribedMotion, BadBlocksAreInputErrors) {
    const auto reversed = errorOf("motion: {type: translate, translate: {velocity: [0, 2], "
                                  "startTime: 1, endTime: 1}}\n");
    ASSERT_TRUE(reversed);
    EXPECT_TRUE(contains(reversed->message(), "endTime 1 is not after startTime 1"))
        << reversed->message();
    EXPECT_EQ(reversed->location().keyPath, "motion.translate.endTime");

    const auto noVelocity = errorOf("motion: translate\n");
    ASSERT_TRUE(noVelocity);
    EXPECT_TRUE(contains(noVelocity->message(), "velocity")) << noVelocity->message();

    const auto unknown = errorOf("motion: {type: translat}\n");
    ASSERT_TRUE(unknown);
    EXPECT_TRUE(contains(unknown->message(), "unknown prescribedMotion model 'translat'"))
        << unknown->message();
    EXPECT_TRUE(contains(unknown->message(), "translate")) << unknown->message(); // did you mean

    const auto extra = errorOf("motion: {type: removeAt, removeAt: {time: 0, tim: 1}}\n");
    ASSERT_TRUE(extra);
    EXPECT_TRUE(contains(extra->message(), "tim")) << extra->message();
}

} // namespace
} // namespace fvp
