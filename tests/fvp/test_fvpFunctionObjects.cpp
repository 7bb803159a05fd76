// Function objects of the FVP fluid (libfvp/functionObjects): the pure functions (front,
// column height, Shepard probe, energies, group selection) on hand-made particle sets, and the
// objects themselves built from a controlDict `functions:` block and run against a fake solver
// module that implements FvpProvider, checking the .dat files they write.
#include "libcore/config/Dictionary.hpp"
#include "libcore/driver/Case.hpp"
#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libcore/time/Time.hpp"
#include "libcore/util/Timers.hpp"
#include "libfvp/functionObjects/ColumnHeight.hpp"
#include "libfvp/functionObjects/FluidStatistics.hpp"
#include "libfvp/functionObjects/PressureProbes.hpp"
#include "libfvp/functionObjects/SurfaceElevation.hpp"
#include "libfvp/functionObjects/SurgeFront.hpp"
#include "libfvp/functionObjects/VelocityProfile.hpp"
#include "libfvp/functionObjects/WallForces.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/registerFvpModels.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fvp::test {
namespace {

namespace fs = std::filesystem;
using functionObjects::ColumnHeight;
using functionObjects::FluidStatistics;
using functionObjects::PressureProbes;
using functionObjects::SurfaceElevation;
using functionObjects::SurgeFront;
using functionObjects::VelocityProfile;
using functionObjects::WallForces;

constexpr double dl = 1.0e-3;
constexpr double rho = 1000.0;
constexpr double g = 9.81;
constexpr double n0 = 6.0; // any positive value: the objects only use n / n0

constexpr std::int32_t code(ParticleType t) {
    return static_cast<std::int32_t>(t);
}

/// A fluid ParticleSet with the fields of FvpProvider.hpp.
struct Particles {
    ParticleSet set;
    Particles() {
        set.add<Vector>(field::position, "m");
        set.add<Vector>(field::velocity, "m/s");
        set.add<double>(field::pressure, "Pa");
        set.add<std::int32_t>(field::type, "-");
        set.add<std::int32_t>(fvpField::group, "-", {}, {}, -1);
        set.add<std::int64_t>(field::bodyId, "-", {}, {}, -1);
        set.add<double>(fvpField::numberDensity, "");
        set.add<std::int32_t>(fvpField::freeSurface, "-");
    }
    Label add(const Vector& x, ParticleType t, double n = n0, double p = 0.0,
              const Vector& u = Vector::Zero(), std::int32_t freeSurface = 0) {
        const Label i = set.size();
        set.resize(i + 1);
        const auto k = static_cast<std::size_t>(i);
        set.get<Vector>(field::position)[k] = x;
        set.get<Vector>(field::velocity)[k] = u;
        set.get<double>(field::pressure)[k] = p;
        set.get<std::int32_t>(field::type)[k] = code(t);
        set.get<double>(fvpField::numberDensity)[k] = n;
        set.get<std::int32_t>(fvpField::freeSurface)[k] = freeSurface;
        return i;
    }
    const std::vector<Vector>& x() const { return set.get<Vector>(field::position); }
    const std::vector<std::int32_t>& type() const { return set.get<std::int32_t>(field::type); }
    const std::vector<double>& n() const { return set.get<double>(fvpField::numberDensity); }
    const std::vector<double>& p() const { return set.get<double>(field::pressure); }
};

/// Fluid nodes (i + 1/2, j + 1/2) dl of the column [0, nx dl] x [0, ny dl], hydrostatic
/// pressure rho g (ny dl - y), n = n0 (the top row n = 0.9 n0 and flagged free surface).
void column(Particles& ps, int nx, int ny) {
    const double h = ny * dl;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const Vector x((i + 0.5) * dl, (j + 0.5) * dl);
            const bool top = j == ny - 1;
            ps.add(x, ParticleType::Fluid, top ? 0.9 * n0 : n0, rho * g * (h - x.y()),
                   Vector::Zero(), top ? 1 : 0);
        }
}

// -- pure functions -------------------------------------------------------------------------------

