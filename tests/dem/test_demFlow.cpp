// demFlow through the driver, run as a process on a small case written here: a pile between
// the left wall and a plate settles from t = -0.02 s, the plate is removed at t = 0 and the pile
// collapses towards the right wall. Checks: negative time names, function-object output, a
// restarted run bitwise identical to an unbroken one (contact history and arrival record
// included), and bitwise identical results with 1 and 2 OpenMP threads.
//
// The initial state is written with StateWriter::putParticles("bodies", ...) in the layout
// documented in libdem/solver/DemSolver.hpp (what particleGen produces).
#include "CaseRunner.hpp"
#include "DemTestSupport.hpp"

#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

namespace fvp::dem::test {
namespace {

namespace fs = std::filesystem;
using fvp::test::application;
using fvp::test::fileBytes;
using fvp::test::ProcessResult;
using fvp::test::runProcess;
using fvp::test::TempCase;

void setEndTime(const TempCase& c, double endTime) {
    std::string s = c.read("system/controlDict.yaml");
    const auto p = s.find("endTime:");
    s.replace(p, s.find('\n', p) - p, fmt::format("endTime: {}", endTime));
    c.write("system/controlDict.yaml", s);
}

void writeCase(const TempCase& c, double endTime, int parallelThreshold = 256) {
    c.write("system/controlDict.yaml",
            fmt::format("solver: demFlow\n"
                        "startFrom: latestTime\n"
                        "endTime: {}\n"
                        "deltaT: 1e-3\n"
                        "writeControl: adjustableRunTime\n"
                        "writeInterval: 0.01\n"
                        "functions:\n"
                        "  com: {{type: centroid, centroid: {{length: 0.05}}}}\n"
                        "  arrival: {{type: wallArrival, wallArrival: {{wall: right}}}}\n"
                        "  overlap: {{type: overlapStats}}\n"
                        "  energy: {{type: kineticEnergy}}\n"
                        "  forces: {{type: bodyForces, writeControl: timeStep, writeInterval: "
                        "10, bodyForces: {{bodies: [0, 5]}}}}\n",
                        endTime));
    c.write("constant/demProperties.yaml",
            "deltaT: 1.0e-5\n"
            "maxSubSteps: 200\n"
            "bodies: {density: [2700]}\n"
            "search: {parallelThreshold: " +
                std::to_string(parallelThreshold) +
                "}\n"
                "walls:\n"
                "  floor: {type: fixed, start: [0, 0], end: [0.04, 0]}\n"
                "  left: {type: fixed, start: [0, 0], end: [0, 0.1]}\n"
                "  right: {type: fixed, start: [0.04, 0], end: [0.04, 0.1]}\n"
                "  plate: {type: removeAt, start: [0.03, 0], end: [0.03, 0.1], removeAt: "
                "{time: 0}}\n");
    // 3 + 2 + 3 + 2 discs, hexagonal rows between the left wall and the plate.
    ParticleSet ps;
    auto& x = ps.add<Vector>("position", "m", {}, "", Vector::Zero());
    auto& d = ps.add<double>("diameter", "m");
    auto& id = ps.add<std::int64_t>("bodyId", "-");
    std::vector<Vector> xs;
    for (int row = 0; row < 4; ++row)
        for (int k = 0; k < (row % 2 ? 2 : 3); ++k)
            xs.emplace_back(0.005 + 0.01 * k + (row % 2 ? 0.005 : 0.0),
                            0.005 + 0.00866 * row + 1e-5 * row);
    ps.resize(static_cast<Label>(xs.size()));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        x[i] = xs[i];
        d[i] = 0.01 - 1e-6 * static_cast<double>(i % 3);
        id[i] = static_cast<std::int64_t>(i);
    }
    StateWriter w;
    w.put("time.value", -0.02);
    w.put("time.index", std::int64_t{0});
    w.putParticles("bodies", ps);
    fs::create_directories(c.dir() / "-0.02");
    w.write(c.dir() / "-0.02" / "state.fvp");
}

ProcessResult run(const TempCase& c, const char* threads = "2") {
    setenv("OMP_NUM_THREADS", threads, 1);
    ProcessResult r = runProcess(application("demFlow"), {}, c.dir(), 120);
    unsetenv("OMP_NUM_THREADS");
    return r;
}

std::vector<std::string> timeNames(const TempCase& c) {
    std::vector<std::string> n;
    for (const auto& t : listTimeDirectories(c.dir()))
        n.push_back(t.name);
    return n;
}

TEST(DemFlow, RunsFromNegativeTimeAndWritesTheFunctionObjects) {
    TempCase c("demFlowRun");
    writeCase(c, 0.04);
    const ProcessResult r = run(c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(timeNames(c),
              (std::vector<std::string>{"-0.02", "-0.01", "0", "0.01", "0.02", "0.03", "0.04"}));
    EXPECT_NE(r.output.find("DEM 200 sub-steps"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("disc-wall"), std::string::npos) << r.output;
    const std::string com = c.read("postProcessing/com/-0.02/centroid.dat");
    EXPECT_NE(com.find("x_aver/L"), std::string::npos);
    const std::string forces = c.read("postProcessing/forces/-0.02/bodyForces.dat");
    EXPECT_NE(forces.find("bodyId"), std::string::npos);
    const std::string overlap = c.read("postProcessing/overlap/-0.02/overlapStats.dat");
    EXPECT_NE(overlap.find("maxSinceStart"), std::string::npos);
    // The plate held the pile until t = 0: no body reached the right wall before.
    const auto s = StateReader::read(c.dir() / "0.04" / "state.fvp");
    EXPECT_TRUE(s.has("bodies/position"));
    EXPECT_TRUE(s.has("dem.contacts.pairs.normal"));
    EXPECT_FALSE(s.has("bodies/mass")); // derived, not state
}

TEST(DemFlow, RestartIsBitwiseIdenticalToAnUnbrokenRun) {
    // Broken at the plate removal (t = 0), mid-collapse (0.03) and after the first body reached
    // the right wall (~0.086 s), so the restart carries contact history and the arrival record.
    TempCase whole("demFlowWhole"), broken("demFlowBroken");
    writeCase(whole, 0.12);
    writeCase(broken, 0.12);
    ProcessResult r = run(whole);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const double end : {0.0, 0.03, 0.1, 0.12}) {
        setEndTime(broken, end);
        r = run(broken);
        ASSERT_EQ(r.exitCode, 0) << r.output;
    }
    EXPECT_NE(r.output.find("Starting from time 0.1"), std::string::npos) << r.output;

    for (const std::string t : {"0", "0.01", "0.05", "0.1", "0.12"}) {
        const std::string a = fileBytes(whole.dir() / t / "state.fvp");
        const std::string b = fileBytes(broken.dir() / t / "state.fvp");
        ASSERT_FALSE(a.empty()) << t;
        EXPECT_TRUE(a == b) << "state at " << t << " differs after restart";
    }
    const auto s = StateReader::read(broken.dir() / "0.12" / "state.fvp");
    EXPECT_EQ(s.getString("dem.arrival.names"), "arrival")
        << "no body reached the right wall by t = 0.12 s";
    const double arrival = s.getReals("dem.arrival.time").at(0);
    EXPECT_GT(arrival, 0.03);
    EXPECT_LT(arrival, 0.1);
    // The restarted segment that saw the arrival wrote it once; the last one repeats it.
    const std::string dat = broken.read("postProcessing/arrival/0.03/wallArrival.dat");
    EXPECT_NE(dat.find(fmt::format("{:.15g}", arrival)), std::string::npos) << dat;
    EXPECT_TRUE(fs::exists(broken.dir() / "postProcessing/arrival/0.1/wallArrival.dat"));
}

TEST(DemFlow, OneAndTwoThreadsGiveTheSameBits) {
    TempCase one("demFlowOne"), two("demFlowTwo");
    writeCase(one, 0.01, 0); // every loop threaded, however small
    writeCase(two, 0.01, 0);
    ProcessResult r = run(one, "1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = run(two, "2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const std::string t : {"0", "0.01"})
        EXPECT_TRUE(fileBytes(one.dir() / t / "state.fvp") ==
                    fileBytes(two.dir() / t / "state.fvp"))
            << t;
}

TEST(DemFlow, MissingDemPropertiesIsAnInputError) {
    TempCase c("demFlowMissing");
    writeCase(c, 0.01);
    fs::remove(c.dir() / "constant" / "demProperties.yaml");
    const ProcessResult r = run(c);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("demProperties.yaml"), std::string::npos) << r.output;
}

} // namespace
} // namespace fvp::dem::test
