// The PMS rigid-body projection (libcoupling/pms/RigidProjection.hpp, METHOD §9) and the
// body-local lattice of the bodyParticles generator (METHOD §13.2): the lattice numbers of
// METHOD (69 particles, sum |q|^2 = 752 dl^2, I/M = 10.90 and 11.07 dl^2), a rigid field is
// reproduced exactly, the projection conserves each body's linear and angular momentum, the
// incremental form of eq. 34 equals the direct one for a rigid start field.
#include "libcoupling/pms/RigidProjection.hpp"
#include "libcoupling/preprocessing/BodyParticles.hpp"
#include "libdem/bodies/Bodies.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace fvp::coupling {
namespace {

constexpr double dl = 1.0e-3;
constexpr double D = 10.0 * dl;

TEST(BodyLattice, TenSpacingDiscHas69ParticlesAndSum752) {
    const std::vector<Vector> q = bodyLattice(D, dl);
    EXPECT_EQ(q.size(), 69u);
    double sum = 0.0;
    Vector mean = Vector::Zero();
    for (const Vector& p : q) {
        sum += p.squaredNorm();
        mean += p;
        EXPECT_LT(p.norm(), 0.5 * D);
    }
    EXPECT_NEAR(sum / (dl * dl), 752.0, 1e-9);
    EXPECT_LT(mean.norm(), 1e-15); // centred: the centroid is the disc centre
    // The DEM's particle-mass convention counts the same nodes.
    const dem::LatticeDisc ld = dem::latticeDisc(D, dl);
    EXPECT_EQ(static_cast<std::size_t>(ld.count), q.size());
    EXPECT_NEAR(ld.sumRadiusSquared, 752.0, 1e-9);
}

TEST(BodyInertia, MethodRatios) {
    const std::vector<Vector> q = bodyLattice(D, dl);
    const double m = 2.7; // any particle mass
    const double M = m * static_cast<double>(q.size());
    EXPECT_NEAR(bodyInertia(InertiaModel::Particles, q, m, D, dl) / (M * dl * dl), 10.90, 0.005);
    EXPECT_NEAR(bodyInertia(InertiaModel::ParticlesCell, q, m, D, dl) / (M * dl * dl), 11.07,
                0.005);
    EXPECT_NEAR(bodyInertia(InertiaModel::Disc, q, m, D, dl) / (M * dl * dl), 12.5, 1e-12);
}

std::vector<Vector> leverArms(double theta) {
    std::vector<Vector> q;
    for (const Vector& q0 : bodyLattice(D, dl))
        q.push_back(rotate(theta, q0));
    return q;
}

TEST(RigidProjection, RigidFieldIsReproduced) {
    const auto q = leverArms(0.3);
    const Vector uc(0.12, -0.7);
    const double omega = 4.5;
    std::vector<Vector> u;
    for (const Vector& qi : q)
        u.push_back(uc + crossOmega(omega, qi));
    const double m = 0.0027;
    const double I = bodyInertia(InertiaModel::Particles, q, m, D, dl);
    const RigidVelocity r = projectRigid(q, u, m, I, OmegaForm::Direct);
    EXPECT_NEAR((r.velocity - uc).norm(), 0.0, 1e-15);
    EXPECT_NEAR(r.omega, omega, 1e-12);
}

TEST(RigidProjection, ConservesLinearAndAngularMomentum) {
    const auto q = leverArms(-1.1);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<Vector> u;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const double uy = U(rng); // sequenced (argument order is unspecified), gcc's order
        u.emplace_back(U(rng), uy);
    }
    const double m = 0.0027;
    const double I = bodyInertia(InertiaModel::Particles, q, m, D, dl);
    const RigidVelocity r = projectRigid(q, u, m, I, OmegaForm::Direct);
    Vector p0 = Vector::Zero(), p1 = Vector::Zero();
    double l0 = 0.0, l1 = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Vector rigid = r.velocity + crossOmega(r.omega, q[i]);
        p0 += m * u[i];
        p1 += m * rigid;
        l0 += m * cross(q[i], u[i]);
        l1 += m * cross(q[i], rigid);
    }
    EXPECT_NEAR((p1 - p0).norm(), 0.0, 1e-15 * (1.0 + p0.norm()));
    EXPECT_NEAR(l1, l0, 1e-15 * (1.0 + std::abs(l0)) + 1e-18);
    // A larger inertia (disc) lowers omega, and with it the angular momentum, by I_p / I_disc.
    const double Idisc = bodyInertia(InertiaModel::Disc, q, m, D, dl);
    const RigidVelocity rd = projectRigid(q, u, m, Idisc, OmegaForm::Direct);
    EXPECT_NEAR(rd.omega, r.omega * I / Idisc, 1e-12 * std::abs(r.omega));
}

TEST(RigidProjection, IncrementalEqualsDirectForARigidStartField) {
    const auto q = leverArms(0.7);
    const Vector ucStart(0.05, 0.02);
    const double omegaStart = -2.0;
    std::vector<Vector> uStart, u;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-0.1, 0.1);
    for (const Vector& qi : q) {
        uStart.push_back(ucStart + crossOmega(omegaStart, qi));
        const double uy = U(rng); // sequenced (argument order is unspecified), gcc's order
        u.push_back(uStart.back() + Vector(U(rng), uy));
    }
    const double m = 0.0027;
    const double I = bodyInertia(InertiaModel::Particles, q, m, D, dl);
    const RigidVelocity direct = projectRigid(q, u, m, I, OmegaForm::Direct);
    const RigidVelocity incremental =
        projectRigid(q, u, m, I, OmegaForm::Incremental, uStart, omegaStart);
    EXPECT_NEAR(incremental.omega, direct.omega, 1e-12 * (1.0 + std::abs(direct.omega)));
    EXPECT_EQ(incremental.velocity, direct.velocity);
}

TEST(RigidProjection, WordsParseAndAMisspeltOneIsAnError) {
    EXPECT_EQ(parseInertiaModel("disc"), InertiaModel::Disc);
    EXPECT_EQ(parseOmegaForm("incremental"), OmegaForm::Incremental);
    try {
        parseInertiaModel("partcles");
        ADD_FAILURE() << "no error for a misspelt inertia model";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("particles"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace fvp::coupling