TEST(FvpFunctionObjects, SurgeFrontIgnoresSprayAndNonFluid) {
    Particles ps;
    column(ps, 20, 40);                                                    // front at x = 19.5 dl
    ps.add(Vector(0.08, 0.0005), ParticleType::Fluid, 0.2 * n0);           // spray ahead
    ps.add(Vector(0.09, 0.0005), ParticleType::Solid, n0);                 // a solid ahead
    ps.add(Vector(0.10, 0.0005), ParticleType::Wall, n0);                  // the far wall
    ps.add(Vector(0.0205, 0.0005), ParticleType::Fluid, 0.8 * n0 + 1e-12); // bulk, just
    const auto f =
        SurgeFront::front(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector::Zero(), Vector(1.0, 0.0));
    EXPECT_DOUBLE_EQ(f.position, 0.0205);
    EXPECT_EQ(f.bulk, 20 * 40 + 1);
    // Measured from the back wall at x = -dl/2: one half-spacing more.
    const auto g2 = SurgeFront::front(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector(-0.5 * dl, 0.0),
                                      Vector(1.0, 0.0));
    EXPECT_DOUBLE_EQ(g2.position, 0.021);
    // Along +y: the top row (0.9 n0) is bulk.
    const auto up =
        SurgeFront::front(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector::Zero(), Vector(0.0, 1.0));
    EXPECT_DOUBLE_EQ(up.position, 39.5 * dl);
    // With bulkFraction 0.95 the top row drops out.
    const auto strict =
        SurgeFront::front(ps.x(), ps.type(), ps.n(), n0, 0.95, Vector::Zero(), Vector(0.0, 1.0));
    EXPECT_DOUBLE_EQ(strict.position, 38.5 * dl);
    // No bulk fluid: NaN.
    Particles spray;
    spray.add(Vector(0.1, 0.1), ParticleType::Fluid, 0.1 * n0);
    EXPECT_TRUE(std::isnan(SurgeFront::front(spray.x(), spray.type(), spray.n(), n0, 0.8,
                                             Vector::Zero(), Vector(1.0, 0.0))
                               .position));
}

TEST(FvpFunctionObjects, FrontAndHeightUseTheirOwnTimeScales) {
    // README §1.1: Z = x/a against T = n t sqrt(g/a); H = eta/(n^2 a) against tau = t sqrt(g/a).
    const double a = 0.05715, t = 0.1;
    const auto [z, bigT] = SurgeFront::scaled(2.0 * a, t, a, 2.0, g);
    EXPECT_DOUBLE_EQ(z, 2.0);
    EXPECT_NEAR(bigT, t * std::sqrt(2.0 * g / a), 1e-12);
    const auto [h, tau] = ColumnHeight::scaled(a, t, a, 2.0, g);
    EXPECT_DOUBLE_EQ(h, 0.5);
    EXPECT_NEAR(tau, t * std::sqrt(g / a), 1e-12);
    const auto [z1, t1] = SurgeFront::scaled(a, t, a, 1.0, g);
    EXPECT_DOUBLE_EQ(z1, 1.0);
    EXPECT_NEAR(t1, tau, 1e-12); // n^2 = 1: both scales agree
}

TEST(FvpFunctionObjects, ColumnHeightInTheBandAtTheBackWall) {
    Particles ps;
    column(ps, 20, 40);                                          // top at 39.5 dl
    ps.add(Vector(0.0005, 0.06), ParticleType::Fluid, 0.1 * n0); // spray above
    ps.add(Vector(0.0105, 0.05), ParticleType::Fluid, n0);       // bulk, outside band
    ps.add(Vector(0.0015, 0.045), ParticleType::Solid, n0);      // not fluid
    const double band = 2.0 * dl;
    const auto h = ColumnHeight::height(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector::Zero(), band);
    EXPECT_DOUBLE_EQ(h.height, 39.5 * dl);
    EXPECT_EQ(h.bulk, 2 * 40); // columns x = 0.5 dl and 1.5 dl
    // From a floor at y = -dl/2, and a band that reaches the bulk particle at x = 10.5 dl.
    const auto wide =
        ColumnHeight::height(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector(0.0, -0.5 * dl), 0.011);
    EXPECT_DOUBLE_EQ(wide.height, 0.0505);
    // Nothing in the band: NaN.
    EXPECT_TRUE(std::isnan(
        ColumnHeight::height(ps.x(), ps.type(), ps.n(), n0, 0.8, Vector(1.0, 0.0), band).height));
}

TEST(FvpFunctionObjects, ShepardProbeRecoversTheHydrostaticPressure) {
    Particles ps;
    column(ps, 60, 100); // h = 0.1 m
    // Dummy particles with an absurd pressure do not enter the sum, nor inactive ones.
    for (int j = 0; j < 100; ++j) {
        ps.add(Vector(-0.5 * dl, (j + 0.5) * dl), ParticleType::Wall, n0,
               rho * g * (0.1 - (j + 0.5) * dl));
        ps.add(Vector(-1.5 * dl, (j + 0.5) * dl), ParticleType::Dummy, n0, 1.0e9);
        ps.add(Vector(0.0300 + 0.1 * dl, (j + 0.5) * dl), ParticleType::Inactive, n0, 1.0e9);
    }
    const double h = 2.0 * dl;
    for (const Vector& point : {Vector(0.0301, 0.0213), Vector(0.01234, 0.0677),
                                Vector(0.0517, 0.0841), Vector(0.0004, 0.05)}) {
        const double exact = rho * g * (0.1 - point.y());
        const double p = PressureProbes::probe(ps.x(), ps.p(), ps.type(), point, h);
        EXPECT_NEAR(p, exact, 0.01 * exact) << "probe at " << point.transpose();
    }
    // In air: NaN. At a node with the symmetric weights: exact for a linear field.
    EXPECT_TRUE(std::isnan(PressureProbes::probe(ps.x(), ps.p(), ps.type(), Vector(0.03, 0.2), h)));
    EXPECT_NEAR(PressureProbes::probe(ps.x(), ps.p(), ps.type(), Vector(0.0305, 0.0505), h),
                rho * g * (0.1 - 0.0505), 1e-9);
    EXPECT_DOUBLE_EQ(PressureProbes::weight(0.0, h), 1.0);
    EXPECT_DOUBLE_EQ(PressureProbes::weight(0.5 * h, h), 0.25);
    EXPECT_DOUBLE_EQ(PressureProbes::weight(h, h), 0.0);
}

