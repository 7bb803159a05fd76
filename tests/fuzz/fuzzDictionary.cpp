// libFuzzer target for the dictionary layer: the input is one case dictionary, read by the
// solvers' own readers from a scratch case directory (yaml-cpp parse, duplicate-key check,
// includes, the parameter schemas with their model selections, and the settings built from them).
//
// Input layout: byte 0 chooses the file (modulo the number of targets below), the rest is the
// file's text. The other files of the scratch case are valid (hydrostaticTank's
// fvpProperties.yaml) or absent, so that each target reads the fuzzed file and nothing else
// fails first. system/common.yaml is a small valid mapping that inputs may `include:`.
//
// Expected: success or an fvp::Error (see FuzzSupport.hpp). The seed corpus is the tutorials'
// dictionaries (tests/fuzz/makeSeeds.sh).
#include "FuzzSupport.hpp"

#include "libcore/config/Parameters.hpp"
#include "libcore/driver/Case.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/time/Time.hpp"
#include "libcoupling/registerAllModels.hpp"
#include "libcoupling/solver/CouplingSettings.hpp"
#include "libdem/bodies/Bodies.hpp"
#include "libdem/solver/DemSystem.hpp"
#include "libfvp/solver/FvpSettings.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Target {
    const char* file;
    std::function<void(const fvp::Case&)> read;
};

void readControlDict(const fvp::Case& c) {
    const fvp::ParameterValues control =
        fvp::Time::schema().read(c.dictionary("system/controlDict.yaml"));
    fvp::Time time(control);
    const fvp::FunctionObjectContext context{c, "0", time.value()};
    (void)fvp::createFunctionObjects(control.models("functions"), context);
}

void readDemProperties(const fvp::Case& c) {
    const fvp::ParameterValues props =
        fvp::dem::DemSystem::schema().read(c.dictionary("constant/demProperties.yaml"));
    fvp::ParticleSet bodies;
    fvp::dem::BodyFields::add(bodies);
    fvp::dem::DemSystem system(props, std::move(bodies));
}

const std::vector<Target>& targets() {
    static const std::vector<Target> list{
        {"system/controlDict.yaml", readControlDict},
        {"constant/fvpProperties.yaml", [](const fvp::Case& c) { fvp::FvpSettings::read(c); }},
        {"system/fvpSchemes.yaml", [](const fvp::Case& c) { fvp::FvpSettings::read(c); }},
        {"system/fvpSolution.yaml", [](const fvp::Case& c) { fvp::FvpSettings::read(c); }},
        {"constant/demProperties.yaml", readDemProperties},
        {"constant/couplingProperties.yaml",
         [](const fvp::Case& c) { fvp::coupling::CouplingSettings::read(c); }},
    };
    return list;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        fvp::fuzz::finding("cannot read a fixture", file.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& file, const char* data, std::size_t size) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(data, static_cast<std::streamsize>(size));
    if (!out)
        fvp::fuzz::finding("cannot write the scratch case", file.string());
}

/// The scratch case: valid fixtures, and the file that the current input replaces.
class FuzzCase {
public:
    FuzzCase() : scratch_("dictionary"), case_(scratch_.path()) {
        fs::create_directories(scratch_.path() / "system");
        fs::create_directories(scratch_.path() / "constant");
        fvpProperties_ = readText(fs::path(OPENFVP_SOURCE_DIR) /
                                  "tutorials/fvp/hydrostaticTank/constant/fvpProperties.yaml");
        const std::string common = "deltaT: 1.0e-4\nendTime: 1\n";
        writeText(case_.path("system/common.yaml"), common.data(), common.size());
        restore();
    }

    void run(const std::uint8_t* data, std::size_t size) {
        if (size == 0)
            return;
        const Target& t = targets()[data[0] % targets().size()];
        writeText(case_.path(t.file), reinterpret_cast<const char*>(data + 1), size - 1);
        fvp::fuzz::expectCleanError([&] { t.read(case_); });
        std::error_code ec;
        fs::remove(case_.path(t.file), ec);
        restore();
    }

private:
    void restore() {
        writeText(case_.path("constant/fvpProperties.yaml"), fvpProperties_.data(),
                  fvpProperties_.size());
    }

    fvp::fuzz::ScratchDir scratch_;
    fvp::Case case_;
    std::string fvpProperties_;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool registered = (fvp::registerAllModels(), true);
    (void)registered;
    static FuzzCase fuzzCase;
    fuzzCase.run(data, size);
    return 0;
}
