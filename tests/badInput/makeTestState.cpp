// makeTestState: writes the initial state 0/state.fvp of a case for the test-only solver module
// `testParticles` (tests/testSolver), optionally broken on purpose, for the bad-input tests.
//
//   makeTestState <file> [--particles N] [--corrupt | --truncate [BYTES]]
//
//   --corrupt         flip one byte in the middle of a valid file (checksum mismatch)
//   --truncate BYTES  keep only the first BYTES bytes of a valid file (default 20: shorter than
//                     the fixed header, i.e. what a run killed while writing leaves behind)
#include "libcore/io/StateFile.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

int usage() {
    std::cerr << "usage: makeTestState <file> [--particles N] [--corrupt | --truncate [BYTES]]\n";
    return 2;
}

std::vector<char> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::vector<char>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out)
        throw std::runtime_error("cannot write " + file.string());
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return usage();
    const fs::path file = argv[1];
    int n = 10;
    bool corrupt = false;
    long truncate = -1;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--particles" && i + 1 < argc)
            n = std::atoi(argv[++i]);
        else if (a == "--corrupt")
            corrupt = true;
        else if (a == "--truncate") {
            truncate = 20;
            if (i + 1 < argc && argv[i + 1][0] != '-')
                truncate = std::atol(argv[++i]);
        } else
            return usage();
    }
    try {
        fvp::ParticleSet ps;
        auto& x = ps.add<fvp::Vector>("position", "m", {}, "", fvp::Vector::Zero());
        auto& u = ps.add<fvp::Vector>("velocity", "m/s", {}, "", fvp::Vector::Zero());
        auto& type = ps.add<std::int32_t>("type", "-");
        auto& id = ps.add<std::int64_t>("id", "-");
        ps.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
            // Deterministic, inside the unit box, slow enough for any Courant limit.
            const double s = (i + 0.5) / n;
            x[i] = fvp::Vector::Constant(0.1 + 0.8 * s);
            u[i] = fvp::Vector::Constant(0.01 * (s - 0.5));
            type[i] = i % 3;
            id[i] = i;
        }
        fvp::StateWriter w;
        w.put("time.value", 0.0);
        w.put("time.index", std::int64_t{0});
        w.putParticles("particles", ps);
        if (!file.parent_path().empty())
            fs::create_directories(file.parent_path());
        w.write(file);

        if (corrupt || truncate >= 0) {
            std::vector<char> bytes = readBytes(file);
            if (corrupt)
                bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);
            if (truncate >= 0 && static_cast<std::size_t>(truncate) < bytes.size())
                bytes.resize(static_cast<std::size_t>(truncate));
            writeBytes(file, bytes);
        }
    } catch (const std::exception& e) {
        std::cerr << "makeTestState: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
