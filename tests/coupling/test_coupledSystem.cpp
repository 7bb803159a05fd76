// A tiny coupled system (libcoupling/solver/CoupledSystem.hpp) without the driver: a cylinder
// (D = 10 dl, 69 solid particles) in water in a small tank, made by the particleGen generators
// (fluidBlock, tank, disc, bodyParticles). Checked: the generator's fluid removal; the body
// stays rigid on its stored offsets; the run is bitwise the same with 1 and 2 threads and
// after a restart through a state file; collisions off runs no DEM; a DEM mass that is not the
// particles' mass and a body without particles are refused with a message saying what to set.
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcoupling/preprocessing/BodyParticles.hpp"
#include "libcoupling/registerAllModels.hpp"
#include "libcoupling/solver/CoupledSystem.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libdem/preprocessing/InitialBodies.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "ThreadCount.hpp"

#include <cstring>
#include <filesystem>
#include <string>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fvp::coupling {
namespace {

constexpr double dl = 2.0e-3;

std::string sceneYaml(double rho, double yc) {
    (void)rho;
    return fmt::format(R"(generators:
  water: {{ type: fluidBlock, fluidBlock: {{ min: [0, 0], max: [0.06, 0.05] }} }}
  tank: {{ type: tank, tank: {{ min: [0, 0], max: [0.06, 0.07], walls: [floor, left, right] }} }}
  cylinder: {{ type: disc, disc: {{ centre: [0.03, {}], diameter: 0.02 }} }}
  solid: {{ type: bodyParticles }}
)",
                       yc);
}

Scene makeScene(const std::string& yaml) {
    registerAllModels();
    ParameterSchema schema("particleGenDict");
    schema.modelMap("generators", "particleGenerator");
    const ParameterValues p = schema.read(Dictionary::fromString(yaml, "particleGenDict.yaml"));
    Scene scene;
    scene.spacing = dl;
    scene.domain.min = Vector(-0.008, -0.008);
    scene.domain.max = Vector(0.068, 0.1);
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    return scene;
}

std::filesystem::path tempFile(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           fmt::format("coupled_{}_{}_{}.fvp", name, ::getpid(),
                       ::testing::UnitTest::GetInstance()->random_seed());
}

StateReader roundTrip(const std::function<void(StateWriter&)>& put, const std::string& name) {
    StateWriter w;
    put(w);
    const auto file = tempFile(name);
    w.write(file);
    StateReader r = StateReader::read(file);
    std::filesystem::remove(file);
    return r;
}

StateReader initialState(double yc = 0.025) {
    const Scene scene = makeScene(sceneYaml(1000.0, yc));
    return roundTrip(
        [&](StateWriter& w) {
            writeInitialParticles(scene, w);
            dem::writeInitialBodies(scene.bodies, w);
        },
        "initial");
}

std::string demYaml(double rho, const std::string& massModel = "particles") {
    return fmt::format(R"(deltaT: 1.0e-6
bodies: {{ density: [{}], massModel: {}, inertiaModel: particles, particleSpacing: {} }}
walls:
  left:   {{ type: fixed, start: [0, 0],    end: [0, 0.07] }}
  bottom: {{ type: fixed, start: [0, 0],    end: [0.06, 0] }}
  right:  {{ type: fixed, start: [0.06, 0], end: [0.06, 0.07] }}
)",
                       rho, massModel, dl);
}

struct Inputs {
    CouplingSettings coupling;
    FvpSettings fvp;
    ParameterValues dem;
};

Inputs inputs(double rho, const std::string& couplingYaml = "{}",
              const std::string& massModel = "particles") {
    registerAllModels();
    return Inputs{
        CouplingSettings::fromValues(CouplingSettings::schema().read(
            Dictionary::fromString(couplingYaml, "constant/couplingProperties.yaml"))),
        FvpSettings::fromValues(
            FvpSettings::propertiesSchema().read(Dictionary::fromString(
                "fluid: { density: 1000, viscosity: 1.0e-3 }\n", "constant/fvpProperties.yaml")),
            FvpSettings::schemesSchema().read(Dictionary::fromString("{}", "fvpSchemes.yaml")),
            FvpSettings::solutionSchema().read(Dictionary::fromString("{}", "fvpSolution.yaml"))),
        dem::DemSystem::schema().read(
            Dictionary::fromString(demYaml(rho, massModel), "constant/demProperties.yaml")),
    };
}

constexpr double maxDeltaT = 2.0e-4;

