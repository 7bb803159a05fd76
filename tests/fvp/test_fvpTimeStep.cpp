// The CFL control of the FVP step (eq. 21, METHOD §6.2): halving, recovery, restore.
#include "libfvp/solver/TimeStepControl.hpp"

#include <gtest/gtest.h>

using fvp::CflController;

namespace {
constexpr double eps = 0.2;
constexpr double dtMax = 1.0e-4;
} // namespace

TEST(FvpCflControl, StartHalvesUntilTheCourantNumberIsBelowEpsilon) {
    CflController c(eps, 20, dtMax);
    // rate 5000 1/s: C(1e-4) = 0.5, C(5e-5) = 0.25, C(2.5e-5) = 0.125 < 0.2.
    c.start(1.0e-4, 5000.0);
    EXPECT_DOUBLE_EQ(c.deltaT(), 2.5e-5);
    EXPECT_EQ(c.limitedBy(), "courant");
    c.start(1.0e-4, 100.0); // C = 0.01: no halving
    EXPECT_DOUBLE_EQ(c.deltaT(), 1.0e-4);
    c.start(1.0e-3, 0.0); // never above maxDeltaT
    EXPECT_DOUBLE_EQ(c.deltaT(), dtMax);
}

TEST(FvpCflControl, CExactlyEpsilonIsHalved) {
    CflController c(eps, 20, dtMax);
    c.start(1.0e-4, eps / 1.0e-4); // C(dt) = epsilon exactly: the test is C >= epsilon
    EXPECT_DOUBLE_EQ(c.deltaT(), 5.0e-5);
}

TEST(FvpCflControl, RecoversAfterTwentyQuietStepsAndNotBefore) {
    CflController c(eps, 20, dtMax);
    c.start(1.0e-4, 3000.0); // C(1e-4) = 0.3 -> 5e-5 (C = 0.15)
    ASSERT_DOUBLE_EQ(c.deltaT(), 5.0e-5);
    // Quiet: C(2 dt) = rate * 1e-4 < 0.1  <=>  rate < 1000.
    for (int k = 0; k < 19; ++k) {
        c.update(900.0);
        EXPECT_DOUBLE_EQ(c.deltaT(), 5.0e-5) << "step " << k;
    }
    EXPECT_EQ(c.quietSteps(), 19);
    c.update(900.0);
    EXPECT_DOUBLE_EQ(c.deltaT(), 1.0e-4);
    EXPECT_EQ(c.limitedBy(), "recovery");
    EXPECT_EQ(c.quietSteps(), 0);
    // At maxDeltaT there is nothing to recover.
    for (int k = 0; k < 30; ++k)
        c.update(10.0);
    EXPECT_DOUBLE_EQ(c.deltaT(), dtMax);
}

TEST(FvpCflControl, ALoudStepResetsTheQuietCount) {
    CflController c(eps, 20, dtMax);
    c.start(1.0e-4, 3000.0);
    for (int k = 0; k < 10; ++k)
        c.update(900.0);
    c.update(1500.0); // C(2 dt) = 0.15 >= 0.1: not quiet, C(dt) = 0.075 < 0.2: no halving
    EXPECT_EQ(c.quietSteps(), 0);
    EXPECT_DOUBLE_EQ(c.deltaT(), 5.0e-5);
    c.update(8000.0); // C(5e-5) = 0.4 -> 2.5e-5 (0.2, still >= eps) -> 1.25e-5 (0.1)
    EXPECT_DOUBLE_EQ(c.deltaT(), 1.25e-5);
    EXPECT_EQ(c.limitedBy(), "courant");
}

TEST(FvpCflControl, RestoreContinuesTheCount) {
    CflController a(eps, 20, dtMax), b(eps, 20, dtMax);
    a.start(1.0e-4, 3000.0);
    for (int k = 0; k < 12; ++k)
        a.update(900.0);
    b.restore(a.deltaT(), a.quietSteps(), a.limitedBy());
    for (int k = 0; k < 8; ++k) {
        a.update(900.0);
        b.update(900.0);
    }
    EXPECT_EQ(a.deltaT(), b.deltaT());
    EXPECT_DOUBLE_EQ(b.deltaT(), 1.0e-4);
}