TEST(FvpFunctionObjects, FluidStatisticsOfAKnownConfiguration) {
    Particles ps;
    ps.add(Vector(0.0, 0.1), ParticleType::Fluid, 1.02 * n0, 0.0, Vector(3.0, 4.0));
    ps.add(Vector(0.5, 0.3), ParticleType::Fluid, 0.98 * n0, 0.0, Vector(0.0, -1.0));
    ps.add(Vector(0.2, 0.4), ParticleType::Fluid, 0.5 * n0, 0.0, Vector(0.0, 0.0), 1);
    ps.add(Vector(0.0, 0.0), ParticleType::Wall, n0, 0.0, Vector(100.0, 0.0));
    ps.add(Vector(0.0, 9.0), ParticleType::Solid, n0, 0.0, Vector(50.0, 0.0));
    FluidConstants k;
    k.spacing = dl;
    k.n0 = n0;
    k.density = rho;
    k.gravity = Vector(0.0, -g);
    k.particleVolume = dl * dl;
    const Vector ref(0.0, 0.1);
    const auto s =
        FluidStatistics::of(ps.x(), ps.set.get<Vector>(field::velocity), ps.type(), ps.n(),
                            ps.set.get<std::int32_t>(fvpField::freeSurface), k, ref);
    const double m = rho * dl * dl; // kg/m
    EXPECT_EQ(s.count, 3);
    EXPECT_DOUBLE_EQ(s.volume, 3.0 * dl * dl);
    EXPECT_DOUBLE_EQ(s.meanDensityRatio, 1.0); // (1.02 + 0.98)/2, the free surface excluded
    EXPECT_DOUBLE_EQ(s.maxSpeed, 5.0);
    EXPECT_NEAR(s.kinetic, 0.5 * m * (25.0 + 1.0), 1e-15);
    EXPECT_NEAR(s.potential, m * g * (0.0 + 0.2 + 0.3), 1e-15); // heights above y_ref = 0.1
}

TEST(FvpFunctionObjects, WallForceRowAndGroupSelection) {
    const BoundaryForce f{Vector(1.0, -2.0), Vector(0.25, 0.5)};
    EXPECT_EQ(WallForces::row(f), (std::vector<double>{1.0, -2.0, 0.25, 0.5, 1.25, -1.5}));

    registerCoreModels();
    registerFvpModels();
    const auto schema = FunctionObject::Factory::instance().entry("wallForces").schema;
    const ParameterValues all = schema->read(Dictionary::fromString("{}", "controlDict.yaml"));
    const std::vector<std::string> known{"tank.left", "tank.floor", "plate"};
    EXPECT_EQ(WallForces::selectGroups({}, known, all, "w"), (std::vector<std::size_t>{0, 1, 2}));
    const ParameterValues some =
        schema->read(Dictionary::fromString("groups: [plate, tank.left]", "controlDict.yaml"));
    EXPECT_EQ(WallForces::selectGroups(some.words("groups"), known, some, "w"),
              (std::vector<std::size_t>{2, 0}));
    try {
        (void)WallForces::selectGroups({"tank.lefft"}, known, some, "w");
        FAIL() << "unknown group accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown boundary group 'tank.lefft'"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("Did you mean 'tank.left'?"), std::string::npos)
            << e.what();
        EXPECT_EQ(e.location().keyPath, "groups");
    }
    EXPECT_THROW((void)WallForces::selectGroups({"plate", "plate"}, known, some, "w"), InputError);
    EXPECT_THROW((void)WallForces::selectGroups({}, {}, all, "w"), InputError);
}

// -- the objects against a fake solver ------------------------------------------------------------

/// A solver module that holds a hand-made fluid and offers it through FvpProvider.
class FakeFluid : public SolverModule, public FvpProvider {
public:
    static ParameterSchema schema() { return ParameterSchema("fake FVP fluid of the tests"); }
    static std::string description() { return "fake FVP fluid (tests)"; }
    FakeFluid(const ModelChoice&, RunContext& context) : SolverModule(context) {}