std::unique_ptr<CoupledSystem> makeSystem(const StateReader& state, double rho,
                                          const std::string& couplingYaml = "{}") {
    Inputs in = inputs(rho, couplingYaml);
    auto s = std::make_unique<CoupledSystem>(in.coupling, in.fvp, readFluidState(state), in.dem,
                                             dem::readBodies(state), maxDeltaT);
    s->readState(state, maxDeltaT);
    return s;
}

double run(CoupledSystem& s, double t, long first, long steps) {
    for (long k = 0; k < steps; ++k) {
        const double dt = s.maxDeltaT(t);
        s.advance(t, dt, first + k);
        t += dt;
    }
    return t;
}

template <class T> bool same(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSame(const CoupledSystem& a, const CoupledSystem& b, const std::string& what) {
    const ParticleSet& pa = a.fluid().particles();
    const ParticleSet& pb = b.fluid().particles();
    EXPECT_TRUE(same(pa.get<Vector>(field::position), pb.get<Vector>(field::position))) << what;
    EXPECT_TRUE(same(pa.get<Vector>(field::velocity), pb.get<Vector>(field::velocity))) << what;
    EXPECT_TRUE(same(pa.get<double>(field::pressure), pb.get<double>(field::pressure))) << what;
    const ParticleSet& ba = a.dem().bodies();
    const ParticleSet& bb = b.dem().bodies();
    for (const char* f : {"position", "velocity"})
        EXPECT_TRUE(same(ba.get<Vector>(f), bb.get<Vector>(f))) << what << ": body " << f;
    for (const char* f : {"angle", "angularVelocity"})
        EXPECT_TRUE(same(ba.get<double>(f), bb.get<double>(f))) << what << ": body " << f;
}

TEST(BodyParticles, MakesTheBodyAndRemovesTheFluidItDisplaces) {
    const Scene scene = makeScene(sceneYaml(1000.0, 0.025));
    ASSERT_EQ(scene.bodies.size(), 1u);
    const Vector c = scene.bodies[0].position;
    std::size_t solids = 0;
    for (const auto& p : scene.particles)
        if (p.type == static_cast<std::int32_t>(ParticleType::Solid)) {
            ++solids;
            EXPECT_EQ(p.bodyId, 0);
        }
    EXPECT_EQ(solids, 69u);
    for (const auto& p : scene.particles) {
        if (p.type != static_cast<std::int32_t>(ParticleType::Fluid))
            continue;
        EXPECT_GE((p.position - c).norm(), 0.01) << "fluid inside the body";
        for (const auto& s : scene.particles) {
            if (s.type == static_cast<std::int32_t>(ParticleType::Solid)) {
                EXPECT_GE((p.position - s.position).norm(), 0.75 * dl - 1e-12);
            }
        }
    }
    EXPECT_EQ(firstParticleOverlap(scene.particles, 0.5 * dl).first, -1);
}

TEST(BodyParticles, WithoutBodiesOrTwiceIsAnError) {
    EXPECT_THROW(makeScene("generators:\n  water: { type: fluidBlock, fluidBlock: { min: [0, 0], "
                           "max: [0.02, 0.02] } }\n  solid: { type: bodyParticles }\n"),
                 InputError);
    EXPECT_THROW(makeScene(sceneYaml(1000.0, 0.025) + "  again: { type: bodyParticles }\n"),
                 InputError);
}

TEST(CoupledSystem, BodyStaysRigidOnItsOffsets) {
    auto s = makeSystem(initialState(), 2700.0);
    const auto q0 = s->fluid().particles().get<Vector>(couplingField::bodyOffset);
    const double t10 = run(*s, 0.0, 1, 10);
    const double early = s->rigidityError();
    run(*s, t10, 11, 190); // 200 steps: rounding only, no drift
    EXPECT_LT(s->rigidityError(), 1e-16);
    EXPECT_LE(s->rigidityError(), std::max(early, 1e-17) * 4.0);
    // The offsets are never touched, and the particles are exactly where the body puts them.
    EXPECT_TRUE(same(q0, s->fluid().particles().get<Vector>(couplingField::bodyOffset)));
    const auto& x = s->fluid().particles().get<Vector>(field::position);
    const auto& bf = s->dem().fields();
    for (const Label i : s->particlesOf(0))
        EXPECT_EQ(x[static_cast<std::size_t>(i)],
                  Vector(bf.position[0] + rotate(bf.angle[0], q0[static_cast<std::size_t>(i)])));
    // The heavy body has started to sink.
    EXPECT_LT(bf.velocity[0].y(), 0.0);
}

using test::ThreadCount;

TEST(CoupledSystem, OneAndTwoThreadsAreBitwiseIdentical) {
    const StateReader initial = initialState(0.03);
    std::unique_ptr<CoupledSystem> a, b;
    {
        const ThreadCount tc(1);
        a = makeSystem(initial, 2700.0);
        run(*a, 0.0, 1, 8);
    }
    {
        const ThreadCount tc(2);
        b = makeSystem(initial, 2700.0);
        run(*b, 0.0, 1, 8);
    }
    expectSame(*a, *b, "1 vs 2 threads");
}

TEST(CoupledSystem, RestartContinuesBitwiseIdentically) {
    const StateReader initial = initialState(0.03);
    auto straight = makeSystem(initial, 2700.0);
    const double t = run(*straight, 0.0, 1, 10);
    auto first = makeSystem(initial, 2700.0);
    const double tHalf = run(*first, 0.0, 1, 5);
    const StateReader saved = roundTrip([&](StateWriter& w) { first->writeState(w); }, "restart");
    auto second = makeSystem(saved, 2700.0);
    const double t2 = run(*second, tHalf, 6, 5);
    EXPECT_EQ(t, t2);
    expectSame(*straight, *second, "restart vs straight");
}

TEST(CoupledSystem, CollisionsOffRunsNoDem) {
    auto s = makeSystem(initialState(), 2700.0, "collisions: off\n");
    const Vector c0 = s->dem().fields().position[0];
    run(*s, 0.0, 1, 5);
    EXPECT_EQ(s->dem().lastStep().subSteps, 0);
    EXPECT_NE(s->dem().fields().position[0], c0);
    EXPECT_LT(s->rigidityError(), 1e-16);
}

/// The scene of initialState() with the body moved down rigidly until its lowest particle is
/// `below` under the floor's first wall row, moving down at 0.5 m/s; the fluid it then
/// overlaps is removed. Returns the state and the row's height.
std::pair<StateReader, double> bodyThroughTheFloor(double below) {
    Scene scene = makeScene(sceneYaml(1000.0, 0.025));
    const auto solid = static_cast<std::int32_t>(ParticleType::Solid);
    const auto wall = static_cast<std::int32_t>(ParticleType::Wall);
    double row = -1.0, lowest = 1.0;
    for (const auto& p : scene.particles) {
        if (p.type == wall && p.position.y() < 0.0 && std::abs(p.position.x() - 0.03) < 0.02)
            row = std::max(row, p.position.y());
        if (p.type == solid)
            lowest = std::min(lowest, p.position.y());
    }
    const Vector shift(0.0, row - below - lowest);
    const Vector down(0.0, -0.5);
    scene.bodies[0].position += shift;
    scene.bodies[0].velocity = down;
    for (auto& p : scene.particles)
        if (p.type == solid) {
            p.position += shift;
            p.velocity = down;
        }
    std::erase_if(scene.particles, [&](const ParticleSpec& f) {
        if (f.type != static_cast<std::int32_t>(ParticleType::Fluid))
            return false;
        for (const auto& p : scene.particles)
            if (p.type == solid && (p.position - f.position).norm() < 0.75 * dl)
                return true;
        return false;
    });
    return {roundTrip(
                [&](StateWriter& w) {
                    writeInitialParticles(scene, w);
                    dem::writeInitialBodies(scene.bodies, w);
                },
                "through"),
            row};
}

double lowestSolid(const CoupledSystem& s) {
    const auto& x = s.fluid().particles().get<Vector>(field::position);
    double lowest = 1.0;
    for (const Label i : s.particlesOf(0))
        lowest = std::min(lowest, x[static_cast<std::size_t>(i)].y());
    return lowest;
}

TEST(CoupledSystem, WithoutDemTheWallGuardPutsABodyBackInFrontOfTheWallRow) {
    // The lowest particle 0.3 dl behind the floor's row, falling: the guard moves the body up
    // until that particle is dl/2 in front of the row and stops its fall; without the guard
    // (and without DEM) nothing brings it back.
    const auto [state, row] = bodyThroughTheFloor(0.3 * dl);
    auto guarded = makeSystem(state, 2700.0, "collisions: off\n");
    run(*guarded, 0.0, 1, 1);
    EXPECT_NEAR(lowestSolid(*guarded) - row, 0.5 * dl, 1e-12);
    EXPECT_GE(guarded->dem().fields().velocity[0].y(), 0.0);
    EXPECT_EQ(guarded->bodyWallGuards(), 1);
    EXPECT_LT(guarded->rigidityError(), 1e-16);

    auto unguarded = makeSystem(state, 2700.0, "collisions: off\nwallGuard: false\n");
    run(*unguarded, 0.0, 1, 1);
    EXPECT_LT(lowestSolid(*unguarded), row);
    EXPECT_EQ(unguarded->bodyWallGuards(), 0);
}

TEST(CoupledSystem, TheBodyWallGuardLeavesABodyInFrontOfTheWallsAlone) {
    // Lowest particle 0.4 dl in front of the row (resting as the pressure holds it without DEM):
    // the guarded and the unguarded runs are bitwise the same.
    const auto [state, row] = bodyThroughTheFloor(-0.4 * dl);
    auto guarded = makeSystem(state, 2700.0, "collisions: off\n");
    auto unguarded = makeSystem(state, 2700.0, "collisions: off\nwallGuard: false\n");
    run(*guarded, 0.0, 1, 3);
    run(*unguarded, 0.0, 1, 3);
    EXPECT_GT(lowestSolid(*guarded), row);
    EXPECT_EQ(guarded->bodyWallGuardsTotal(), 0);
    expectSame(*guarded, *unguarded, "guard on vs off");
}

TEST(CoupledSystem, ADemMassThatIsNotTheParticlesMassIsRefused) {
    const StateReader state = initialState();
    Inputs in = inputs(2700.0, "{}", "disc");
    try {
        CoupledSystem s(in.coupling, in.fvp, readFluidState(state), in.dem, dem::readBodies(state),
                        maxDeltaT);
        ADD_FAILURE() << "no error for a disc mass";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("is not the mass"), std::string::npos) << m;
        EXPECT_NE(m.find("massModel: particles"), std::string::npos) << m;
    }
}

