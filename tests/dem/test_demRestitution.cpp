// Verification: restitution and contact time of head-on disc–wall and disc–disc impacts with the
// linear spring–dashpot laws, against
// ../shared/validation/dem_linear_spring_dashpot_restitution.csv (e within 1 %, t_c within 2 %,
// independent of the impact speed; METHOD §10.5, §13.3 item 3).
//
// End-of-contact conventions (CSV header): without noTension the contact lasts until the
// spring unloads (e_n <= 0, i.e. zero overlap) and the dashpot may pull at the end: columns
// e_overlap, w0_tc_overlap. With noTension the force is clipped at zero, the discs fly apart
// from the moment the force first vanishes: columns e_forcecut, w0_tc_forcecut (t_c = time with
// a positive normal force).
#include "DemTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fvp::dem::test {
namespace {

constexpr double D = 0.01;
constexpr double R = 0.5 * D;

struct Impact {
    double restitution = 0.0;
    double contactTime = 0.0; ///< s, sub-steps with an active contact
    double forceTime = 0.0;   ///< s, sub-steps with a positive normal force
    double omega0 = 0.0;      ///< sqrt(k_n / m_eff), 1/s
};

/// Head-on impact at relative speed v0: a disc on a floor (wall) or two equal discs.
Impact impact(const std::string& contact, bool wall, double v0, double dt = 1e-6) {
    const std::string props =
        "deltaT: " + std::to_string(dt) + "\ngravity: [0, 0]\ncontact:\n" + contact +
        (wall ? "walls:\n  floor: {type: fixed, start: [-1, 0], end: [1, 0]}\n" : "");
    const ParameterValues p = demProps(props);
    std::vector<Disc> discs;
    const double gap = 0.37 * v0 * dt; // contact starts inside the first sub-steps
    if (wall)
        discs.push_back(Disc{Vector(0, R + gap), D, Vector(0, -v0)});
    else {
        discs.push_back(Disc{Vector(-R - 0.5 * gap, 0), D, Vector(0.5 * v0, 0)});
        discs.push_back(Disc{Vector(R + 0.5 * gap, 0), D, Vector(-0.5 * v0, 0)});
    }
    DemSystem s(p, makeBodies(discs));
    const double m = s.fields().mass[0];
    const double mEff = wall ? m : 0.5 * m;
    Impact out;
    out.omega0 = std::sqrt(*s.contactLaw().normal().linearStiffness() / mEff);
    bool started = false;
    double t = 0.0;
    for (long k = 0; k < 100000; ++k, t += dt) {
        s.advance(t, dt);
        const auto c = s.contacts();
        if (!c.empty()) {
            started = true;
            out.contactTime += dt;
            if (c.front().force.normal > 0.0)
                out.forceTime += dt;
        } else if (started) {
            break;
        }
    }
    const auto& u = s.fields().velocity;
    out.restitution = wall ? u[0].y() / v0 : (u[1].x() - u[0].x()) / v0;
    return out;
}

std::string viscous(double alphaCn, bool noTension, double stepsPerPeriod = 300) {
    return "  normal: {type: incrementalSpring, incrementalSpring: {stepsPerPeriod: " +
           std::to_string(stepsPerPeriod) +
           "}}\n"
           "  damping: {type: viscous, viscous: {alphaCn: " +
           std::to_string(alphaCn) + "}}\n  tangential: none\n" +
           (noTension ? "  noTension: true\n" : "");
}

/// Every CSV row, disc–wall and disc–disc, both end-of-contact conventions. `maxZeta` limits
/// the rows, `steps` is alpha_tm (DEM steps per natural period of m on k_n).
int checkCsv(double steps, double maxZeta, bool pairs) {
    int rows = 0;
    for (const auto& row : readCsv("dem_linear_spring_dashpot_restitution.csv")) {
        const double zeta = std::stod(row.at("zeta"));
        if (zeta > maxZeta)
            continue;
        for (const bool wall : {true, false}) {
            if (!wall && !pairs)
                continue;
            // zeta = alpha_cn sqrt(m/m_eff): alpha_cn against a wall, sqrt(2) alpha_cn for a pair.
            const double alpha = wall ? zeta : zeta / std::sqrt(2.0);
            const Impact a = impact(viscous(alpha, false, steps), wall, 1.0);
            const double e = std::stod(row.at("e_overlap"));
            const double w0tc = std::stod(row.at("w0_tc_overlap"));
            const std::string what =
                (wall ? "disc-wall" : "disc-disc") + std::string(" zeta ") + row.at("zeta");
            EXPECT_NEAR(a.restitution, e, 0.01 * e + 1e-4) << what;
            EXPECT_NEAR(a.omega0 * a.contactTime, w0tc, 0.02 * w0tc) << what;

            const Impact b = impact(viscous(alpha, true, steps), wall, 1.0);
            const double ef = std::stod(row.at("e_forcecut"));
            const double w0tcf = std::stod(row.at("w0_tc_forcecut"));
            EXPECT_NEAR(b.restitution, ef, 0.01 * ef) << what << " noTension";
            EXPECT_NEAR(b.omega0 * b.forceTime, w0tcf, 0.02 * w0tcf) << what << " noTension";
            ++rows;
        }
    }
    return rows;
}

TEST(DemRestitution, ViscousAlphaCnMatchesTheCsvForWallAndPairImpacts) {
    // 2000 steps per period (>= 1000 per contact): the time discretisation is negligible.
    EXPECT_EQ(checkCsv(2000, 1.0, true), 20);
}

TEST(DemRestitution, AtThePapersResolutionForModerateDamping) {
    // alpha_tm = 300 [Z09]: a disc–wall contact lasts ~150 steps. Up to zeta = 0.5 the first-order
    // symplectic Euler meets the tolerances; above, the exit speed is so small that the last step
    // of the contact costs > 1 % of e (2 % at zeta = 0.6, 4 % at 0.7).
    EXPECT_EQ(checkCsv(300, 0.5, false), 8);
}

TEST(DemRestitution, RestitutionDampingGivesTheRequestedCoefficient) {
    for (const double e : {0.9, 0.5, 0.229, 0.1})
        for (const bool wall : {true, false})
            for (const std::string normal : {"incrementalSpring", "linearSpring"}) {
                const Impact a = impact("  normal: {type: " + normal + ", " + normal +
                                            ": {stepsPerPeriod: 1000}}\n" +
                                            "  damping: {type: restitution, restitution: "
                                            "{coefficient: " +
                                            std::to_string(e) + "}}\n  tangential: none\n",
                                        wall, 0.8);
                EXPECT_NEAR(a.restitution, e, 0.01 * e) << normal << (wall ? " wall" : " pair");
            }
}

TEST(DemRestitution, IsIndependentOfTheImpactSpeed) {
    for (const bool wall : {true, false}) {
        const double e0 = impact(viscous(0.3, false), wall, 1.0).restitution;
        for (const double v0 : {0.01, 0.1, 3.0}) {
            const Impact a = impact(viscous(0.3, false), wall, v0);
            EXPECT_NEAR(a.restitution, e0, 2e-3 * e0) << "v0 = " << v0;
        }
    }
}

TEST(DemRestitution, PaperParametersGiveThePaperRestitutions) {
    // METHOD §10.5: alpha_tm = 300, alpha_cn = 0.3, dt = 1e-6 s: disc–wall zeta = 0.3, e = 0.372,
    // t_c = 1.57e-4 s; disc–disc zeta = 0.424, e = 0.229, t_c = 1.17e-4 s. At this resolution a
    // disc–disc contact has ~106 steps and the dashpot's half-step lag of symplectic Euler
    // raises e by ~1.4 % (it vanishes as 1/alpha_tm, see the CSV test at 2000 steps), so e is
    // checked to 2 % here.
    const std::string law = "  tangential: none\n";
    const Impact w = impact(law, true, 1.0);
    const Impact p = impact(law, false, 1.0);
    EXPECT_NEAR(w.restitution, 0.372, 0.01 * 0.372);
    EXPECT_NEAR(p.restitution, 0.229, 0.02 * 0.229);
    EXPECT_NEAR(w.contactTime, 1.57e-4, 0.02 * 1.57e-4);
    EXPECT_NEAR(p.contactTime, 1.17e-4, 0.02 * 1.17e-4);
}

} // namespace
} // namespace fvp::dem::test