    void readState(const StateReader&) override {}
    void writeState(StateWriter&) const override {}
    double maxDeltaT() const override { return great; }
    void solve(double, double) override {}
    const ParticleSet& particles() const override { return fluid.set; }

    const ParticleSet& fluidParticles() const override { return fluid.set; }
    const FluidConstants& fluidConstants() const override { return constants; }
    const std::vector<std::string>& groupNames() const override { return groups; }
    std::span<const BoundaryForce> boundaryForces() const override { return forces; }

    Particles fluid;
    FluidConstants constants;
    std::vector<std::string> groups;
    std::vector<BoundaryForce> forces;
};

/// A module without a fluid.
class NoFluid : public SolverModule {
public:
    explicit NoFluid(RunContext& context) : SolverModule(context) {}
    void readState(const StateReader&) override {}
    void writeState(StateWriter&) const override {}
    double maxDeltaT() const override { return great; }
    void solve(double, double) override {}
    const ParticleSet& particles() const override { return set; }
    ParticleSet set;
};

const char* fakeSolver = "fakeFvpFluidForFunctionObjects";

void registerAll() {
    registerCoreModels();
    registerFvpModels();
    static bool done = false;
    if (!done) {
        SolverModule::Factory::instance().add<FakeFluid>(fakeSolver);
        done = true;
    }
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Numbers of the data lines of a .dat file (`#` lines skipped).
std::vector<std::vector<double>> rows(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::vector<double>> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream ls(line);
        std::vector<double> r;
        std::string word;
        while (ls >> word)
            r.push_back(std::stod(word));
        out.push_back(r);
    }
    return out;
}

/// A throw-away case directory, a Time and the controlDict read from `functions`.
struct Harness {
    fs::path dir;
    ParameterValues control;
    Time time;
    Timers timers;
    Case runCase;
    RunContext context;

    explicit Harness(const std::string& functions)
        : dir(fs::temp_directory_path() /
              fmt::format("fvpFunctionObjects-{}-{}", ::getpid(),
                          ::testing::UnitTest::GetInstance()->current_test_info()->name())),
          control(readControl(functions)), time(control),
          runCase(makeDir(dir)), context{runCase, time, timers} {}
    ~Harness() {
        std::error_code ec;
        if (!std::getenv("OPENFVP_KEEP_TEST_CASES")) // as tests/support TempCase
            fs::remove_all(dir, ec);
    }

    static ParameterValues readControl(const std::string& functions) {
        registerAll();
        return Time::schema().read(Dictionary::fromString(
            fmt::format("solver: {}\nendTime: 1\ndeltaT: 0.01\nwriteInterval: 10\nfunctions:\n{}",
                        fakeSolver, functions),
            "system/controlDict.yaml"));
    }
    static fs::path makeDir(const fs::path& d) {
        fs::remove_all(d);
        fs::create_directories(d / "system");
        return d;
    }
    std::vector<std::unique_ptr<FunctionObject>> objects() const {
        return createFunctionObjects(control.models("functions"),
                                     FunctionObjectContext{runCase, "0", 0.0});
    }
    RunState state(const SolverModule& module, double t, long index) const {
        return RunState{runCase, module, t, index, 0.01, "0", false};
    }
    fs::path dat(const std::string& object, const std::string& file) const {
        return dir / "postProcessing" / object / "0" / file;
    }
};

/// A dam-break-like fluid: a 20 x 40 column, a spray particle ahead, walls in two groups.
void damBreak(FakeFluid& m) {
    m.constants.spacing = dl;
    m.constants.cutoff = 3.1 * dl;
    m.constants.n0 = n0;
    m.constants.density = rho;
    m.constants.viscosity = 1e-3;
    m.constants.gravity = Vector(0.0, -g);
    m.constants.particleVolume = dl * dl;
    column(m.fluid, 20, 40);
    m.fluid.add(Vector(0.05, 0.0005), ParticleType::Fluid, 0.1 * n0, 0.0, Vector(2.0, 0.0), 1);
    for (int j = 0; j < 60; ++j)
        m.fluid.add(Vector(-0.5 * dl, (j + 0.5) * dl), ParticleType::Wall, n0);
    m.groups = {"tank.left", "tank.floor"};
    m.forces = {BoundaryForce{Vector(7.8, 0.0), Vector(0.0, 0.01)},
                BoundaryForce{Vector(0.0, -15.0), Vector(-0.02, 0.0)}};
}