TEST(CoupledSystem, APlateThatMovesDifferentlyInTheDemIsRefused) {
    const Scene scene = makeScene(R"(generators:
  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.04, 0.05] } }
  tank: { type: tank, tank: { min: [0, 0], max: [0.06, 0.07], walls: [floor, left, right] } }
  plate: { type: plate, plate: { x: 0.04, bottom: 0, top: 0.06, side: right } }
  cylinder: { type: disc, disc: { centre: [0.02, 0.025], diameter: 0.02 } }
  solid: { type: bodyParticles }
)");
    const StateReader state = roundTrip(
        [&](StateWriter& w) {
            writeInitialParticles(scene, w);
            dem::writeInitialBodies(scene.bodies, w);
        },
        "plate");
    auto attempt = [&](const std::string& demPlate) {
        Inputs in = inputs(2700.0);
        in.fvp = FvpSettings::fromValues(
            FvpSettings::propertiesSchema().read(Dictionary::fromString(
                "motion:\n  plate: { type: translate, translate: { velocity: [0, 2] } }\n",
                "constant/fvpProperties.yaml")),
            FvpSettings::schemesSchema().read(Dictionary::fromString("{}", "fvpSchemes.yaml")),
            FvpSettings::solutionSchema().read(Dictionary::fromString("{}", "fvpSolution.yaml")));
        in.dem = dem::DemSystem::schema().read(Dictionary::fromString(
            demYaml(2700.0) + "  plate: " + demPlate + "\n", "constant/demProperties.yaml"));
        CoupledSystem s(in.coupling, in.fvp, readFluidState(state), in.dem, dem::readBodies(state),
                        maxDeltaT);
    };
    EXPECT_NO_THROW(attempt("{ type: translate, start: [0.04, 0], end: [0.04, 0.06], translate: "
                            "{ velocity: [0, 2] } }"));
    try {
        attempt("{ type: fixed, start: [0.04, 0], end: [0.04, 0.06] }");
        ADD_FAILURE() << "no error for a DEM plate that does not move";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("move differently"), std::string::npos) << m;
        EXPECT_NE(m.find("walls.plate"), std::string::npos) << m;
    }
}

TEST(CoupledSystem, ABodyWithoutParticlesIsRefused) {
    Scene scene = makeScene(sceneYaml(1000.0, 0.025));
    BodySpec extra = scene.bodies[0];
    extra.position = Vector(0.03, 0.06);
    scene.bodies.push_back(extra); // no particles for body 1
    const StateReader state = roundTrip(
        [&](StateWriter& w) {
            writeInitialParticles(scene, w);
            dem::writeInitialBodies(scene.bodies, w);
        },
        "orphan");
    Inputs in = inputs(2700.0);
    try {
        CoupledSystem s(in.coupling, in.fvp, readFluidState(state), in.dem, dem::readBodies(state),
                        maxDeltaT);
        ADD_FAILURE() << "no error for a body without particles";
    } catch (const IoError& e) {
        EXPECT_NE(e.paragraph().find("has no solid particles"), std::string::npos) << e.paragraph();
    }
}

} // namespace
} // namespace fvp::coupling
