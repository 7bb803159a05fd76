// makeStateSeeds: writes the seed corpus of fuzzStateReader — small but real state files, written
// by the same code as particleGen (initial particles and bodies) and the solvers (a fluid and a
// DEM restart state with controller entries and contact history).
//
//   makeStateSeeds <corpus directory>
//
// Each state goes in twice (see fuzzStateReader.cpp for the mode byte): as it is (mode 0), and
// without its checksum with modes 1 and 3, which make the target append the right checksum.
#include "libcore/config/Parameters.hpp"
#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/time/Time.hpp"
#include "libcoupling/registerAllModels.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libdem/preprocessing/InitialBodies.hpp"
#include "libdem/solver/DemSystem.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include <cstdint>
#include <exception>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// A 4 x 3 block of water on a floor of wall particles, and two discs resting on each other.
fvp::Scene smallScene() {
    fvp::Scene scene;
    scene.spacing = 0.01;
    scene.domain = {fvp::Vector(-0.05, -0.05), fvp::Vector(0.15, 0.15)};
    const std::int32_t floor = scene.addGroup("tank.floor");
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 3; ++j) {
            fvp::ParticleSpec p;
            p.position = fvp::Vector(0.005 + 0.01 * i, 0.005 + 0.01 * j);
            p.type = static_cast<std::int32_t>(fvp::ParticleType::Fluid);
            scene.particles.push_back(p);
        }
        fvp::ParticleSpec w;
        w.position = fvp::Vector(0.005 + 0.01 * i, -0.005);
        w.type = static_cast<std::int32_t>(fvp::ParticleType::Wall);
        w.group = floor;
        w.normal = fvp::Vector(0, 1);
        scene.particles.push_back(w);
    }
    for (int k = 0; k < 2; ++k) {
        fvp::BodySpec b;
        b.position = fvp::Vector(0.1, 0.0101 + 0.0199 * k);
        b.diameter = 0.02;
        scene.bodies.push_back(b);
    }
    return scene;
}

std::vector<char> bytesOf(const fvp::StateWriter& w, const fs::path& scratch) {
    w.write(scratch);
    std::ifstream in(scratch, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void addSeeds(const fs::path& dir, const std::string& name, const std::vector<char>& file) {
    auto put = [&](const std::string& suffix, char mode, std::size_t size) {
        std::ofstream out(dir / (name + suffix), std::ios::binary | std::ios::trunc);
        out.put(mode);
        out.write(file.data(), static_cast<std::streamsize>(size));
        if (!out)
            throw std::runtime_error("cannot write " + (dir / (name + suffix)).string());
    };
    put(".raw", 0, file.size());
    put(".fixcrc", 1, file.size() - 8);
    put(".systems", 3, file.size() - 8);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: makeStateSeeds <corpus directory>\n";
        return 2;
    }
    try {
        fvp::registerAllModels();
        const fs::path dir = argv[1];
        fs::create_directories(dir);
        const fs::path scratch = dir / "scratch.fvp";
        const fs::path tutorials = fs::path(OPENFVP_SOURCE_DIR) / "tutorials";
        const fvp::Scene scene = smallScene();

        fvp::StateWriter initial;
        initial.put("time.value", 0.0);
        initial.put("time.index", std::int64_t{0});
        fvp::writeInitialParticles(scene, initial);
        fvp::dem::writeInitialBodies(scene.bodies, initial);
        const std::vector<char> initialBytes = bytesOf(initial, scratch);
        addSeeds(dir, "initial", initialBytes);

        // Restart states as the solvers write them.
        const fvp::StateReader state = fvp::StateReader::parse(
            {reinterpret_cast<const std::byte*>(initialBytes.data()),
             reinterpret_cast<const std::byte*>(initialBytes.data() + initialBytes.size())},
            "initial");
        const fvp::ParameterValues control = fvp::Time::schema().read(fvp::Dictionary::fromString(
            "solver: fvpFlow\nendTime: 1\ndeltaT: 1.0e-4\nwriteControl: adjustableRunTime\n"
            "writeInterval: 0.1\n",
            "controlDict"));
        fvp::Time time(control);
        time.setStart(0.25, 2500);

        fvp::FvpSystem fluid(fvp::FvpSettings::read(fvp::Case(tutorials / "fvp/hydrostaticTank")),
                             fvp::readFluidState(state), 1.0e-3);
        fluid.readState(state, 1.0e-4);
        fvp::StateWriter fluidRestart;
        time.writeState(fluidRestart);
        fluid.writeState(fluidRestart);
        addSeeds(dir, "fluidRestart", bytesOf(fluidRestart, scratch));

        const fvp::Case demCase(tutorials / "dem/cylinderCollapse");
        fvp::dem::DemSystem dem(
            fvp::dem::DemSystem::schema().read(demCase.dictionary("constant/demProperties.yaml")),
            fvp::dem::readBodies(state));
        for (long step = 1; step <= 20; ++step) // gravity presses the discs together: history
            dem.advance(1.0e-6 * static_cast<double>(step - 1), 1.0e-6, step);
        fvp::StateWriter demRestart;
        time.writeState(demRestart);
        dem.writeState(demRestart);
        addSeeds(dir, "demRestart", bytesOf(demRestart, scratch));

        fs::remove(scratch);
    } catch (const std::exception& e) {
        std::cerr << "makeStateSeeds: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
