#include "TestParticles.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/selection/Plugins.hpp"
#include "libcore/time/Time.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

namespace fvp::test {

ParameterSchema TestParticles::propertiesSchema() {
    ParameterSchema s("testParticles (constant/testProperties.yaml)");
    s.vector("gravity").unit("m/s^2").defaultValue(Vector(0.0, -9.81)).doc("gravity");
    s.vector("boxMin").unit("m").defaultValue(Vector(0.0, 0.0)).doc("lower corner of the box");
    s.vector("boxMax").unit("m").defaultValue(Vector(1.0, 1.0)).doc("upper corner of the box");
    s.real("restitution").defaultValue(0.9).range(0.0, 1.0).doc("wall restitution");
    s.real("kick").unit("m/s").defaultValue(0.01).nonNegative().doc("random kick per step");
    s.real("courant").defaultValue(0.2).positive().doc("max |u| dt / spacing");
    s.real("spacing").unit("m").defaultValue(0.01).positive().doc("length of the Courant number");
    s.real("stepDelay")
        .unit("s")
        .defaultValue(0.0)
        .nonNegative()
        .doc("wall time to sleep per step (signal tests)");
    s.real("nanAtTime")
        .unit("s")
        .doc("test hook (failure tests): the first step that ends at or after this time gives "
             "particle 1 a NaN velocity, which the module's check reports as a NumericalError");
    return s;
}

TestParticles::TestParticles(const ModelChoice& choice, RunContext& context)
    : SolverModule(context),
      props_(propertiesSchema().read(context.runCase.dictionary("constant/testProperties.yaml"))),
      gravity_(props_.vector("gravity")), boxMin_(props_.vector("boxMin")),
      boxMax_(props_.vector("boxMax")), restitution_(props_.real("restitution")),
      kick_(props_.real("kick")), courant_(props_.real("courant")),
      spacing_(props_.real("spacing")), stepDelay_(props_.real("stepDelay")),
      nanAtTime_(props_.has("nanAtTime") ? props_.real("nanAtTime") : great) {
    (void)choice;
    particles_.add<Vector>(field::position, "m", {}, "position", Vector::Zero());
    particles_.add<Vector>(field::velocity, "m/s", {}, "velocity", Vector::Zero());
    particles_.add<std::int32_t>(field::type, "-", {}, "particle type");
    particles_.add<std::int64_t>("id", "-", {}, "original index");
    dtPrev_ = context.time.deltaTSetting();
}

void TestParticles::readState(const StateReader& state) {
    state.getParticles("particles", particles_);
    if (state.has("testParticles.rng")) {
        std::istringstream in(state.getString("testParticles.rng"));
        in >> rng_;
        dtPrev_ = state.getReal("testParticles.dtPrev");
        quietSteps_ = static_cast<long>(state.getInt("testParticles.quietSteps"));
    } else {
        rng_.seed(12345);
    }
}

void TestParticles::writeState(StateWriter& state) const {
    state.putParticles("particles", particles_);
    std::ostringstream out;
    out << rng_;
    state.put("testParticles.rng", out.str());
    state.put("testParticles.dtPrev", dtPrev_);
    state.put("testParticles.quietSteps", static_cast<std::int64_t>(quietSteps_));
}

double TestParticles::uniform() {
    // Explicit conversion: std::uniform_real_distribution is not the same on every library.
    return static_cast<double>(rng_() >> 11) * 0x1.0p-52 - 1.0;
}

double TestParticles::maxDeltaT() const {
    double umax = 0.0;
    for (const auto& u : particles_.get<Vector>(field::velocity))
        umax = std::max(umax, u.norm());
    double dt = dtPrev_;
    limitedBy_ = "previous";
    while (umax * dt / spacing_ >= courant_) {
        dt *= 0.5;
        limitedBy_ = "courant";
    }
    if (limitedBy_ == "previous" && quietSteps_ >= 20 &&
        umax * 2 * dt / spacing_ < 0.5 * courant_) {
        dt *= 2;
        limitedBy_ = "recovery";
    }
    return std::min(dt, context().time.maxDeltaT());
}

void TestParticles::solve(double t, double dt) {
    auto& x = particles_.get<Vector>(field::position);
    auto& u = particles_.get<Vector>(field::velocity);
    for (std::size_t i = 0; i < x.size(); ++i) {
        // Sequenced draws (argument order is unspecified; gcc evaluated y first).
        const double ky = uniform();
        const double kx = uniform();
        u[i] += dt * gravity_ + kick_ * Vector(kx, ky);
        x[i] += dt * u[i];
        for (int d = 0; d < dim; ++d) {
            if (x[i][d] < boxMin_[d]) {
                x[i][d] = 2 * boxMin_[d] - x[i][d];
                u[i][d] = -restitution_ * u[i][d];
            } else if (x[i][d] > boxMax_[d]) {
                x[i][d] = 2 * boxMax_[d] - x[i][d];
                u[i][d] = -restitution_ * u[i][d];
            }
        }
    }
    if (t + dt >= nanAtTime_ && x.size() > 1)
        u[1].x() = std::numeric_limits<double>::quiet_NaN();
    // The solvers' check: a non-finite particle stops the run, naming it, the step and the time.
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!x[i].allFinite() || !u[i].allFinite())
            throw NumericalError(
                fmt::format("particle {} has a non-finite position or velocity", i),
                fmt::format("particle {}", i), context().time.timeIndex() + 1, t + dt,
                "remove nanAtTime from constant/testProperties.yaml");
    // Steps since the step last changed (halving or recovery restart the count).
    quietSteps_ = (dt != dtPrev_) ? 0 : quietSteps_ + 1;
    dtPrev_ = dt;
    if (stepDelay_ > 0)
        std::this_thread::sleep_for(std::chrono::duration<double>(stepDelay_));
}

std::string TestParticles::stepSummary() const {
    return fmt::format("limited by {}", limitedBy_);
}

} // namespace fvp::test

OPENFVP_PLUGIN_REGISTER {
    fvp::SolverModule::Factory::instance().add<fvp::test::TestParticles>("testParticles");
}