TEST(FvpFunctionObjects, ObjectsWriteTheirFiles) {
    Harness h("  front: {type: surgeFront, surgeFront: {columnWidth: 0.02, "
              "columnHeightRatio: 2}}\n"
              "  height: {type: columnHeight, columnHeight: {columnWidth: 0.02, "
              "columnHeightRatio: 2}}\n"
              "  probes: {type: pressureProbes, pressureProbes: {points: [0.0101, 0.0123, "
              "0.0101, 0.0607]}}\n"
              "  walls: {type: wallForces}\n"
              "  floor: {type: wallForces, wallForces: {groups: [tank.floor]}}\n"
              "  fluid: {type: fluidStatistics}\n");
    ModelChoice choice;
    FakeFluid m(choice, h.context);
    damBreak(m);
    auto objects = h.objects();
    ASSERT_EQ(objects.size(), 6u);
    for (auto& o : objects)
        o->check(h.state(m, 0.0, 0));
    for (auto& o : objects)
        o->start(h.state(m, 0.0, 0));
    // One step later: the column moved by dl to the right.
    for (Vector& x : m.fluid.set.get<Vector>(field::position))
        x.x() += dl;
    for (auto& o : objects)
        o->update(h.state(m, 0.01, 1));

    {
        const std::string text = slurp(h.dat("front", "surgeFront.dat"));
        EXPECT_NE(text.find("# surge front x_f"), std::string::npos) << text;
        EXPECT_NE(text.find("x_f [m]"), std::string::npos) << text;
        EXPECT_NE(text.find("T = n t sqrt(g/a)"), std::string::npos) << text;
        const auto r = rows(h.dat("front", "surgeFront.dat"));
        ASSERT_EQ(r.size(), 2u);
        ASSERT_EQ(r[0].size(), 5u);          // time, x_f, bulk, Z, T
        EXPECT_NEAR(r[0][1], 0.0195, 1e-12); // the spray at x = 0.05 is not the front
        EXPECT_EQ(r[0][2], 800.0);
        EXPECT_NEAR(r[0][3], 0.0195 / 0.02, 1e-12);
        EXPECT_EQ(r[0][4], 0.0);
        EXPECT_NEAR(r[1][1], 0.0205, 1e-12);
        EXPECT_NEAR(r[1][4], std::sqrt(2.0) * 0.01 * std::sqrt(g / 0.02), 1e-12);
    }
    {
        const std::string text = slurp(h.dat("height", "columnHeight.dat"));
        EXPECT_NE(text.find("eta [m]"), std::string::npos) << text;
        EXPECT_NE(text.find("tau = t sqrt(g/a)"), std::string::npos) << text;
        const auto r = rows(h.dat("height", "columnHeight.dat"));
        ASSERT_EQ(r.size(), 2u);
        ASSERT_EQ(r[0].size(), 5u);                 // time, eta, bulk, H, tau
        EXPECT_NEAR(r[0][1], 0.0395, 1e-12);        // the band is 2 dl by default
        EXPECT_EQ(r[0][2], 80.0);                   // two columns of 40
        EXPECT_NEAR(r[0][3], 0.0395 / 0.04, 1e-12); // H = eta/(n^2 a)
        EXPECT_EQ(r[1][2], 40.0);                   // moved: only x = 1.5 dl is in the band
        EXPECT_NEAR(r[1][4], 0.01 * std::sqrt(g / 0.02), 1e-12);
    }
    {
        const std::string text = slurp(h.dat("probes", "pressureProbes.dat"));
        EXPECT_NE(text.find("p_0 at (0.0101, 0.0123)"), std::string::npos) << text;
        EXPECT_NE(text.find("p_1 [Pa]"), std::string::npos) << text;
        const auto r = rows(h.dat("probes", "pressureProbes.dat"));
        ASSERT_EQ(r.size(), 2u);
        ASSERT_EQ(r[0].size(), 3u);
        EXPECT_NEAR(r[0][1], rho * g * (0.04 - 0.0123), 0.01 * rho * g * (0.04 - 0.0123));
        EXPECT_TRUE(std::isnan(r[0][2])); // above the column
    }
    {
        const std::string text = slurp(h.dat("walls", "wallForces.dat"));
        EXPECT_NE(text.find("tank.left.pressure.Fx [N/m]"), std::string::npos) << text;
        EXPECT_NE(text.find("tank.floor.total.Fy [N/m]"), std::string::npos) << text;
        const auto r = rows(h.dat("walls", "wallForces.dat"));
        ASSERT_EQ(r.size(), 2u);
        EXPECT_EQ(r[0], (std::vector<double>{0.0, 7.8, 0.0, 0.0, 0.01, 7.8, 0.01, 0.0, -15.0, -0.02,
                                             0.0, -0.02, -15.0}));
        const auto floor = rows(h.dat("floor", "wallForces.dat"));
        ASSERT_EQ(floor.size(), 2u);
        EXPECT_EQ(floor[1], (std::vector<double>{0.01, 0.0, -15.0, -0.02, 0.0, -0.02, -15.0}));
        EXPECT_EQ(slurp(h.dat("floor", "wallForces.dat")).find("tank.left"), std::string::npos);
    }
    {
        const std::string text = slurp(h.dat("fluid", "fluidStatistics.dat"));
        EXPECT_NE(text.find("volume [m^2]"), std::string::npos) << text;
        EXPECT_NE(text.find("kineticEnergy [J/m]"), std::string::npos) << text;
        const auto r = rows(h.dat("fluid", "fluidStatistics.dat"));
        ASSERT_EQ(r.size(), 2u);
        ASSERT_EQ(r[0].size(), 8u);
        const double m1 = rho * dl * dl;
        EXPECT_EQ(r[0][1], 801.0);
        EXPECT_NEAR(r[0][2], 801.0 * dl * dl, 1e-15);
        EXPECT_NEAR(r[0][3], 1.0, 1e-12); // top row and spray are flagged free surface
        EXPECT_NEAR(r[0][4], 2.0, 1e-12);
        EXPECT_NEAR(r[0][5], 0.5 * m1 * 4.0, 1e-12);
        // E_p = m g sum y: 20 columns of the rows (j + 1/2) dl, j < 40, and the spray.
        const double ep = m1 * g * (20.0 * 40.0 * 20.0 * dl + 0.0005);
        EXPECT_NEAR(r[0][6], ep, 1e-9 * ep);
        EXPECT_NEAR(r[0][7], r[0][5] + r[0][6], 1e-12);
    }
}

