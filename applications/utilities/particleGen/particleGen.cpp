// particleGen: builds the initial state of a case from system/particleGenDict.yaml — bodies
// (cylinder stacks, packings) and particles (fluid blocks, tanks, plates) from the registered
// generators (fvpInfo particleGenerator) — checks the geometry (no overlapping bodies, no two
// particles closer than dl/2, nothing outside the domain) and writes <startTime>/state.fvp
// (bodies: libdem/preprocessing/InitialBodies.hpp; particles:
// libfvp/preprocessing/InitialParticles.hpp). Nothing is written when a check fails.
//
// YAML (system/particleGenDict.yaml):
//     startTime: -1                        # s, time of the initial state (its directory name)
//     spacing: 0.001                       # m, particle spacing dl (needed to make particles)
//     lattice: square                      # square | triangular (fluid blocks, tanks, plates; 2D;
//     latticeOrigin: [0, 0]                #   nodes of area dl^2 anchored at the origin)
//     domain: { min: [-0.003, -0.003], max: [0.263, 0.263] }   # holds every body and particle
//     generators:                          # run in this order
//       stack: { type: cylinderLayers, cylinderLayers: { layers: 6 } }
//       water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0.12] } }
//       tank:  { type: tank, tank: { min: [0, 0], max: [0.26, 0.26] } }
//     perturbation: { amplitude: 0, seed: 0 }   # random displacement of every body (ensembles)
//
// A particle is inside the domain when its centre is; bodies must lie inside completely.
//
//   particleGen [--case DIR] [--seed N] [--amplitude A] [--overwrite]
#include "AppMain.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libdem/preprocessing/InitialBodies.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace {

namespace fs = std::filesystem;

fvp::ParameterSchema schema() {
    fvp::ParameterSchema s("system/particleGenDict.yaml");
    s.real("startTime").unit("s").defaultValue(0.0).doc("time of the initial state");
    s.real("spacing").unit("m").positive().doc(
        "particle spacing dl (required when a generator makes particles)");
    s.word("lattice")
        .options({"square", "triangular"})
        .defaultValue("square")
        .doc("lattice of the fluid and wall particles: square (cell-centred, METHOD §5.3) or "
             "triangular (equilateral, the same area dl^2 per node: fluidBlock, tank and plate; "
             "give the solver's kernel lattice: triangular, docs/validation/hydrostatic.md)");
    s.vector("latticeOrigin")
        .unit("m")
        .defaultValue(fvp::Vector(0.0, 0.0))
        .doc("triangular lattice: rows at y0 + (j + 1/2) h, nodes at x0 + (i + 1/4 + (j mod 2)/2) "
             "a; put y0 on the tank's floor line");
    auto domain = std::make_shared<fvp::ParameterSchema>("domain");
    domain->vector("min").unit("m").required().doc("lower corner; everything must lie inside");
    domain->vector("max").unit("m").required().doc("upper corner");
    s.dict("domain", domain).doc("box that contains the whole scene");
    s.modelMap("generators", "particleGenerator").doc("geometry, built in the order given");
    auto perturb = std::make_shared<fvp::ParameterSchema>("perturbation");
    perturb->real("amplitude")
        .unit("m")
        .defaultValue(0.0)
        .nonNegative()
        .doc("largest random displacement of each body (ensemble members)");
    perturb->integer("seed").defaultValue(0).nonNegative().doc("seed of the displacements");
    s.dict("perturbation", perturb).doc("random displacement of every body");
    return s;
}

/// Displace every body by a random vector of length <= amplitude (uniform in the disc),
/// reproducibly from the seed.
void perturb(fvp::Scene& scene, double amplitude, long seed) {
    if (amplitude <= 0)
        return;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull + 1);
    auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<fvp::Vector> shift;
    for (auto& b : scene.bodies) {
        const double r = amplitude * std::sqrt(uniform());
        const double a = 2 * M_PI * uniform();
        shift.emplace_back(r * std::cos(a), r * std::sin(a));
        b.position += shift.back();
    }
    // A body's solid particles (bodyParticles) move with it.
    for (auto& q : scene.particles)
        if (q.bodyId >= 0 && static_cast<std::size_t>(q.bodyId) < shift.size())
            q.position += shift[static_cast<std::size_t>(q.bodyId)];
}

