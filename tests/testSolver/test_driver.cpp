// The generic driver with the test-only solver module: restarts continue bitwise identically,
// SIGINT/SIGTERM stop cleanly with the current time written, write control and time names
// follow OpenFOAM, function objects write postProcessing/<name>/<startTime>/ and VTK series.
#include "CaseRunner.hpp"

#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <gtest/gtest.h>

#ifdef OPENFVP_WITH_VTK
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#endif

#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <random>
#include <thread>

namespace fvp::test {
namespace {

namespace fs = std::filesystem;

struct CaseOptions {
    double endTime = 0.5;
    std::string writeControl = "adjustableRunTime";
    double writeInterval = 0.1;
    double stepDelay = 0.0;
    int purgeWrite = 0;
    std::string functions;
    std::string startFrom = "latestTime";
};

void writeCase(const TempCase& c, const CaseOptions& o, int nParticles = 50) {
    c.write("system/controlDict.yaml",
            fmt::format("solver: testParticles\n"
                        "libs: [\"{}\"]\n"
                        "startFrom: {}\n"
                        "endTime: {}\n"
                        "deltaT: 0.004\n"
                        "maxDeltaT: 0.01\n"
                        "writeControl: {}\n"
                        "writeInterval: {}\n"
                        "purgeWrite: {}\n"
                        "{}",
                        OPENFVP_TEST_PLUGIN, o.startFrom, o.endTime, o.writeControl,
                        o.writeInterval, o.purgeWrite, o.functions));
    c.write("constant/testProperties.yaml",
            fmt::format("kick: 0.02\ncourant: 0.2\nspacing: 0.01\nstepDelay: {}\n", o.stepDelay));
    // Initial state: random particles in the unit box.
    ParticleSet ps;
    auto& x = ps.add<Vector>("position", "m", {}, "", Vector::Zero());
    auto& u = ps.add<Vector>("velocity", "m/s", {}, "", Vector::Zero());
    auto& type = ps.add<std::int32_t>("type", "-");
    auto& id = ps.add<std::int64_t>("id", "-");
    ps.resize(nParticles);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uni(0.1, 0.9);
    for (int i = 0; i < nParticles; ++i) {
        // Sequenced draws: argument evaluation order is unspecified (gcc and clang differ);
        // second argument first, as gcc evaluated them.
        const double x1 = uni(rng), x0 = uni(rng), u1 = uni(rng), u0 = uni(rng);
        x[i] = Vector(x0, x1);
        u[i] = Vector(u0 - 0.5, u1 - 0.5);
        type[i] = i % 3;
        id[i] = i;
    }
    StateWriter w;
    w.put("time.value", 0.0);
    w.put("time.index", std::int64_t{0});
    w.putParticles("particles", ps);
    fs::create_directories(c.dir() / "0");
    w.write(c.dir() / "0" / "state.fvp");
}

ProcessResult run(const TempCase& c) {
    return runProcess(application("fvpRun"), {}, c.dir());
}

void setEndTime(const TempCase& c, double endTime) {
    std::string s = c.read("system/controlDict.yaml");
    const auto p = s.find("endTime:");
    const auto e = s.find('\n', p);
    s.replace(p, e - p, fmt::format("endTime: {}", endTime));
    c.write("system/controlDict.yaml", s);
}

std::vector<std::string> timeNames(const TempCase& c) {
    std::vector<std::string> n;
    for (const auto& t : listTimeDirectories(c.dir()))
        n.push_back(t.name);
    return n;
}

TEST(Driver, RunsToEndTimeAndWritesOpenFoamTimeNames) {
    TempCase c("names");
    writeCase(c, {});
    const auto r = run(c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.1", "0.2", "0.3", "0.4", "0.5"}));
    EXPECT_NE(r.output.find("Profile:"), std::string::npos);
    EXPECT_NE(r.output.find("End"), std::string::npos);
    // The state at 0.3 is exactly at t = 0.3 (steps land on write times).
    const auto s = StateReader::read(c.dir() / "0.3" / "state.fvp");
    EXPECT_NEAR(s.getReal("time.value"), 0.3, 1e-12);
}

TEST(Driver, TimeStepWriteControlCountsSteps) {
    TempCase c("timestep");
    CaseOptions o;
    o.writeControl = "timeStep";
    o.writeInterval = 25;
    o.endTime = 0.2;
    writeCase(c, o);
    const auto r = run(c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const auto& t : listTimeDirectories(c.dir())) {
        const auto s = StateReader::read(t.path / "state.fvp");
        const auto idx = s.getInt("time.index");
        if (t.name != "0" && t.value < 0.2 - 1e-12) {
            EXPECT_EQ(idx % 25, 0) << t.name;
        }
    }
    EXPECT_EQ(timeNames(c).back(), "0.2"); // writeAtEnd
}

TEST(Driver, RestartFromLatestTimeIsBitwiseIdenticalToUnbrokenRun) {
    TempCase whole("whole"), broken("broken");
    CaseOptions o;
    o.endTime = 1.0;
    writeCase(whole, o);
    writeCase(broken, o);
    ASSERT_EQ(run(whole).exitCode, 0);

    setEndTime(broken, 0.4);
    ASSERT_EQ(run(broken).exitCode, 0);
    setEndTime(broken, 1.0);
    const auto r = run(broken);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Starting from time 0.4"), std::string::npos) << r.output;

    for (const std::string t : {"0.5", "0.7", "1"}) {
        const std::string a = fileBytes(whole.dir() / t / "state.fvp");
        const std::string b = fileBytes(broken.dir() / t / "state.fvp");
        ASSERT_FALSE(a.empty()) << t;
        EXPECT_TRUE(a == b) << "state at " << t << " differs after restart";
    }
}

TEST(Driver, StartFromStartTimeAndFirstTime) {
    TempCase c("startfrom");
    CaseOptions o;
    o.endTime = 0.3;
    writeCase(c, o);
    ASSERT_EQ(run(c).exitCode, 0);
    const std::string at03 = fileBytes(c.dir() / "0.3" / "state.fvp");
    // Rerun from 0.1 with startFrom: startTime: rewrites 0.2, 0.3 identically.
    std::string s = c.read("system/controlDict.yaml");
    s.replace(s.find("startFrom: latestTime"), 21, "startFrom: startTime\nstartTime: 0.1");
    c.write("system/controlDict.yaml", s);
    const auto r = run(c);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Starting from time 0.1"), std::string::npos);
    EXPECT_TRUE(fileBytes(c.dir() / "0.3" / "state.fvp") == at03);
}

void stopWithSignal(int sig) {
    TempCase whole("sigwhole"), broken("sigbroken");
    CaseOptions o;
    o.endTime = 1.0;
    o.writeInterval = 0.5;
    writeCase(whole, o);
    ASSERT_EQ(run(whole).exitCode, 0);

    o.stepDelay = 0.004; // ~250 steps take about a second of wall time
    writeCase(broken, o);
    const fs::path log = broken.dir() / "log.fvpRun";
    const int pid = startProcess(application("fvpRun"), {}, broken.dir(), log);
    // Signal once the time loop runs (its handlers are installed then), not after a fixed
    // delay: a slow start (a loaded machine, a sanitizer build) would otherwise get the signal
    // before the handlers and die without writing.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (fileBytes(log).find("Starting time loop") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, sig);
    const int code = waitProcess(pid);
    const std::string out = fileBytes(log);
    ASSERT_EQ(code, 128 + sig) << out;
    EXPECT_NE(out.find(sig == SIGINT ? "Stopped by SIGINT" : "Stopped by SIGTERM"),
              std::string::npos)
        << out;
    const auto times = listTimeDirectories(broken.dir());
    ASSERT_GE(times.size(), 2u);
    const double stoppedAt = times.back().value;
    EXPECT_GT(stoppedAt, 0.0);
    EXPECT_LT(stoppedAt, 1.0);

    // Restart: the end state equals the unbroken run's, bit for bit.
    std::string s = broken.read("constant/testProperties.yaml");
    s.replace(s.find("stepDelay"), std::string::npos, "stepDelay: 0\n");
    broken.write("constant/testProperties.yaml", s);
    const auto r = run(broken);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fileBytes(broken.dir() / "1" / "state.fvp") ==
                fileBytes(whole.dir() / "1" / "state.fvp"));
}

TEST(Driver, SigtermWritesCurrentTimeAndRestartContinuesExactly) {
    stopWithSignal(SIGTERM);
}
TEST(Driver, SigintWritesCurrentTimeAndRestartContinuesExactly) {
    stopWithSignal(SIGINT);
}

/// Every file below the case's time directories with its bytes (what "unchanged" compares).
std::map<std::string, std::string> timeDirectoryFiles(const TempCase& c) {
    std::map<std::string, std::string> files;
    for (const auto& t : listTimeDirectories(c.dir()))
        for (const auto& e : fs::recursive_directory_iterator(t.path))
            if (e.is_regular_file())
                files[fs::relative(e.path(), c.dir()).string()] = fileBytes(e.path());
    return files;
}

/// The crash directory ("crash/<name>") the note of a numerical error names, or "".
std::string crashDirectoryIn(const std::string& output) {
    const auto p = output.find("is in crash/");
    if (p == std::string::npos)
        return {};
    const auto b = p + std::string("is in ").size();
    return output.substr(b, output.find("/;", b) - b);
}

TEST(Driver, NumericalErrorWritesTheLastGoodStateToCrashAndOverwritesNothing) {
    TempCase whole("nanwhole"), c("nan");
    CaseOptions o;
    o.endTime = 1.0;
    writeCase(whole, o);
    ASSERT_EQ(run(whole).exitCode, 0);

    // A good run to 0.4, then the NaN (test hook) in the step that ends at or after 0.43.
    o.endTime = 0.4;
    writeCase(c, o);
    ASSERT_EQ(run(c).exitCode, 0);
    const auto before = timeDirectoryFiles(c);
    setEndTime(c, 1.0);
    const std::string props = c.read("constant/testProperties.yaml");
    c.write("constant/testProperties.yaml", props + "nanAtTime: 0.43\n");
    const auto r = run(c);
    ASSERT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("fvpRun: Numerical error: particle 1 has a non-finite position or "
                            "velocity"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("where: particle 1, step "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("note:  the last good state (step "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the last time directory written is 0.4/"), std::string::npos)
        << r.output;

    // Nothing written before is changed, no time directory is added.
    EXPECT_EQ(timeDirectoryFiles(c), before);
    const std::string crash = crashDirectoryIn(r.output);
    ASSERT_FALSE(crash.empty()) << r.output;
    ASSERT_TRUE(fs::is_regular_file(c.dir() / crash / "state.fvp")) << crash;
    EXPECT_NE(c.read(crash + "/error.txt").find("non-finite"), std::string::npos);
    const std::string crashName = fs::path(crash).filename().string();
    // The state at the start of the failing step: after 0.4, before the hook's time.
    const StateReader lastGood = StateReader::read(c.dir() / crash / "state.fvp");
    const double crashTime = lastGood.getReal("time.value");
    EXPECT_GT(crashTime, 0.4);
    EXPECT_LT(crashTime, 0.43);
    EXPECT_NEAR(crashTime, std::stod(crashName), 1e-6);

    // The same failure again: a second crash directory, the first one untouched.
    const std::string firstCrash = fileBytes(c.dir() / crash / "state.fvp");
    const auto again = run(c);
    ASSERT_EQ(again.exitCode, 3) << again.output;
    EXPECT_EQ(crashDirectoryIn(again.output), crash + "-2") << again.output;
    EXPECT_TRUE(fileBytes(c.dir() / crash / "state.fvp") == firstCrash);
    EXPECT_TRUE(fileBytes(c.dir() / (crash + "-2") / "state.fvp") == firstCrash);
    EXPECT_EQ(timeDirectoryFiles(c), before);

    // The last good state is complete: copied into the case (as the note says) and run on
    // without the hook, it ends bitwise on the unbroken run's state.
    fs::copy(c.dir() / crash, c.dir() / crashName, fs::copy_options::recursive);
    c.write("constant/testProperties.yaml", props);
    const auto resumed = run(c);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("Starting from time " + crashName), std::string::npos)
        << resumed.output;
    EXPECT_TRUE(fileBytes(c.dir() / "1" / "state.fvp") ==
                fileBytes(whole.dir() / "1" / "state.fvp"));
}

TEST(Driver, NumericalErrorInTheFirstStepSavesTheStartState) {
    TempCase c("nanfirst");
    CaseOptions o;
    o.endTime = 0.2;
    writeCase(c, o);
    c.write("constant/testProperties.yaml",
            c.read("constant/testProperties.yaml") + "nanAtTime: 0\n");
    const auto before = timeDirectoryFiles(c);
    const auto r = run(c);
    ASSERT_EQ(r.exitCode, 3) << r.output;
    EXPECT_NE(r.output.find("where: particle 1, step 1, time "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("it equals time directory 0/"), std::string::npos) << r.output;
    ASSERT_EQ(crashDirectoryIn(r.output), "crash/0");
    // The start state, completed by the module (generator, controller) and the time's entries.
    const StateReader start = StateReader::read(c.dir() / "0/state.fvp");
    const StateReader saved = StateReader::read(c.dir() / "crash/0/state.fvp");
    EXPECT_EQ(saved.getReal("time.value"), 0.0);
    EXPECT_EQ(saved.getInt("time.index"), 0);
    for (const std::string key : {"particles/position", "particles/velocity"})
        EXPECT_EQ(saved.getReals(key), start.getReals(key)) << key;
    EXPECT_TRUE(saved.has("testParticles.rng"));
    EXPECT_EQ(timeDirectoryFiles(c), before);
}

TEST(Driver, MaxStepsStopsWithTheStateWrittenAndRestartContinuesExactly) {
    TempCase whole("maxwhole"), c("maxsteps");
    CaseOptions o;
    o.endTime = 0.5;
    writeCase(whole, o);
    writeCase(c, o);
    ASSERT_EQ(run(whole).exitCode, 0);
    const auto r = runProcess(application("fvpRun"), {"--max-steps", "37"}, c.dir());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Stopped after 37 steps (--max-steps)"), std::string::npos) << r.output;
    const auto times = listTimeDirectories(c.dir());
    ASSERT_GE(times.size(), 2u);
    EXPECT_EQ(StateReader::read(times.back().path / "state.fvp").getInt("time.index"), 37);
    const auto rest = run(c);
    ASSERT_EQ(rest.exitCode, 0) << rest.output;
    EXPECT_TRUE(fileBytes(c.dir() / "0.5" / "state.fvp") ==
                fileBytes(whole.dir() / "0.5" / "state.fvp"));
}

TEST(Driver, RestartRemovesLeftoversOfInterruptedWrites) {
    TempCase c("leftovers");
    CaseOptions o;
    o.endTime = 0.2;
    writeCase(c, o);
    // What a kill -9 in the middle of a write or purge leaves behind.
    c.write(".0.1.writing/state.fvp", "half a state");
    c.write(".0.05.old/state.fvp", "an old state");
    c.write(".0.3.purging/time.yaml", "x");
    c.write(".notMine.writing/keep", "a user's hidden directory");
    ASSERT_EQ(run(c).exitCode, 0);
    EXPECT_FALSE(fs::exists(c.dir() / ".0.1.writing"));
    EXPECT_FALSE(fs::exists(c.dir() / ".0.05.old"));
    EXPECT_FALSE(fs::exists(c.dir() / ".0.3.purging"));
    EXPECT_TRUE(fs::exists(c.dir() / ".notMine.writing/keep"));
    EXPECT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.1", "0.2"}));
}

TEST(Driver, PurgeWriteKeepsNewestAndStart) {
    TempCase c("purge");
    CaseOptions o;
    o.endTime = 0.6;
    o.purgeWrite = 2;
    writeCase(c, o);
    ASSERT_EQ(run(c).exitCode, 0);
    EXPECT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.5", "0.6"}));
}

TEST(Driver, FunctionObjectsWriteSeriesPerStartTime) {
    TempCase c("fo");
    CaseOptions o;
    o.endTime = 0.4;
    o.functions = "functions:\n"
                  "  minMax:\n"
                  "    type: fieldMinMax\n"
                  "    writeControl: runTime\n"
                  "    writeInterval: 0.05\n"
                  "    fieldMinMax: { fields: [velocity, type] }\n";
    writeCase(c, o);
    ASSERT_EQ(run(c).exitCode, 0);
    const std::string dat = c.read("postProcessing/minMax/0/fieldMinMax.dat");
    EXPECT_NE(dat.find("# Time [s]"), std::string::npos) << dat;
    EXPECT_NE(dat.find("max(mag(velocity)) [m/s]"), std::string::npos) << dat;
    int lines = 0;
    for (char ch : dat)
        lines += ch == '\n';
    EXPECT_EQ(lines, 2 + 1 + 8) << dat; // header (2), start, 8 intervals of 0.05

    setEndTime(c, 0.6);
    ASSERT_EQ(run(c).exitCode, 0);
    EXPECT_TRUE(fs::exists(c.dir() / "postProcessing/minMax/0.4/fieldMinMax.dat"));
    EXPECT_EQ(c.read("postProcessing/minMax/0/fieldMinMax.dat"), dat); // untouched
}

#ifdef OPENFVP_WITH_VTK
TEST(Driver, VtkWriteSeriesSurvivesRestart) {
    TempCase c("vtk");
    CaseOptions o;
    o.endTime = 0.2;
    o.functions = "functions:\n"
                  "  vtk:\n"
                  "    type: vtkWrite\n"
                  "    writeControl: adjustableRunTime\n"
                  "    writeInterval: 0.05\n";
    writeCase(c, o);
    ASSERT_EQ(run(c).exitCode, 0);
    setEndTime(c, 0.3);
    ASSERT_EQ(run(c).exitCode, 0);
    const std::string pvdName = c.dir().filename().string() + ".pvd";
    const std::string pvd = c.read("VTK/" + pvdName);
    int sets = 0;
    for (std::size_t p = pvd.find("<DataSet"); p != std::string::npos;
         p = pvd.find("<DataSet", p + 1))
        ++sets;
    EXPECT_EQ(sets, 7) << pvd; // 0, 0.05, ..., 0.3
}

TEST(Driver, FvpToVtkConvertsSavedTimesWithEveryField) {
    TempCase c("tovtk");
    CaseOptions o;
    o.endTime = 0.3;
    writeCase(c, o, 20);
    ASSERT_EQ(run(c).exitCode, 0);
    auto r = runProcess(application("fvpToVTK"), {"--time", "0.1:0.2"}, c.dir());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runProcess(application("fvpToVTK"), {}, c.dir());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string name = c.dir().filename().string();
    const std::string pvd = c.read("VTK/" + name + ".pvd");
    for (const std::string t : {"0", "0.1", "0.2", "0.3"})
        EXPECT_NE(pvd.find("timestep=\"" + t), std::string::npos) << t << "\n" << pvd;

    // The VTU of t = 0.3 holds every field of the state, bit for bit.
    const auto state = StateReader::read(c.dir() / "0.3" / "state.fvp");
    ParticleSet ps;
    state.getParticles("particles", ps);
    const long index = static_cast<long>(state.getInt("time.index"));
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((c.dir() / "VTK" / fmt::format("{}_{}.vtu", name, index)).c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), ps.size());
    const auto& x = ps.get<Vector>("position");
    const auto& u = ps.get<Vector>("velocity");
    const auto& type = ps.get<std::int32_t>("type");
    const auto& id = ps.get<std::int64_t>("id");
    auto* vel = grid->GetPointData()->GetArray("velocity");
    auto* typ = grid->GetPointData()->GetArray("type");
    auto* ids = grid->GetPointData()->GetArray("id");
    ASSERT_TRUE(vel && typ && ids);
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
        double p[3];
        grid->GetPoint(i, p);
        EXPECT_EQ(p[0], x[i].x());
        EXPECT_EQ(p[1], x[i].y());
        EXPECT_EQ(vel->GetComponent(i, 0), u[i].x());
        EXPECT_EQ(vel->GetComponent(i, 1), u[i].y());
        EXPECT_EQ(typ->GetComponent(i, 0), type[i]);
        EXPECT_EQ(static_cast<std::int64_t>(ids->GetComponent(i, 0)), id[i]);
    }
    auto* tv = grid->GetFieldData()->GetArray("TimeValue");
    ASSERT_TRUE(tv);
    EXPECT_EQ(tv->GetComponent(0, 0), state.getReal("time.value"));
}
#endif

} // namespace
} // namespace fvp::test