TEST(FvpFunctionObjects, BadInputIsRefused) {
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            return std::string(e.what()) + " | " + e.paragraph();
        }
        return std::string("no error");
    };
    // Caught when the controlDict is read or the objects are built.
    EXPECT_NE(message([] {
                  const Harness h("  f: {type: surgeFront, surgeFront: {columnWidth: 0.05}}\n");
                  (void)h.objects();
              }).find("columnWidth (a) and columnHeightRatio (n^2) go together"),
              std::string::npos);
    EXPECT_NE(message([] {
                  const Harness h(
                      "  f: {type: columnHeight, columnHeight: {columnHeightRatio: 2}}\n");
                  (void)h.objects();
              }).find("go together"),
              std::string::npos);
    EXPECT_NE(message([] {
                  const Harness h("  f: {type: surgeFront, surgeFront: {direction: [0, 0]}}\n");
                  (void)h.objects();
              }).find("non-zero"),
              std::string::npos);
    EXPECT_NE(message([] {
                  const Harness h("  p: {type: pressureProbes, pressureProbes: {points: [0.1, "
                                  "0.2, 0.3]}}\n");
                  (void)h.objects();
              }).find("2 coordinates per point, found 3"),
              std::string::npos);
    EXPECT_NE(message([] {
                  const Harness h("  p: {type: pressureProbes, pressureProbes: {points: []}}\n");
                  (void)h.objects();
              }).find("found 0"),
              std::string::npos);
    EXPECT_NE(message([] {
                  const Harness h("  p: {type: pressureProbes, pressureProbes: {}}\n");
                  (void)h.objects();
              }).find("missing required entry 'points'"),
              std::string::npos);

    // Caught by check(), before anything is written.
    {
        Harness h("  w: {type: wallForces, wallForces: {groups: [tank.left, tankfloor]}}\n");
        ModelChoice choice;
        FakeFluid m(choice, h.context);
        damBreak(m);
        auto objects = h.objects();
        const std::string what = message([&] { objects[0]->check(h.state(m, 0.0, 0)); });
        EXPECT_NE(what.find("unknown boundary group 'tankfloor'. Did you mean 'tank.floor'?"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("functions.w.wallForces.groups"), std::string::npos) << what;
        EXPECT_NE(what.find("tank.left, tank.floor"), std::string::npos) << what;
        EXPECT_FALSE(fs::exists(h.dir / "postProcessing"));
    }
    {
        Harness h("  f: {type: surgeFront, surgeFront: {columnWidth: 0.05, "
                  "columnHeightRatio: 1}}\n");
        ModelChoice choice;
        FakeFluid m(choice, h.context);
        damBreak(m);
        m.constants.gravity = Vector::Zero();
        auto objects = h.objects();
        EXPECT_NE(message([&] { objects[0]->check(h.state(m, 0.0, 0)); }).find("needs gravity"),
                  std::string::npos);
    }
    {
        // A solver without the fluid: every object says so, naming itself.
        Harness h("  front: {type: surgeFront}\n  height: {type: columnHeight}\n"
                  "  probes: {type: pressureProbes, pressureProbes: {points: [0, 0]}}\n"
                  "  walls: {type: wallForces}\n  fluid: {type: fluidStatistics}\n");
        NoFluid m(h.context);
        for (auto& o : h.objects()) {
            try {
                o->check(h.state(m, 0.0, 0));
                ADD_FAILURE() << o->name() << " accepted a solver without fluid";
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find("function object '" + o->name() +
                                                     "' needs the FVP fluid"),
                          std::string::npos)
                    << e.what();
                EXPECT_EQ(e.location().keyPath, "functions." + o->name());
            }
        }
    }
}

