// Verification: a solid disc released on an incline rolls without slip (a = 2/3 g sin theta)
// or slides with spin (a = g (sin theta - mu cos theta), alpha R = 2 mu g cos theta), against
// ../shared/validation/dem_incline_rolling_sliding.csv (acceleration within 1 %). The incline is
// a horizontal floor segment with tilted gravity; the tangential spring must give static
// friction for the rolling rows.
#include "DemTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fvp::dem::test {
namespace {

struct Motion {
    double a;      ///< m/s^2 along the incline
    double alphaR; ///< m/s^2, |d omega/dt| R
};

/// Slope of y(t) by least squares.
double slope(const std::vector<double>& t, const std::vector<double>& y) {
    double st = 0, sy = 0, stt = 0, sty = 0;
    const double n = static_cast<double>(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
        st += t[k];
        sy += y[k];
        stt += t[k] * t[k];
        sty += t[k] * y[k];
    }
    return (n * sty - st * sy) / (n * stt - st * st);
}

Motion roll(double thetaDeg, double mu) {
    const double theta = thetaDeg * std::numbers::pi / 180.0, g = 9.81, D = 0.01;
    const ParameterValues p = demProps(
        "deltaT: 1e-5\ngravity: [" + std::to_string(g * std::sin(theta)) + ", " +
        std::to_string(-g * std::cos(theta)) +
        "]\ncontact:\n  tangential: {type: incrementalCoulomb, incrementalCoulomb: {friction: " +
        std::to_string(mu) + "}}\nwalls:\n  incline: {type: fixed, start: [-1, 0], end: [4, 0]}\n");
    DemSystem s(p, makeBodies({{Vector(0, 0.5 * D), D}}));
    std::vector<double> ts, us, ws;
    double t = 0.0;
    for (int k = 0; k < 300; ++k) {
        s.advance(t, 1e-3);
        t += 1e-3;
        if (t > 0.05) { // after the normal contact has settled
            ts.push_back(t);
            us.push_back(s.fields().velocity[0].x());
            ws.push_back(s.fields().angularVelocity[0]);
        }
    }
    EXPECT_EQ(s.lastStep().wallContacts, 1);
    return Motion{slope(ts, us), std::abs(slope(ts, ws)) * 0.5 * D};
}

TEST(DemIncline, SolidDiscRollsOrSlidesAsTheCsvSays) {
    int rows = 0;
    for (const auto& row : readCsv("dem_incline_rolling_sliding.csv")) {
        if (row.at("shape") != "solid_disk")
            continue; // inertiaModel disc is I = m R^2 / 2
        const double theta = std::stod(row.at("theta_deg"));
        const double mu = std::stod(row.at("mu"));
        const double a = std::stod(row.at("a_m_s2"));
        const double alphaR = std::stod(row.at("alphaR_m_s2"));
        const Motion m = roll(theta, mu);
        EXPECT_NEAR(m.a, a, 0.01 * a) << row.at("regime") << " theta " << theta << " mu " << mu;
        EXPECT_NEAR(m.alphaR, alphaR, 0.01 * alphaR)
            << row.at("regime") << " theta " << theta << " mu " << mu;
        ++rows;
    }
    EXPECT_EQ(rows, 12);
}

TEST(DemIncline, LaunchedDiscEndsRollingAtTwoThirdsOfItsSpeed) {
    // Companion check of the CSV header: v0 without spin slides for v0/(3 mu g), then rolls at
    // 2/3 v0 (no rolling resistance).
    const double v0 = 1.0, mu = 0.3, D = 0.01;
    const ParameterValues p =
        demProps("deltaT: 1e-5\ncontact:\n  tangential: {type: incrementalCoulomb, "
                 "incrementalCoulomb: {friction: 0.3}}\n"
                 "walls:\n  floor: {type: fixed, start: [-1, 0], end: [4, 0]}\n");
    DemSystem s(p, makeBodies({{Vector(0, 0.5 * D), D, Vector(v0, 0)}}));
    double t = 0.0;
    for (int k = 0; k < 250; ++k, t += 1e-3)
        s.advance(t, 1e-3);
    EXPECT_GT(t, v0 / (3 * mu * 9.81));
    EXPECT_NEAR(s.fields().velocity[0].x(), 2.0 / 3.0 * v0, 0.01 * v0);
    EXPECT_NEAR(-s.fields().angularVelocity[0] * 0.5 * D, s.fields().velocity[0].x(), 0.01 * v0);
}

} // namespace
} // namespace fvp::dem::test
