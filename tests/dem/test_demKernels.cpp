// Contact kernels and laws on a single contact: analytic forces for given overlaps and
// velocities, the Coulomb cap, the history reset on separation (METHOD §10.4, §10.5).
#include "DemTestSupport.hpp"

#include "libdem/contact/ContactKernels.hpp"
#include "libdem/contact/ContactLaw.hpp"
#include "libdem/contact/damping/Restitution.hpp"
#include "libdem/contact/normal/Hertz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fvp::dem::test {
namespace {

ContactGeometry geometry(double overlap, double vn, double vt, double dt = 1e-6) {
    ContactGeometry g;
    g.overlap = overlap;
    g.normal = Vector(1.0, 0.0);
    g.tangent = Vector(0.0, 1.0);
    g.effectiveMass = 0.1;
    g.effectiveRadius = 0.0025;
    g.normalVelocity = vn;
    g.tangentialVelocity = vt;
    g.timeStep = dt;
    return g;
}

/// A contact law from the text of a `contact:` block.
ContactLaw law(const std::string& yaml, double mass = 0.2, double dt = 1e-6) {
    const ParameterValues p = demProps("contact:\n" + yaml);
    return ContactLaw(p.dict("contact"), mass, dt);
}

TEST(DemKernels, StiffnessFromStepsPerPeriodReproducesThePaperValues) {
    // METHOD §10.5: k_n/m = (2.0944e4 1/s)^2, 8.17e7 (particle mass) and 9.30e7 (disc mass).
    const double mParticles = 2700.0 * 69 * 1e-6;
    const double mDisc = 2700.0 * std::numbers::pi * 1e-4 / 4.0;
    EXPECT_NEAR(std::sqrt(kernel::stiffnessFromStepsPerPeriod(1.0, 300.0, 1e-6)), 2.0944e4, 0.1);
    EXPECT_NEAR(kernel::stiffnessFromStepsPerPeriod(mParticles, 300.0, 1e-6), 8.17e7, 0.01e7);
    EXPECT_NEAR(kernel::stiffnessFromStepsPerPeriod(mDisc, 300.0, 1e-6), 9.30e7, 0.01e7);
    // The period 2 pi sqrt(m/k) is exactly alpha_t steps.
    const double k = kernel::stiffnessFromStepsPerPeriod(mDisc, 300.0, 1e-6);
    EXPECT_NEAR(2 * std::numbers::pi * std::sqrt(mDisc / k) / 1e-6, 300.0, 1e-9);
}

TEST(DemKernels, ShearAndDampingRatiosFollowEqs26To28) {
    EXPECT_DOUBLE_EQ(kernel::shearStiffness(2.6, 0.3), 1.0);
    EXPECT_DOUBLE_EQ(kernel::viscousFromAlpha(0.3, 2.0, 8.0), 0.3 * 2.0 * 4.0);
    EXPECT_DOUBLE_EQ(kernel::shearDamping(std::sqrt(2.6), 0.3), 1.0);
    EXPECT_DOUBLE_EQ(kernel::dashpot(0.5, 2.0, 8.0), 4.0);
}

TEST(DemKernels, DampingRatioFromRestitutionInvertsTheCsvTable) {
    for (const auto& row : readCsv("dem_linear_spring_dashpot_restitution.csv")) {
        const double zeta = std::stod(row.at("zeta"));
        const double e = std::stod(row.at("e_overlap"));
        if (zeta == 0.0)
            continue;
        EXPECT_NEAR(kernel::dampingRatioFromRestitution(e), zeta, 2e-4) << "e = " << e;
    }
    EXPECT_DOUBLE_EQ(kernel::dampingRatioFromRestitution(1.0), 0.0);
}

TEST(DemKernels, NormalSprings) {
    const auto g = geometry(2e-5, 0.5, 0.0);
    EXPECT_DOUBLE_EQ(kernel::linearSpring(1e7, g), 200.0);
    EXPECT_DOUBLE_EQ(kernel::incrementalSpring(1e7, g, 100.0), 100.0 + 1e7 * 0.5 * 1e-6);
    // Hertz: F = 4/3 E* sqrt(R*) delta^1.5 / depth, dF/d delta = 2 E* sqrt(R* delta)/depth.
    const NormalResponse h = kernel::hertz(1e9, 2.0, g);
    EXPECT_NEAR(h.elastic, 4.0 / 3.0 * 1e9 * std::sqrt(0.0025) * std::pow(2e-5, 1.5) / 2.0, 1e-9);
    EXPECT_NEAR(h.stiffness, 2.0 * 1e9 * std::sqrt(0.0025 * 2e-5) / 2.0, 1e-6);
    // Its stiffness is the derivative of its force.
    const double eps = 1e-9;
    const double f1 = kernel::hertz(1e9, 2.0, geometry(2e-5 + eps, 0, 0)).elastic;
    const double f0 = kernel::hertz(1e9, 2.0, geometry(2e-5 - eps, 0, 0)).elastic;
    EXPECT_NEAR((f1 - f0) / (2 * eps), h.stiffness, 1e-5 * h.stiffness);
}

TEST(DemKernels, CoulombSpringSticksThenCapsItsHistory) {
    // Stick: e_s grows by k_s v_t dt and the dashpot adds c_s v_t.
    const auto g = geometry(1e-5, 0.0, 0.2);
    auto r = kernel::incrementalCoulomb(1e7, 50.0, 0.3, 100.0, g, 10.0);
    EXPECT_FALSE(r.sliding);
    EXPECT_DOUBLE_EQ(r.history, 10.0 + 1e7 * 0.2 * 1e-6);
    EXPECT_DOUBLE_EQ(r.force, r.history + 50.0 * 0.2);
    // Slip: |e_s| > mu e_n caps the history itself at mu e_n and drops the dashpot.
    r = kernel::incrementalCoulomb(1e7, 50.0, 0.3, 100.0, g, 29.0);
    EXPECT_TRUE(r.sliding);
    EXPECT_DOUBLE_EQ(r.history, 30.0);
    EXPECT_DOUBLE_EQ(r.force, 30.0);
    // Negative direction.
    r = kernel::incrementalCoulomb(1e7, 50.0, 0.3, 100.0, geometry(1e-5, 0, -0.2), -29.0);
    EXPECT_DOUBLE_EQ(r.history, -30.0);
    EXPECT_DOUBLE_EQ(r.force, -30.0);
    // Reversal after sliding unloads from the cap at once (no stored excess).
    r = kernel::incrementalCoulomb(1e7, 0.0, 0.3, 100.0, geometry(1e-5, 0, -1.0), 30.0);
    EXPECT_DOUBLE_EQ(r.history, 20.0);
}

TEST(DemContactLaw, PaperLawGivesAnalyticForces) {
    // k_n from alpha_t = 300, dt = 1e-6, m = 0.2; c_n = 0.3 2 sqrt(m k_n); k_s = k_n/2.6.
    const ContactLaw l = law("  normal: {type: incrementalSpring}\n");
    const double kn = 0.2 * std::pow(2 * std::numbers::pi / 300e-6, 2);
    const double cn = 0.3 * 2 * std::sqrt(0.2 * kn);
    const double ks = kn / 2.6, cs = cn / std::sqrt(2.6);
    ContactHistory h{50.0, 1.0};
    const auto g = geometry(1e-5, 0.1, 0.05);
    const ContactForce f = l.evaluate(g, h);
    ASSERT_TRUE(f.active);
    EXPECT_NEAR(h.normal, 50.0 + kn * 0.1e-6, 1e-9);
    EXPECT_NEAR(f.normal, h.normal + cn * 0.1, 1e-9);
    EXPECT_NEAR(h.tangential, 1.0 + ks * 0.05e-6, 1e-9);
    EXPECT_NEAR(f.tangential, h.tangential + cs * 0.05, 1e-9);
}

TEST(DemContactLaw, LinearSpringUsesTheOverlapAndKeepsNoNormalHistory) {
    const ContactLaw l = law("  normal: {type: linearSpring, linearSpring: {stiffness: 1e7}}\n"
                             "  damping: {type: viscous, viscous: {normalCoefficient: 100}}\n"
                             "  tangential: none\n");
    ContactHistory h;
    const ContactForce f = l.evaluate(geometry(3e-5, -0.2, 0.4), h);
    ASSERT_TRUE(f.active);
    EXPECT_DOUBLE_EQ(f.normal, 1e7 * 3e-5 - 100 * 0.2);
    EXPECT_DOUBLE_EQ(f.tangential, 0.0);
    EXPECT_EQ(h, ContactHistory{});
}

TEST(DemContactLaw, HistoryResetsWhenTheSpringUnloads) {
    // Eq. 24 + reset: e_n <= 0 ends the contact, no force, both springs zeroed.
    const ContactLaw l = law("  normal: {type: incrementalSpring, incrementalSpring: "
                             "{stiffness: 1e7}}\n");
    ContactHistory h{5.0, 3.0};
    const ContactForce f = l.evaluate(geometry(1e-7, -1.0, 0.0), h); // e_n: 5 - 10 < 0
    EXPECT_FALSE(f.active);
    EXPECT_EQ(f.normal, 0.0);
    EXPECT_EQ(f.tangential, 0.0);
    EXPECT_EQ(h, ContactHistory{});
}

TEST(DemContactLaw, NoTensionClampsTheDashpot) {
    const std::string block = "  normal: {type: linearSpring, linearSpring: {stiffness: 1e7}}\n"
                              "  damping: {type: viscous, viscous: {normalCoefficient: 1000}}\n";
    ContactHistory h;
    // Separating fast: k delta = 10, c v_n = -1000: attractive without the clamp.
    EXPECT_LT(law(block).evaluate(geometry(1e-6, -1.0, 0.0), h).normal, 0.0);
    const ContactForce f = law(block + "  noTension: true\n").evaluate(geometry(1e-6, -1, 0), h);
    EXPECT_TRUE(f.active);
    EXPECT_EQ(f.normal, 0.0);
}

TEST(DemContactLaw, CoulombCapUsesTheElasticNormalForce) {
    const ContactLaw l = law("  normal: {type: linearSpring, linearSpring: {stiffness: 1e7}}\n"
                             "  tangential: {type: incrementalCoulomb, incrementalCoulomb: "
                             "{friction: 0.5, stiffness: 1e12}}\n");
    ContactHistory h;
    const ContactForce f = l.evaluate(geometry(1e-5, 0.0, 1.0), h); // e_s = 1e6 >> cap
    EXPECT_TRUE(f.sliding);
    EXPECT_DOUBLE_EQ(f.tangential, 0.5 * 100.0);
    EXPECT_DOUBLE_EQ(h.tangential, 50.0);
}

TEST(DemContactLaw, RestitutionDampingScalesWithTheEffectiveMass) {
    const ContactLaw l = law("  normal: {type: linearSpring, linearSpring: {stiffness: 1e7}}\n"
                             "  damping: {type: restitution, restitution: {coefficient: 0.5}}\n");
    const double zeta = kernel::dampingRatioFromRestitution(0.5);
    for (double m : {0.05, 0.2}) {
        const auto r = l.linearResponse(m);
        ASSERT_TRUE(r);
        EXPECT_NEAR(r->zeta, zeta, 1e-12);
        EXPECT_NEAR(r->restitution, 0.5, 1e-12);
    }
}

TEST(DemContactLaw, HertzAcceptsRestitutionAndDerivesTheShearStiffnessPerContact) {
    const ContactLaw l = law("  poissonRatio: 0.25\n"
                             "  normal: {type: hertz, hertz: {youngsModulus: 7e10}}\n"
                             "  damping: {type: restitution, restitution: {coefficient: 0.9}}\n");
    const auto* hz = dynamic_cast<const normal::Hertz*>(&l.normal());
    ASSERT_NE(hz, nullptr);
    EXPECT_NEAR(hz->effectiveModulus(), 7e10 / (2 * (1 - 0.0625)), 1.0);
    EXPECT_FALSE(l.linearResponse(0.1));
    ContactHistory h;
    const auto g = geometry(1e-6, 0.0, 1e-3);
    const ContactForce f = l.evaluate(g, h);
    const NormalResponse n = kernel::hertz(hz->effectiveModulus(), 1.0, g);
    EXPECT_NEAR(f.normal, n.elastic, 1e-9 * n.elastic);
    EXPECT_NEAR(h.tangential, n.stiffness / 2.5 * 1e-3 * 1e-6, 1e-12);
}

TEST(DemContactLaw, IncompatibleCombinationsAreInputErrorsAtStartUp) {
    try {
        law("  normal: {type: hertz, hertz: {youngsModulus: 7e10}}\n"
            "  damping: {type: viscous}\n");
        FAIL() << "hertz + viscous(alphaCn) must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("alphaCn"), std::string::npos) << e.what();
        EXPECT_NE(e.hint().find("restitution"), std::string::npos) << e.hint();
    }
    EXPECT_THROW(law("  normal: {type: linearSpring, linearSpring: {stiffness: 1e7, "
                     "stepsPerPeriod: 100}}\n"),
                 InputError);
    EXPECT_THROW(law("  damping: {type: viscous, viscous: {alphaCn: 0.3, normalCoefficient: 1}}\n"),
                 InputError);
    EXPECT_THROW(law("  damping: {type: restitution, restitution: {coefficient: 0}}\n"),
                 InputError);
    EXPECT_THROW(law("  normal: {type: hertz}\n"), InputError); // youngsModulus is required
    EXPECT_THROW(law("  tangential: {type: coulomb}\n"), InputError);
}

} // namespace
} // namespace fvp::dem::test