/// "7200 fluid, 782 wall, 1576 dummy" (types that occur, in code order).
std::string typeCounts(const fvp::Scene& scene) {
    std::array<std::size_t, fvp::numParticleTypes> n{};
    std::size_t other = 0;
    for (const auto& q : scene.particles)
        if (q.type >= 0 && q.type < fvp::numParticleTypes)
            ++n[static_cast<std::size_t>(q.type)];
        else
            ++other;
    std::string s;
    for (int t = 0; t < fvp::numParticleTypes; ++t)
        if (n[static_cast<std::size_t>(t)] > 0)
            s += fmt::format("{}{} {}", s.empty() ? "" : ", ", n[static_cast<std::size_t>(t)],
                             fvp::toString(static_cast<fvp::ParticleType>(t)));
    if (other > 0)
        s += fmt::format("{}{} of unknown type", s.empty() ? "" : ", ", other);
    return s.empty() ? "none" : s;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Build the initial state of a case from system/particleGenDict.yaml",
                 "particleGen"};
    std::string caseDir = ".";
    long seed = -1;
    double amplitude = -1;
    bool overwrite = false;
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    app.add_option("--seed", seed, "perturbation seed (overrides perturbation.seed)");
    app.add_option("--amplitude", amplitude,
                   "perturbation amplitude in m (overrides perturbation.amplitude)");
    app.add_flag("--overwrite", overwrite, "replace a case that already has results");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }

    return fvp::guardedMain("particleGen", [&] {
        if (!fs::is_directory(caseDir))
            throw fvp::InputError(fmt::format("case directory '{}' does not exist", caseDir),
                                  fvp::InputLocation{"command line", "--case", -1, -1},
                                  "give an existing case directory with --case");
        fvp::Case c(caseDir);
        const fvp::ParameterValues p =
            schema().read(c.dictionary("system/particleGenDict.yaml", "geometry of the case"));
        std::cout << "system/particleGenDict.yaml (effective values):\n";
        p.print(std::cout);

        fvp::Scene scene;
        scene.time = p.real("startTime");
        scene.domain = fvp::Box{p.dict("domain").vector("min"), p.dict("domain").vector("max")};
        scene.spacing = p.has("spacing") ? p.real("spacing") : 0.0;
        scene.lattice = p.word("lattice") == "triangular" ? fvp::SceneLattice::Triangular
                                                          : fvp::SceneLattice::Square;
        scene.latticeOrigin = p.vector("latticeOrigin");
        // Every particle remembers the generator that made it (a generator may also delete
        // particles of earlier ones, e.g. bodyParticles the displaced fluid).
        std::int32_t index = 0;
        for (const auto& choice : p.models("generators")) {
            const fvp::SceneGenerator::Context ctx{scene};
            auto g = fvp::SceneGenerator::Factory::instance().create(choice, ctx);
            const std::size_t before = scene.bodies.size(), beforeP = scene.particles.size();
            g->generate(scene);
            std::size_t made = 0;
            for (auto& q : scene.particles)
                if (q.origin < 0) {
                    q.origin = index;
                    ++made;
                }
            const std::size_t removed = beforeP + made - scene.particles.size();
            std::cout << fmt::format("generator {:<16} {:<16} {:>7} bodies {:>9} particles{}\n",
                                     choice.instanceName, choice.type, scene.bodies.size() - before,
                                     made, removed ? fmt::format(" ({} removed)", removed) : "");
            ++index;
        }
        // Geometry checks before anything is written.
        const auto& gens = p.models("generators");
        auto generatorOf = [&](std::size_t particle) { // index into gens
            return static_cast<std::size_t>(scene.particles[particle].origin);
        };
        auto describe = [&](std::size_t i) {
            const auto& q = scene.particles[i];
            const auto& g = gens[generatorOf(i)];
            const bool known = q.type >= 0 && q.type < fvp::numParticleTypes;
            return fmt::format("particle {} ({} of generator '{}' ({})) at ({:.6g}, {:.6g}) m", i,
                               known ? fvp::toString(static_cast<fvp::ParticleType>(q.type))
                                     : "unknown type",
                               g.instanceName, g.type, q.position.x(), q.position.y());
        };
        if (!scene.particles.empty()) {
            if (!(scene.spacing > 0))
                throw fvp::InputError(
                    "the generators made particles, but the particle spacing is not set",
                    fvp::InputLocation{"system/particleGenDict.yaml", "spacing", -1, -1},
                    "add 'spacing: <dl in m>' at the top level, e.g. spacing: 0.001");
            const double tol = 1e-9 * scene.spacing;
            for (std::size_t i = 0; i < scene.particles.size(); ++i) {
                const fvp::Vector& x = scene.particles[i].position;
                if (scene.domain.contains(x, tol))
                    continue;
                bool below = false;
                for (int d = 0; d < fvp::dim; ++d)
                    below = below || x[d] < scene.domain.min[d] - tol;
                throw p.dict("domain").error(
                    below ? "min" : "max",
                    fmt::format("{} is not inside the domain ({:.6g}, {:.6g}) to ({:.6g}, "
                                "{:.6g}) m",
                                describe(i), scene.domain.min.x(), scene.domain.min.y(),
                                scene.domain.max.x(), scene.domain.max.y()),
                    "enlarge the domain to hold every layer of boundary particles (their centres "
                    "lie up to (layers - 1/2) dl outside the walls) or move the generator's "
                    "geometry");
            }
            const double minDistance = 0.5 * scene.spacing;
            if (auto [i, j] = fvp::firstParticleOverlap(scene.particles, minDistance); i >= 0) {
                const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
                const double d = (scene.particles[a].position - scene.particles[b].position).norm();
                throw fvp::InputError(
                    fmt::format("{} and {} are {:.3g} m apart, closer than half the spacing "
                                "({:.3g} m)",
                                describe(a), describe(b), d, minDistance),
                    gens[generatorOf(b)].dict.location(),
                    "separate the generators' geometry: on the cell-centred lattice a fluid box "
                    "ends on the wall line (tank min/max, plate x), the walls' layers lie outside "
                    "it");
            }
        }
        for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
            const auto& b = scene.bodies[i];
            if (!scene.domain.contains(b.position, -0.5 * b.diameter + 1e-9 * b.diameter))
                throw p.dict("domain").error(
                    "min",
                    fmt::format("body {} of generator '{}' at ({:.6g}, {:.6g}) m with "
                                "diameter {:.6g} m is not inside the domain",
                                i, b.source, b.position.x(), b.position.y(), b.diameter),
                    "move the generator's geometry inside the domain or enlarge the domain");
        }
        // The block of the generator that made a body (bodies record its instance name).
        auto generatorLocation = [&](const std::string& source) {
            for (const auto& g : gens)
                if (g.instanceName == source)
                    return g.dict.location();
            return fvp::InputLocation{"system/particleGenDict.yaml", "generators", -1, -1};
        };
        if (auto [i, j] = fvp::firstBodyOverlap(scene.bodies); i >= 0) {
            const auto& a = scene.bodies[static_cast<std::size_t>(i)];
            const auto& b = scene.bodies[static_cast<std::size_t>(j)];
            const double overlap =
                0.5 * (a.diameter + b.diameter) - (a.position - b.position).norm();
            throw fvp::InputError(
                fmt::format("bodies {} ('{}') and {} ('{}') overlap by {:.3g} m", i, a.source, j,
                            b.source, overlap),
                generatorLocation(b.source),
                "separate the generators' geometry, add clearance, or reduce the perturbation");
        }
        const auto& pert = p.dict("perturbation");
        const double a = amplitude >= 0 ? amplitude : pert.real("amplitude");
        const long s = seed >= 0 ? seed : pert.integer("seed");
        perturb(scene, a, s);
        if (a > 0)
            std::cout << fmt::format("perturbation: every body moved by at most {} m (seed {})\n",
                                     a, s);

        // The perturbation is deliberate: touching bodies may then overlap by up to twice its
        // amplitude, and bodies against a wall may cross it by the amplitude (the settling phase
        // relaxes both). Anything more is an error.
        if (a > 0) {
            double dmin = fvp::great;
            for (const auto& b : scene.bodies)
                dmin = std::min(dmin, b.diameter);
            if (auto [i2, j2] = fvp::firstBodyOverlap(scene.bodies, 2.0 * a / dmin + 1e-9); i2 >= 0)
                throw pert.error(
                    "amplitude",
                    fmt::format("the perturbation makes bodies {} and {} overlap", i2, j2),
                    "reduce the perturbation amplitude");
        }
        if (scene.bodies.empty() && scene.particles.empty())
            throw fvp::InputError(
                "the scene is empty: the generators made no bodies and no "
                "particles",
                fvp::InputLocation{"system/particleGenDict.yaml", "generators", -1, -1},
                "add a generator (fvpInfo particleGenerator lists them)");

        // Refuse to overwrite results silently: a stale later time would be restarted from.
        const std::string name = fvp::timeName(scene.time);
        for (const auto& t : fvp::listTimeDirectories(c.dir()))
            if (t.value > scene.time && !overwrite)
                throw fvp::InputError(
                    fmt::format("the case already has results (time directory {})", t.name),
                    fvp::InputLocation{c.dir().string(), {}, -1, -1},
                    "clean the case first (./Allclean) or pass --overwrite to keep them");

        fvp::writeTimeDirectoryAtomically(c.dir(), name, [&](const fs::path& dir) {
            fvp::StateWriter w;
            w.put("time.value", scene.time);
            w.put("time.index", std::int64_t{0});
            if (!scene.bodies.empty())
                fvp::dem::writeInitialBodies(scene.bodies, w);
            if (!scene.particles.empty())
                fvp::writeInitialParticles(scene, w);
            w.write(dir / "state.fvp");
        });
        std::cout << fmt::format("\nwrote {}/state.fvp: {} bodies, {} particles at t = {} s\n",
                                 name, scene.bodies.size(), scene.particles.size(), scene.time);
        if (!scene.particles.empty()) {
            std::cout << fmt::format("particles: {} (spacing {} m)\n", typeCounts(scene),
                                     scene.spacing);
            if (!scene.groups.empty()) {
                std::string names;
                for (const auto& g : scene.groups)
                    names += (names.empty() ? "" : ", ") + g;
                std::cout << fmt::format("boundary groups: {}\n", names);
            }
        }
        return 0;
    });
}
