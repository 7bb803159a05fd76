// libFuzzer target for the native state file (libcore/io/StateFile.hpp) and the restart readers
// built on it: the generic accessors, getParticles, Time::readState, the fluid (readFluidState,
// FvpSystem::readState) and the DEM (readBodies, DemSystem::readState).
//
// Input layout: byte 0 is a mode, the rest is the file.
//   mode bit 0 clear: the rest is read as it is (the checksum almost always fails: this covers
//                     the header, size and checksum checks);
//   mode bit 0 set:   the rest is the file without its last 8 bytes, and the correct CRC-64 is
//                     appended, so that mutations reach the entry parser and the readers behind
//                     it (what a state file written by a buggy or foreign writer looks like).
//   mode bit 1 set:   also build the fluid and DEM systems from the state and restore their
//                     history (slower; the readers' consistency checks).
//
// Expected: success or an fvp::Error (see FuzzSupport.hpp). Seeds: makeStateSeeds.
#include "FuzzSupport.hpp"

#include "libcore/config/Parameters.hpp"
#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/time/Time.hpp"
#include "libcoupling/registerAllModels.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libdem/solver/DemSystem.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/FvpSystem.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// Valid settings of a fluid and a DEM case (the tutorials' dictionaries), read once.
struct Settings {
    fvp::ParameterValues control;
    std::optional<fvp::FvpSettings> fvp;
    fvp::ParameterValues dem;

    Settings() {
        const fs::path tutorials = fs::path(OPENFVP_SOURCE_DIR) / "tutorials";
        control = fvp::Time::schema().read(fvp::Dictionary::fromString(
            "solver: fvpFlow\nendTime: 1\ndeltaT: 1.0e-4\nwriteControl: adjustableRunTime\n"
            "writeInterval: 0.1\n",
            "controlDict"));
        fvp = fvp::FvpSettings::read(fvp::Case(tutorials / "fvp/hydrostaticTank"));
        const fvp::Case demCase(tutorials / "dem/cylinderCollapse");
        dem = fvp::dem::DemSystem::schema().read(demCase.dictionary("constant/demProperties.yaml"));
    }
};

void readEveryEntry(const fvp::StateReader& state) {
    for (const std::string& key : state.keys()) {
        (void)state.count(key);
        switch (state.kind(key)) {
        case fvp::StateKind::Real:
            (void)state.getReal(key);
            break;
        case fvp::StateKind::Int:
            (void)state.getInt(key);
            break;
        case fvp::StateKind::String:
            (void)state.getString(key);
            break;
        case fvp::StateKind::Reals:
            (void)state.getReals(key);
            break;
        case fvp::StateKind::Ints:
            (void)state.getInts(key);
            break;
        case fvp::StateKind::Int32s:
            (void)state.getInt32s(key);
            break;
        case fvp::StateKind::Bytes:
            (void)state.getBytes(key);
            break;
        }
    }
}

void readParticleSets(const fvp::StateReader& state) {
    constexpr std::string_view countSuffix = "@count";
    for (const std::string& key : state.keys()) {
        if (!key.ends_with(countSuffix))
            continue;
        const std::string prefix = key.substr(0, key.size() - countSuffix.size());
        fvp::fuzz::expectCleanError([&] {
            fvp::ParticleSet empty;
            state.getParticles(prefix, empty);
        });
        fvp::fuzz::expectCleanError([&] {
            // A set with registered restart fields, as a solver has before it reads.
            fvp::ParticleSet registered;
            registered.add<fvp::Vector>("position", "m", {true, true}, "", fvp::Vector::Zero());
            registered.add<std::int32_t>("type", "-", {true, true});
            state.getParticles(prefix, registered);
        });
    }
}

void readRestart(const fvp::StateReader& state, const Settings& settings, bool buildSystems) {
    fvp::fuzz::expectCleanError([&] {
        fvp::Time time(settings.control);
        time.readState(state);
    });
    fvp::fuzz::expectCleanError([&] {
        fvp::FluidState fluid = fvp::readFluidState(state);
        if (!buildSystems)
            return;
        fvp::FvpSystem system(*settings.fvp, std::move(fluid), 1.0e-3);
        system.readState(state, 1.0e-4);
    });
    fvp::fuzz::expectCleanError([&] {
        fvp::ParticleSet bodies = fvp::dem::readBodies(state);
        if (!buildSystems)
            return;
        fvp::dem::DemSystem system(settings.dem, std::move(bodies));
        system.readState(state);
    });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool registered = (fvp::registerAllModels(), true);
    (void)registered;
    static const Settings settings;
    if (size == 0)
        return 0;
    const std::uint8_t mode = data[0];
    std::vector<std::byte> bytes(size - 1);
    if (size > 1)
        std::memcpy(bytes.data(), data + 1, size - 1);
    if (mode & 1u) {
        const std::uint64_t crc = fvp::crc64(bytes);
        const auto* p = reinterpret_cast<const std::byte*>(&crc);
        bytes.insert(bytes.end(), p, p + sizeof crc);
    }

    std::optional<fvp::StateReader> state;
    fvp::fuzz::expectCleanError(
        [&] { state.emplace(fvp::StateReader::parse(std::move(bytes), "fuzz/state.fvp")); });
    if (!state)
        return 0;
    fvp::fuzz::expectCleanError([&] { readEveryEntry(*state); });
    readParticleSets(*state);
    readRestart(*state, settings, (mode & 2u) != 0);
    return 0;
}
