// testParticles: a small solver module used only by the tests (not installed). Ballistic
// particles under gravity in a box with restitution walls and a random kick per step, with an
// adaptive step controller that halves and recovers like the FVP CFL control (METHOD §6.2).
// Its state (particles, random generator, controller) must be saved completely for a restart
// to continue bitwise identically — which is what the restart tests check of the driver.
//
// YAML (constant/testProperties.yaml):
//     gravity: [0, -9.81]     # m/s^2
//     boxMin: [0, 0]          # m
//     boxMax: [1, 1]          # m
//     restitution: 0.9        # -
//     kick: 0.01              # m/s, amplitude of the random velocity kick per step
//     courant: 0.2            # -, max |u| dt / spacing
//     spacing: 0.01           # m
//     stepDelay: 0            # s of wall time per step (lets signal tests catch a run mid-way)
//     nanAtTime: 0.3          # optional test hook: particle 1's velocity becomes NaN then
#pragma once

#include "libcore/driver/SolverModule.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <random>

namespace fvp::test {

class TestParticles : public SolverModule {
public:
    /// Coefficients in controlDict's `solver:` block: none (properties live in constant/).
    static ParameterSchema schema() { return ParameterSchema("testParticles"); }
    static ParameterSchema propertiesSchema();
    static std::string description() {
        return "test-only ballistic particles with a random kick and an adaptive step";
    }
    TestParticles(const ModelChoice& choice, RunContext& context);

    void readState(const StateReader& state) override;
    void writeState(StateWriter& state) const override;
    double maxDeltaT() const override;
    void solve(double t, double dt) override;
    const ParticleSet& particles() const override { return particles_; }
    std::string stepSummary() const override;

private:
    double uniform(); // in [-1, 1), from the saved generator

    ParameterValues props_;
    Vector gravity_, boxMin_, boxMax_;
    double restitution_, kick_, courant_, spacing_, stepDelay_, nanAtTime_;

    ParticleSet particles_;
    std::mt19937_64 rng_;
    double dtPrev_ = 0.0;
    long quietSteps_ = 0;
    mutable std::string limitedBy_;
};

} // namespace fvp::test