// -- velocityProfile ------------------------------------------------------------------------------

TEST(FvpFunctionObjects, VelocityProfileAveragesTheFluidOfEachBin) {
    Particles ps;
    // Rows y = (j + 1/2) dl, j = 0..3, three particles each, u_x = j + 1 (+/- 0.5 in the row).
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i)
            ps.add(Vector((i + 0.5) * dl, (j + 0.5) * dl), ParticleType::Fluid, n0, 0.0,
                   Vector(j + 1.0 + 0.5 * (i - 1), 7.0));
    ps.add(Vector(0.5 * dl, 0.5 * dl), ParticleType::Wall, n0, 0.0,
           Vector(100.0, 0.0)); // not fluid
    ps.add(Vector(3.5 * dl, -0.5 * dl), ParticleType::Fluid, n0, 0.0, Vector(100.0, 0.0)); // below
    ps.add(Vector(3.5 * dl, 5.0 * dl), ParticleType::Fluid, n0, 0.0, Vector(100.0, 0.0));  // = max
    const auto& x = ps.set.get<Vector>(field::position);
    const auto& u = ps.set.get<Vector>(field::velocity);
    const auto u4 = VelocityProfile::profile(x, u, ps.type(), 1, 0, 0.0, 5.0 * dl, 5);
    ASSERT_EQ(u4.size(), 5u);
    for (int j = 0; j < 4; ++j)
        EXPECT_DOUBLE_EQ(u4[static_cast<std::size_t>(j)], j + 1.0) << "bin " << j;
    EXPECT_TRUE(std::isnan(u4[4])); // empty bin
    // The other component, two bins.
    const auto v = VelocityProfile::profile(x, u, ps.type(), 1, 1, 0.0, 4.0 * dl, 2);
    EXPECT_DOUBLE_EQ(v[0], 7.0);
    EXPECT_DOUBLE_EQ(v[1], 7.0);
    // Binned along x: columns i, each the mean over the rows, 2.5 + 0.5 (i - 1).
    const auto ux = VelocityProfile::profile(x, u, ps.type(), 0, 0, 0.0, 3.0 * dl, 3);
    for (int i = 0; i < 3; ++i)
        EXPECT_DOUBLE_EQ(ux[static_cast<std::size_t>(i)], 2.5 + 0.5 * (i - 1)) << "bin " << i;
}

// -- surfaceElevation -----------------------------------------------------------------------------

TEST(FvpFunctionObjects, SurfaceElevationIsTheTopCellOfTheBulkInTheBand) {
    Particles ps;
    column(ps, 20, 40);                                                    // top row at 39.5 dl
    ps.add(Vector(0.0005, 0.06), ParticleType::Fluid, 0.1 * n0);           // spray above: not bulk
    ps.add(Vector(0.0195, 0.07), ParticleType::Solid, n0);                 // not fluid
    ps.add(Vector(0.0105, 0.0425), ParticleType::Fluid, n0);               // a crest at 10.5 dl
    ps.add(Vector(0.0155, 0.0415), ParticleType::Fluid, 0.8 * n0 - 1e-12); // just not bulk
    auto eta = [&](double x, double band, double reference, double bulk = 0.8) {
        return SurfaceElevation::elevation(ps.x(), ps.type(), ps.n(), n0, bulk, x, band, dl,
                                           reference);
    };
    // Still water of depth 40 dl: the top particle at 39.5 dl plus dl/2.
    EXPECT_NEAR(eta(0.0, dl, 0.0), 0.04, 1e-15);
    EXPECT_NEAR(eta(0.0, dl, 0.04), 0.0, 1e-15); // above the still depth
    EXPECT_NEAR(eta(0.0195, dl, 0.04), 0.0, 1e-15);
    EXPECT_NEAR(eta(0.0155, dl, 0.04), 0.0, 1e-15);
    // The crest: in the band of x = 10.5 dl, not in that of 12.5 dl (2 dl away).
    EXPECT_NEAR(eta(0.0105, dl, 0.04), 0.003, 1e-15);
    EXPECT_NEAR(eta(0.0125, dl, 0.04), 0.0, 1e-15);
    EXPECT_NEAR(eta(0.0125, 2.5 * dl, 0.04), 0.003, 1e-15); // a wider band reaches it
    // A stricter bulk fraction drops the top row (0.9 n0) and the crest stays (n0).
    EXPECT_NEAR(eta(0.0, dl, 0.04, 0.95), -dl, 1e-15);
    EXPECT_NEAR(eta(0.0105, dl, 0.04, 0.95), 0.003, 1e-15);
    // Outside the fluid: NaN.
    EXPECT_TRUE(std::isnan(eta(0.5, dl, 0.0)));
    EXPECT_TRUE(std::isnan(eta(-0.002, dl, 0.0)));
}

TEST(FvpFunctionObjects, SurfaceElevationWritesOneColumnPerProbe) {
    Harness h("  eta: {type: surfaceElevation, surfaceElevation: {points: [0, 0.0195, 0.5], "
              "reference: 0.04}}\n"
              "  wide: {type: surfaceElevation, surfaceElevation: {points: [0.0005], band: "
              "0.003}}\n");
    ModelChoice choice;
    FakeFluid m(choice, h.context);
    damBreak(m); // 20 x 40 column, spray at x = 0.05 (not bulk), wall at x = -dl/2
    auto objects = h.objects();
    ASSERT_EQ(objects.size(), 2u);
    for (auto& o : objects)
        o->check(h.state(m, 0.0, 0));
    for (auto& o : objects)
        o->start(h.state(m, 0.0, 0));
    // One step later: the fluid column x <= 2 dl rose by 2 mm (a crest at the left wall).
    auto& x = m.fluid.set.get<Vector>(field::position);
    const auto& type = m.fluid.type();
    for (std::size_t i = 0; i < x.size(); ++i)
        if (type[i] == code(ParticleType::Fluid) && x[i].x() < 2.0 * dl)
            x[i].y() += 0.002;
    for (auto& o : objects)
        o->update(h.state(m, 0.01, 1));

    const std::string text = slurp(h.dat("eta", "surfaceElevation.dat"));
    EXPECT_NE(text.find("# surface elevation eta = max y + dl/2 - y_ref"), std::string::npos)
        << text;
    EXPECT_NE(text.find("|x - x_k| <= 0.001 m"), std::string::npos) << text; // 1 dl
    EXPECT_NE(text.find("y_ref = 0.04 m"), std::string::npos) << text;
    EXPECT_NE(text.find("eta_0 at x = 0, eta_1 at x = 0.0195, eta_2 at x = 0.5"), std::string::npos)
        << text;
    EXPECT_NE(text.find("eta_2 [m]"), std::string::npos) << text;
    const auto r = rows(h.dat("eta", "surfaceElevation.dat"));
    ASSERT_EQ(r.size(), 2u);
    ASSERT_EQ(r[0].size(), 4u); // time, eta_0, eta_1, eta_2
    EXPECT_NEAR(r[0][1], 0.0, 1e-12);
    EXPECT_NEAR(r[0][2], 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(r[0][3])); // no fluid at x = 0.5
    EXPECT_EQ(r[1][0], 0.01);
    EXPECT_NEAR(r[1][1], 0.002, 1e-12);
    EXPECT_NEAR(r[1][2], 0.0, 1e-12);

    const std::string wideText = slurp(h.dat("wide", "surfaceElevation.dat"));
    EXPECT_NE(wideText.find("|x - x_k| <= 0.003 m"), std::string::npos) << wideText;
    const auto w = rows(h.dat("wide", "surfaceElevation.dat"));
    ASSERT_EQ(w.size(), 2u);
    ASSERT_EQ(w[0].size(), 2u);
    EXPECT_NEAR(w[0][1], 0.04, 1e-12); // reference 0: the height above y = 0
    EXPECT_NEAR(w[1][1], 0.042, 1e-12);
}

TEST(FvpFunctionObjects, SurfaceElevationRefusesBadInput) {
    auto message = [](const std::string& functions) {
        try {
            const Harness h(functions);
            (void)h.objects();
        } catch (const Error& e) {
            return std::string(e.what()) + " | " + e.paragraph();
        }
        return std::string("no error");
    };
    EXPECT_NE(message("  e: {type: surfaceElevation, surfaceElevation: {}}\n")
                  .find("missing required entry 'points'"),
              std::string::npos);
    EXPECT_NE(message("  e: {type: surfaceElevation, surfaceElevation: {points: []}}\n")
                  .find("surfaceElevation 'e': no probe positions"),
              std::string::npos);
    EXPECT_NE(message("  e: {type: surfaceElevation, surfaceElevation: {points: [0], band: 0}}\n")
                  .find("'band' is out of range"),
              std::string::npos);
    EXPECT_NE(message("  e: {type: surfaceElevation, surfaceElevation: {points: [0], bulk: 1}}\n")
                  .find("unknown entry 'bulk'"),
              std::string::npos);
    // A solver without the fluid.
    Harness h("  e: {type: surfaceElevation, surfaceElevation: {points: [0]}}\n");
    NoFluid m(h.context);
    auto objects = h.objects();
    try {
        objects[0]->check(h.state(m, 0.0, 0));
        ADD_FAILURE() << "surfaceElevation accepted a solver without fluid";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("function object 'e' needs the FVP fluid"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace fvp::test
