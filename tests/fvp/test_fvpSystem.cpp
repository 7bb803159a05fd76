// The FVP engine without the driver (libfvp/solver): the symmetric assembly of the PPE and
// viscous systems on a hand-made neighbour list, the settings' defaults against METHOD.md and a
// misspelt word, and a tiny FvpSystem (a 10 x 10 water block in a tank, held by a plate that is
// pulled up at 2 m/s) advanced a few steps: finite, bitwise the same for 1 and 2 OpenMP threads,
// bitwise the same after a restart through a state file, and a fluid particle outside the
// domain stops the run naming the particle; particle shifting and the dynamic stabilizer in the
// step (off changes nothing, only fluid moves, equal and opposite corrections).
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"
#include "libfvp/registerFvpModels.hpp"
#include "libfvp/solver/FvpProvider.hpp"
#include "libfvp/solver/FvpSettings.hpp"
#include "libfvp/solver/FvpSolver.hpp"
#include "libfvp/solver/FvpSystem.hpp"
#include "libfvp/solver/SparseAssembly.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>

#include "ThreadCount.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fvp {
namespace {

constexpr double dl = 1.0e-3;

std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}

std::int32_t code(ParticleType t) {
    return static_cast<std::int32_t>(t);
}

// ---------------------------------------------------------------------------------------------
// (a) assembleSymmetric

/// Six points of a 3 x 2 lattice of spacing 1 with radius 1.5: every point sees its lattice and
/// diagonal neighbours (sqrt 2 < 1.5), not the ones two columns away.
///     3 4 5
///     0 1 2
struct HandMadeList {
    std::vector<Vector> x{Vector(0, 0), Vector(1, 0), Vector(2, 0),
                          Vector(0, 1), Vector(1, 1), Vector(2, 1)};
    CellList cells;
    NeighbourList list;
    HandMadeList() {
        cells.build(x, 1.5);
        list.build(cells, x, 1.5);
    }
    /// A symmetric pair coefficient, zero for the pair {0, 4} (a pair the assembly must skip).
    static double k(Label i, Label j) {
        if ((i == 0 && j == 4) || (i == 4 && j == 0))
            return 0.0;
        return 1.0 + static_cast<double>(std::min(i, j)) +
               0.25 * static_cast<double>(std::max(i, j));
    }
};

TEST(FvpSparseAssembly, HandMadeNeighbourListHasTheExpectedPairs) {
    const HandMadeList h;
    const std::vector<std::vector<Label>> expected{{1, 3, 4}, {0, 2, 3, 4, 5}, {1, 4, 5},
                                                   {0, 1, 4}, {0, 1, 2, 3, 5}, {1, 2, 4}};
    ASSERT_EQ(h.list.size(), 6);
    for (Label i = 0; i < 6; ++i) {
        const auto n = h.list.neighbours(i);
        EXPECT_EQ(std::vector<Label>(n.begin(), n.end()), expected[at(i)]) << "particle " << i;
    }
}

TEST(FvpSparseAssembly, MatrixIsSymmetricWithDirichletColumnsEliminated) {
    const HandMadeList h;
    const auto offsets = h.list.offsets();
    const auto indices = h.list.indices();
    std::vector<double> k(at(h.list.totalPairs()));
    for (Label i = 0; i < 6; ++i)
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q)
            k[at(q)] = HandMadeList::k(i, indices[at(q)]);
    const std::vector<double> diag{0.5, 0.25, 0.125, 8.0, 1.5, 0.75}; // diag[3]: not an unknown
    // Particle 3 is Dirichlet (a free-surface particle of the PPE, a wall of the viscous solve).
    const std::vector<std::uint8_t> unknown{1, 1, 1, 0, 1, 1};
    UnknownMap map;
    map.build(unknown);
    ASSERT_EQ(map.size(), 5);
    EXPECT_EQ(map.index(3), -1);
    EXPECT_EQ(map.index(4), 3);
    EXPECT_EQ(map.particle(3), 4);

    SparseMatrix A;
    assembleSymmetric(h.list, map, k, diag, A);
    ASSERT_EQ(A.rows(), 5);
    ASSERT_EQ(A.cols(), 5);
    EXPECT_TRUE(A.isCompressed());

    // The dense matrix by hand: A_ii = diag_i + sum_j k_ij (Dirichlet j included), A_ij = -k_ij
    // for unknown j; entries with k_ij = 0 are not stored.
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(5, 5);
    long stored = 0;
    for (int r = 0; r < 5; ++r) {
        const Label i = map.particle(r);
        double d = diag[at(i)];
        ++stored;
        for (const Label j : h.list.neighbours(i)) {
            const double kij = HandMadeList::k(i, j);
            d += kij;
            if (map.index(j) >= 0 && kij != 0.0) {
                expected(r, map.index(j)) = -kij;
                ++stored;
            }
        }
        expected(r, r) = d;
    }
    EXPECT_EQ(A.nonZeros(), stored);
    const Eigen::MatrixXd dense(A);
    EXPECT_EQ(dense, expected); // exact: the same sums in the same (ascending j) order
    EXPECT_EQ(dense, dense.transpose());
    // Hand values: particle 0 sees 1 (k = 1.25), 3 (k = 1.75, Dirichlet) and 4 (k = 0).
    EXPECT_EQ(dense(0, 0), 0.5 + 1.25 + 1.75);
    EXPECT_EQ(dense(0, 1), -1.25);
    EXPECT_EQ(dense(0, 3), 0.0); // the pair {0, 4} with k = 0
    // Particle 4 (row 3) keeps k_43 = 1 + 3 + 1 = 5 on its diagonal.
    EXPECT_EQ(dense(3, 3), 1.5 + HandMadeList::k(4, 0) + HandMadeList::k(4, 1) +
                               HandMadeList::k(4, 2) + HandMadeList::k(4, 3) +
                               HandMadeList::k(4, 5));

    // Inner indices ascending within every column, the diagonal stored in each.
    for (int c = 0; c < A.outerSize(); ++c) {
        const int* inner = A.innerIndexPtr();
        bool hasDiagonal = false;
        for (int p = A.outerIndexPtr()[c]; p < A.outerIndexPtr()[c + 1]; ++p) {
            if (p > A.outerIndexPtr()[c]) {
                EXPECT_LT(inner[p - 1], inner[p]) << "column " << c;
            }
            hasDiagonal |= inner[p] == c;
        }
        EXPECT_TRUE(hasDiagonal) << "column " << c;
    }
}

TEST(FvpSparseAssembly, AnyNumberingGivesThePermutedMatrixWithSortedColumns) {
    const HandMadeList h;
    std::vector<double> k;
    for (Label i = 0; i < 6; ++i)
        for (const Label j : h.list.neighbours(i))
            k.push_back(HandMadeList::k(i, j));
    const std::vector<double> diag{0.5, 0.25, 0.125, 8.0, 1.5, 0.75};
    const std::vector<std::uint8_t> unknown{1, 1, 1, 0, 1, 1};
    UnknownMap natural, permuted;
    natural.build(unknown);
    const std::vector<Label> order{5, 3, 1, 4, 0, 2}; // particle 3 is skipped: not an unknown
    permuted.build(unknown, order);
    ASSERT_EQ(permuted.size(), 5);
    EXPECT_EQ(permuted.particle(0), 5);
    EXPECT_EQ(permuted.particle(1), 1);
    EXPECT_EQ(permuted.index(3), -1);
    EXPECT_EQ(permuted.index(2), 4);
    SparseMatrix A, B;
    assembleSymmetric(h.list, natural, k, diag, A);
    assembleSymmetric(h.list, permuted, k, diag, B);
    ASSERT_EQ(B.nonZeros(), A.nonZeros());
    const Eigen::MatrixXd a(A), b(B);
    // B = P A P^T entry by entry, bitwise: the same sums in the same neighbour order.
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c)
            EXPECT_EQ(b(r, c),
                      a(natural.index(permuted.particle(r)), natural.index(permuted.particle(c))))
                << r << ", " << c;
    for (int c = 0; c < B.outerSize(); ++c)
        for (int p = B.outerIndexPtr()[c] + 1; p < B.outerIndexPtr()[c + 1]; ++p)
            EXPECT_LT(B.innerIndexPtr()[p - 1], B.innerIndexPtr()[p]) << "column " << c;
}

TEST(FvpSparseAssembly, ScatterAndSortGiveTheSameMatrixBitwise) {
    // A jittered cloud in band numbering (columns far from ascending in the particle order),
    // symmetric coefficients with zeros, a random quarter of Dirichlet particles.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3), unit(0.0, 1.0);
    std::vector<Vector> x;
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 12; ++j)
            x.emplace_back(i + jitter(rng), j + jitter(rng));
    CellList cells;
    cells.build(x, 3.1);
    NeighbourList list;
    list.build(cells, x, 3.1);
    const auto offsets = list.offsets();
    const auto indices = list.indices();
    const auto pairK = [](Label i, Label j) {
        const Label a = std::min(i, j), b = std::max(i, j);
        return (a + 2 * b) % 7 == 0
                   ? 0.0
                   : 1.0 / (1.0 + static_cast<double>(a) * 0.37 + static_cast<double>(b));
    };
    std::vector<double> k(at(list.totalPairs()));
    for (Label i = 0; i < list.size(); ++i)
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1]; ++q)
            k[at(q)] = pairK(i, indices[at(q)]);
    std::vector<double> diag(x.size());
    std::vector<std::uint8_t> unknown(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        diag[i] = unit(rng);
        unknown[i] = unit(rng) < 0.75 ? 1 : 0;
    }
    SpatialOrder order;
    order.compute(x, 3.1);
    UnknownMap map;
    map.build(unknown, order.order());
    SparseMatrix scattered, sorted;
    std::vector<int> scratch;
    assembleSymmetric(list, map, k, diag, scattered, scratch, AssemblyMethod::Scatter);
    assembleSymmetric(list, map, k, diag, sorted, scratch, AssemblyMethod::Sort);
    ASSERT_EQ(scattered.nonZeros(), sorted.nonZeros());
    ASSERT_GT(scattered.nonZeros(), 10 * map.size());
    const auto n = static_cast<std::size_t>(sorted.nonZeros());
    EXPECT_TRUE(std::equal(sorted.outerIndexPtr(), sorted.outerIndexPtr() + map.size() + 1,
                           scattered.outerIndexPtr()));
    EXPECT_TRUE(
        std::equal(sorted.innerIndexPtr(), sorted.innerIndexPtr() + n, scattered.innerIndexPtr()));
    EXPECT_EQ(std::memcmp(sorted.valuePtr(), scattered.valuePtr(), n * sizeof(double)), 0);

    // Coefficients that are not symmetric in their zeros are refused, not assembled wrongly.
    std::vector<double> skewed(k);
    bool skewedOne = false;
    for (Label i = 0; i < list.size() && !skewedOne; ++i)
        for (Label q = offsets[at(i)]; q < offsets[at(i) + 1] && !skewedOne; ++q)
            if (k[at(q)] == 0.0 && map.index(i) >= 0 && map.index(indices[at(q)]) >= 0) {
                skewed[at(q)] = 1.0; // one direction of a pair between two unknowns only
                skewedOne = true;
            }
    ASSERT_TRUE(skewedOne);
    EXPECT_THROW(assembleSymmetric(list, map, skewed, diag, scattered, scratch), InternalError);
}

TEST(FvpSparseAssembly, SpatialOrderCutsBandsAcrossTheLongestExtent) {
    // A 4 x 12 lattice (spacing 1) stored column by column, x slowest: the y extent is the
    // longest, so the bands of width 1 are rows of constant y, the rows in ascending y.
    std::vector<Vector> x;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 12; ++j)
            x.emplace_back(i + 0.01 * j, j + 0.02 * i);
    SpatialOrder order;
    const auto o = order.compute(x, 1.0);
    ASSERT_EQ(o.size(), x.size());
    std::vector<int> seen(x.size(), 0);
    for (const Label i : o)
        ++seen[at(i)];
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 48); // a permutation
    for (std::size_t q = 1; q < o.size(); ++q) {
        const Vector& a = x[at(o[q - 1])];
        const Vector& b = x[at(o[q])];
        EXPECT_LE(std::floor(a.y()), std::floor(b.y())) << q; // band by band along y
        if (std::floor(a.y()) == std::floor(b.y())) {
            EXPECT_LT(a.x(), b.x()) << q; // across the band in x
        }
    }
    // The same lattice transposed (x the longest extent): bands of constant x.
    for (Vector& p : x)
        p = Vector(p.y(), p.x());
    const auto t = order.compute(x, 1.0);
    for (std::size_t q = 1; q < t.size(); ++q)
        EXPECT_LE(std::floor(x[at(t[q - 1])].x()), std::floor(x[at(t[q])].x())) << q;
    // The first half of the order is the lower half of the long axis: one straight cut.
    for (std::size_t q = 0; q < 24; ++q)
        EXPECT_LT(x[at(t[q])].x(), 6.0) << q;
}

TEST(FvpSparseAssembly, SpatialOrderStaysCoarseForWidelySpreadPoints) {
    // Two points 1e6 band widths apart: at most 2 N + 1000 cells, not 1e6 (no allocation storm,
    // no CellList refusal).
    const std::vector<Vector> x{Vector(0, 0), Vector(1e6, 0), Vector(5e5, 1e6)};
    SpatialOrder order;
    const auto o = order.compute(x, 1.0);
    ASSERT_EQ(o.size(), 3u);
    EXPECT_EQ(o[0] + o[1] + o[2], 3);
}

TEST(FvpSparseAssembly, NoUnknownsGiveAnEmptyMatrix) {
    const HandMadeList h;
    const std::vector<double> k(at(h.list.totalPairs()), 1.0);
    const std::vector<double> diag(6, 1.0);
    UnknownMap map;
    map.build(std::vector<std::uint8_t>(6, 0));
    SparseMatrix A;
    assembleSymmetric(h.list, map, k, diag, A);
    EXPECT_EQ(A.rows(), 0);
    EXPECT_EQ(A.nonZeros(), 0);
}

// ---------------------------------------------------------------------------------------------
// (b) FvpSettings

FvpSettings settingsFrom(const std::string& properties, const std::string& schemes = "{}",
                         const std::string& solution = "{}") {
    registerCoreModels();
    registerFvpModels();
    return FvpSettings::fromValues(FvpSettings::propertiesSchema().read(Dictionary::fromString(
                                       properties, "constant/fvpProperties.yaml")),
                                   FvpSettings::schemesSchema().read(
                                       Dictionary::fromString(schemes, "system/fvpSchemes.yaml")),
                                   FvpSettings::solutionSchema().read(Dictionary::fromString(
                                       solution, "system/fvpSolution.yaml")));
}

TEST(FvpSettings, DefaultsAreThoseOfMethod) {
    const FvpSettings s = settingsFrom("{}");
    // METHOD §13.1
    EXPECT_EQ(s.density, 1000.0);
    EXPECT_EQ(s.viscosity, 1.0e-3);
    EXPECT_EQ(s.gravity, Vector(0.0, -9.81));
    EXPECT_TRUE(s.motions.empty());
    EXPECT_FALSE(s.hasDomain);
    // METHOD §2, §3, §4, §5.1, §6, §12
    EXPECT_EQ(s.kernel.type, "fvpAsin");
    const auto kernel = KernelFactory::instance().create(s.kernel, dl);
    EXPECT_NEAR(kernel->cutoff(), 3.1 * dl, 1e-15);
    EXPECT_EQ(s.pressureGradient, GradientForm::Pmin);
    EXPECT_EQ(s.laplacianNormalisation, LaplacianNormalisation::Paper);
    EXPECT_EQ(s.ppeSource, PpeSource::DivProj);
    EXPECT_TRUE(s.clipNegative);
    EXPECT_EQ(s.compressibility, 0.0);
    EXPECT_EQ(s.beta, 0.97);
    EXPECT_FALSE(s.hasSurfaceKernel);
    EXPECT_EQ(s.nCorrectors, 3);
    EXPECT_EQ(s.viscosityTreatment, ViscosityTreatment::Implicit);
    EXPECT_FALSE(s.dummyPressure);
    EXPECT_TRUE(s.collision);
    EXPECT_EQ(s.collisionDistance, 0.5);
    EXPECT_EQ(s.collisionRestitution, 0.2);
    // METHOD §12 options, off.
    EXPECT_EQ(s.shifting.type, Shifting::Off);
    EXPECT_EQ(s.shifting.coefficient, 2.0);
    EXPECT_EQ(s.shifting.maxShift, 0.2);
    EXPECT_FALSE(s.shifting.velocityCorrection);
    EXPECT_FALSE(s.dynamicStabilizer.enabled);
    EXPECT_EQ(s.dynamicStabilizer.distance, 1.0);
    EXPECT_EQ(s.courant, 0.2);
    EXPECT_EQ(s.recoverySteps, 20);
    EXPECT_EQ(s.advectionLimit, 0.0);
    // METHOD §4.1: ICCG to 1e-9 relative residual, at most 2000 iterations.
    EXPECT_EQ(s.pressureSolver.type, "iccg");
    // The viscous solver is the one default that is not METHOD's (ICCG): Jacobi-CG to the same
    // tolerance, chosen by measurement (docs/performance.md, "Viscous solver").
    EXPECT_EQ(s.viscousSolver.type, "jacobiCG");
    EXPECT_EQ(LinearSolverFactory::instance().create(s.pressureSolver)->tolerance(), 1.0e-9);
    EXPECT_EQ(linear::SolverControls::read(s.pressureSolver, true).maxIterations, 2000);
}

TEST(FvpSettings, ViscousDefaultIsJacobiCgToTheSameToleranceAsThePressure) {
    // METHOD §4.3 says ICCG to 1e-10; the default is Jacobi-CG to 1e-9 (a model's default
    // coefficients are its own, the same for every system), which docs/performance.md
    // measures against ICCG; FvpSettings.hpp and docs/reference.md say so.
    const FvpSettings s = settingsFrom("{}");
    const auto solver = LinearSolverFactory::instance().create(s.viscousSolver);
    EXPECT_EQ(solver->name(), "jacobiCG");
    EXPECT_EQ(solver->tolerance(), 1.0e-9);
    // METHOD's choice is one block away.
    const FvpSettings m =
        settingsFrom("{}", "{}", "viscous: { type: iccg, iccg: { tolerance: 1e-10 } }\n");
    EXPECT_EQ(LinearSolverFactory::instance().create(m.viscousSolver)->tolerance(), 1.0e-10);
}

TEST(FvpSettings, TheTutorialsWrittenOutDefaultsAreTheDefaults) {
    // tutorials/fvp/hydrostaticTank/system/fvpSchemes.yaml writes the defaults out.
    const FvpSettings d = settingsFrom("{}");
    const FvpSettings s = settingsFrom(
        "{}",
        "kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1 } }\npressureGradient: pmin\n"
        "laplacianNormalisation: paper\nnCorrectors: 3\nppe: { source: div_proj, clipNegative: "
        "true }\nfreeSurface: { beta: 0.97 }\nviscosity: implicit\ncollision: { enabled: true, "
        "distance: 0.5, restitution: 0.2 }\ntimeStep: { courant: 0.2, recoverySteps: 20 }\n",
        "pressure: { type: iccg, iccg: { tolerance: 1.0e-9, maxIterations: 2000 } }\n"
        "viscous:  { type: iccg, iccg: { tolerance: 1.0e-10 } }\n");
    EXPECT_EQ(s.pressureGradient, d.pressureGradient);
    EXPECT_EQ(s.ppeSource, d.ppeSource);
    EXPECT_EQ(s.beta, d.beta);
    EXPECT_EQ(s.nCorrectors, d.nCorrectors);
    EXPECT_EQ(s.courant, d.courant);
    EXPECT_EQ(KernelFactory::instance().create(s.kernel, dl)->cutoff(),
              KernelFactory::instance().create(d.kernel, dl)->cutoff());
    EXPECT_EQ(LinearSolverFactory::instance().create(s.viscousSolver)->tolerance(), 1.0e-10);
}

TEST(FvpSettings, MotionAndDomainAreRead) {
    const FvpSettings s = settingsFrom(
        "motion:\n  plate: { type: translate, translate: { startTime: 0, velocity: [0, 2] } }\n"
        "domain: { min: [-0.004, -0.004], max: [0.264, 0.26] }\n");
    ASSERT_EQ(s.motions.size(), 1u);
    EXPECT_EQ(s.motions[0].instanceName, "plate");
    EXPECT_EQ(s.motions[0].type, "translate");
    EXPECT_TRUE(s.hasDomain);
    EXPECT_EQ(s.domainMin, Vector(-0.004, -0.004));
    EXPECT_EQ(s.domainMax, Vector(0.264, 0.26));
}

std::string inputErrorOf(const std::string& properties, const std::string& schemes) {
    try {
        settingsFrom(properties, schemes);
    } catch (const InputError& e) {
        return e.paragraph();
    }
    return {};
}

TEST(FvpSettings, ABadWordIsAnErrorWithDidYouMean) {
    const std::string e = inputErrorOf("{}", "ppe: { source: divproj }\n");
    EXPECT_NE(e.find("'divproj' is not a valid value of 'source'"), std::string::npos) << e;
    EXPECT_NE(e.find("Did you mean 'div_proj'?"), std::string::npos) << e;
    EXPECT_NE(e.find("system/fvpSchemes.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find("ppe.source"), std::string::npos) << e;
    EXPECT_NE(e.find("div_paper"), std::string::npos) << e; // the valid values are listed

    // The enum parser itself (used by fromValues) says the same.
    try {
        parsePpeSource("divproj");
        ADD_FAILURE() << "parsePpeSource accepted 'divproj'";
    } catch (const Error& err) {
        EXPECT_NE(std::string(err.what()).find("Did you mean 'div_proj'?"), std::string::npos)
            << err.what();
    }
    EXPECT_EQ(parsePpeSource("hs_ecs"), PpeSource::HsEcs);
    EXPECT_STREQ(toString(PpeSource::DivProj), "div_proj");

    const std::string v = inputErrorOf("{}", "viscosity: implict\n");
    EXPECT_NE(v.find("Did you mean 'implicit'?"), std::string::npos) << v;
    const std::string d = inputErrorOf("domain: { min: [0, 0] }\n", "{}");
    EXPECT_NE(d.find("the domain needs both min and max ('max' is missing)"), std::string::npos)
        << d;
}

// ---------------------------------------------------------------------------------------------
// (c), (d) a tiny FvpSystem

/// A 10 x 10 water block (dl = 1 mm) in a tank 0.02 m x 0.012 m, held by a plate at x = 0.01 m
/// that stands on the floor up to 0.012 m. The domain ends 0.5 mm above the plate's top row, so
/// the plate's upper particles leave it (and are removed) within the first steps.
const char* const tinyScene = "generators:\n"
                              "  water:\n    type: fluidBlock\n"
                              "    fluidBlock: { min: [0, 0], max: [0.01, 0.01] }\n"
                              "  tank:\n    type: tank\n"
                              "    tank: { min: [0, 0], max: [0.02, 0.012] }\n"
                              "  plate:\n    type: plate\n"
                              "    plate: { x: 0.01, bottom: 0, top: 0.012 }\n";

const char* const plateMotion =
    "motion:\n  plate: { type: translate, translate: { startTime: 0, velocity: [0, 2] } }\n";

std::filesystem::path tempFile(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           fmt::format("fvpSystem_{}_{}_{}.fvp", name, ::getpid(),
                       ::testing::UnitTest::GetInstance()->random_seed());
}

/// The initial state file of a scene (particleGenDict YAML) as particleGen would write it, read
/// back.
StateReader sceneState(const char* yaml, const Vector& domainMin, const Vector& domainMax) {
    registerCoreModels();
    registerFvpModels();
    ParameterSchema schema("particleGenDict");
    schema.modelMap("generators", "particleGenerator");
    const ParameterValues p = schema.read(Dictionary::fromString(yaml, "particleGenDict.yaml"));
    Scene scene;
    scene.spacing = dl;
    scene.domain.min = domainMin;
    scene.domain.max = domainMax;
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    StateWriter w;
    writeInitialParticles(scene, w);
    const auto file = tempFile("initial");
    w.write(file);
    StateReader r = StateReader::read(file);
    std::filesystem::remove(file);
    return r;
}

/// The initial state file of the tiny scene.
StateReader tinyState() {
    return sceneState(tinyScene, Vector(-0.004, -0.004), Vector(0.024, 0.0120));
}

/// The fluid of the tiny scene as the solver reads it.
FluidState tinyFluid() {
    return readFluidState(tinyState());
}

/// The state file of `system` as a restart reads it (written to a temporary file, read back).
StateReader writtenState(const FvpSystem& system, const std::string& name) {
    const auto file = tempFile(name);
    {
        StateWriter w;
        system.writeState(w);
        w.write(file);
    }
    StateReader r = StateReader::read(file);
    std::filesystem::remove(file);
    return r;
}

constexpr double maxDeltaT = 1.0e-4;

/// Everything a step changes, for bitwise comparison.
struct Snapshot {
    std::vector<Vector> x, u;
    std::vector<double> p, n;
    std::vector<std::int32_t> type, surface;
    double t = 0.0, nextDt = 0.0;
    std::vector<BoundaryForce> forces;

    static Snapshot of(const FvpSystem& s, double t) {
        const ParticleSet& ps = s.particles();
        Snapshot r;
        r.x = ps.get<Vector>(field::position);
        r.u = ps.get<Vector>(field::velocity);
        r.p = ps.get<double>(field::pressure);
        r.n = ps.get<double>(fvpField::numberDensity);
        r.type = ps.get<std::int32_t>(field::type);
        r.surface = ps.get<std::int32_t>(fvpField::freeSurface);
        r.t = t;
        r.nextDt = s.maxDeltaT(t);
        r.forces.assign(s.boundaryForces().begin(), s.boundaryForces().end());
        return r;
    }
};

template <class T> bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectBitwiseEqual(const Snapshot& a, const Snapshot& b, const std::string& what) {
    EXPECT_TRUE(bitwiseEqual(a.x, b.x)) << what << ": positions differ";
    EXPECT_TRUE(bitwiseEqual(a.u, b.u)) << what << ": velocities differ";
    EXPECT_TRUE(bitwiseEqual(a.p, b.p)) << what << ": pressures differ";
    EXPECT_TRUE(bitwiseEqual(a.n, b.n)) << what << ": number densities differ";
    EXPECT_TRUE(bitwiseEqual(a.type, b.type)) << what << ": types differ";
    EXPECT_TRUE(bitwiseEqual(a.surface, b.surface)) << what << ": free-surface flags differ";
    EXPECT_EQ(std::memcmp(&a.t, &b.t, sizeof(double)), 0) << what << ": times differ";
    EXPECT_EQ(std::memcmp(&a.nextDt, &b.nextDt, sizeof(double)), 0)
        << what << ": next steps differ";
    ASSERT_EQ(a.forces.size(), b.forces.size()) << what;
    for (std::size_t g = 0; g < a.forces.size(); ++g) {
        EXPECT_EQ(a.forces[g].pressure, b.forces[g].pressure) << what << ": group " << g;
        EXPECT_EQ(a.forces[g].viscous, b.forces[g].viscous) << what << ": group " << g;
    }
}

/// Advance `steps` steps from t as the driver does (dt = the system's next step), return t.
double run(FvpSystem& s, double t, long firstStep, long steps) {
    for (long k = 0; k < steps; ++k) {
        const double dt = s.maxDeltaT(t);
        s.advance(t, dt, firstStep + k);
        t += dt;
    }
    return t;
}

using test::ThreadCount;

constexpr long nSteps = 6;

Snapshot runTiny(int threads, long steps = nSteps, const std::string& schemes = "{}") {
    const ThreadCount tc(threads);
    // A fresh start as the driver makes it: particles and controller from the initial file.
    const StateReader initial = tinyState();
    FvpSystem s(settingsFrom(plateMotion, schemes), readFluidState(initial), maxDeltaT);
    s.readState(initial, maxDeltaT);
    const double t = run(s, 0.0, 1, steps);
    return Snapshot::of(s, t);
}

TEST(FvpSystem, TinyDamBreakAdvancesWithoutNaN) {
    registerCoreModels();
    registerFvpModels();
    const ThreadCount tc(1); // a parallel region costs milliseconds on a loaded machine
    const StateReader initial = tinyState();
    FluidState fluid = readFluidState(initial);
    EXPECT_EQ(fluid.spacing, dl);
    EXPECT_TRUE(fluid.hasDomain);
    ASSERT_EQ(fluid.groups,
              (std::vector<std::string>{"tank.floor", "tank.left", "tank.right", "plate"}));
    const Label total = fluid.particles.size();
    FvpSystem s(settingsFrom(plateMotion), std::move(fluid), maxDeltaT);
    EXPECT_EQ(s.size(), total);
    s.readState(initial, maxDeltaT);
    double t = 0.0;
    for (long step = 1; step <= nSteps; ++step) {
        const double dt = s.maxDeltaT(t);
        ASSERT_GT(dt, 0.0);
        ASSERT_LE(dt, maxDeltaT);
        s.advance(t, dt, step);
        t += dt;
        const FvpStepReport& r = s.lastStep();
        EXPECT_EQ(r.pressureIterations.size(), 3u) << "step " << step; // 3 PISO correctors
        EXPECT_GT(r.unknowns, 0) << "step " << step;
        EXPECT_TRUE(std::isfinite(r.courant)) << "step " << step;
    }
    const ParticleSet& p = s.particles();
    const auto& x = p.get<Vector>(field::position);
    const auto& u = p.get<Vector>(field::velocity);
    const auto& pr = p.get<double>(field::pressure);
    const auto& type = p.get<std::int32_t>(field::type);
    Label fluidCount = 0, inactive = 0;
    double maxPressure = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_TRUE(x[i].allFinite()) << "particle " << i;
        ASSERT_TRUE(u[i].allFinite()) << "particle " << i;
        ASSERT_TRUE(std::isfinite(pr[i])) << "particle " << i;
        EXPECT_GE(pr[i], 0.0) << "particle " << i; // clipped
        fluidCount += type[i] == code(ParticleType::Fluid) ? 1 : 0;
        inactive += type[i] == code(ParticleType::Inactive) ? 1 : 0;
        if (type[i] == code(ParticleType::Fluid))
            maxPressure = std::max(maxPressure, pr[i]);
    }
    EXPECT_EQ(fluidCount, 100);
    // The plate's top rows (3 columns) left the domain at y = 0.012 and were removed.
    EXPECT_GT(inactive, 0);
    EXPECT_EQ(inactive % 3, 0);
    // Roughly hydrostatic under 1 cm of water (rho g h = 98 Pa), not wild.
    EXPECT_GT(maxPressure, 20.0);
    EXPECT_LT(maxPressure, 1000.0);
    // The plate moved up by 2 m/s * t.
    const auto& g = p.get<std::int32_t>(fvpField::group);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (g[i] == 3 && type[i] == code(ParticleType::Plate)) {
            EXPECT_NEAR(x[i].x(), 0.0105, 1e-12);
            EXPECT_NEAR(std::remainder(x[i].y() - 2.0 * t - 0.5 * dl, dl), 0.0, 1e-9);
        }
}

TEST(FvpSystem, OneAndTwoThreadsAreBitwiseIdentical) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    const Snapshot one = runTiny(1);
    const Snapshot two = runTiny(2);
    expectBitwiseEqual(one, two, "1 vs 2 threads");
}

TEST(FvpSystem, RestartContinuesBitwiseIdentically) {
    registerCoreModels();
    registerFvpModels();
    const Snapshot straight = runTiny(1);

    const ThreadCount tc(1);
    const FvpSettings settings = settingsFrom(plateMotion);
    const StateReader initial = tinyState();
    FvpSystem first(settings, readFluidState(initial), maxDeltaT);
    first.readState(initial, maxDeltaT);
    const long half = nSteps / 2;
    const double tHalf = run(first, 0.0, 1, half);

    const StateReader r = writtenState(first, "restart");
    EXPECT_TRUE(r.has("fvp.timeStep.deltaT"));
    EXPECT_TRUE(r.has("particles/pressureGuess"));
    FvpSystem second(settings, readFluidState(r), maxDeltaT);
    second.readState(r, maxDeltaT);
    EXPECT_EQ(second.maxDeltaT(tHalf), first.maxDeltaT(tHalf));
    const double t2 = run(second, tHalf, half + 1, nSteps - half);
    expectBitwiseEqual(straight, Snapshot::of(second, t2), "restart vs straight run");

    // The interrupted system itself continues identically too (writeState changes nothing).
    const double t1 = run(first, tHalf, half + 1, nSteps - half);
    expectBitwiseEqual(straight, Snapshot::of(first, t1), "written vs straight run");
}

/// The tiny fluid with its state's particles.lattice entry set to `lattice` ("": none).
FluidState tinyFluidOn(const std::string& lattice) {
    FluidState f = tinyFluid();
    f.lattice = lattice;
    return f;
}

TEST(FvpSystem, ParticlesOnAnotherLatticeThanTheKernelsAreAnInputError) {
    // particleGen writes the lattice it used; a kernel whose n0 is the other lattice's would see
    // every particle compressed or expanded by a few per cent.
    EXPECT_EQ(tinyFluid().lattice, "square");
    const std::string triangular = "kernel: { type: fvpAsin, fvpAsin: { lattice: triangular } }\n";
    const auto message = [](const std::string& schemes, FluidState fluid) {
        try {
            FvpSystem s(settingsFrom(plateMotion, schemes), std::move(fluid), maxDeltaT);
        } catch (const InputError& e) {
            return e.paragraph();
        }
        return std::string();
    };
    const std::string m = message(triangular, tinyFluid());
    EXPECT_NE(m.find("the initial particles are on the square lattice"), std::string::npos) << m;
    EXPECT_NE(m.find("lattice: square"), std::string::npos) << m;
    const std::string t = message("{}", tinyFluidOn("triangular"));
    EXPECT_NE(t.find("lattice: triangular"), std::string::npos) << t;
    EXPECT_EQ(message(triangular, tinyFluidOn("triangular")), "");
    EXPECT_EQ(message(triangular, tinyFluidOn("")), ""); // a state without the entry
    EXPECT_EQ(message("{}", tinyFluid()), "");
    // The entry survives the solver's own state (restarts keep the check).
    FvpSystem s(settingsFrom(plateMotion, triangular), tinyFluidOn("triangular"), maxDeltaT);
    EXPECT_EQ(readFluidState(writtenState(s, "lattice")).lattice, "triangular");
}

TEST(FvpSystem, SurfaceKernelOnAnotherLatticeIsAnInputError) {
    // Both kernels measure n against the same initial particles: their lattices must agree.
    const std::string schemes =
        "kernel: { type: fvpAsin, fvpAsin: { lattice: triangular } }\n"
        "freeSurface: { kernel: { type: fvpAsin, fvpAsin: { reOverDl: 2.1 } } }\n";
    try {
        FvpSystem s(settingsFrom(plateMotion, schemes), tinyFluidOn(""), maxDeltaT);
        ADD_FAILURE() << "no error for kernels on different lattices";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("lattice (square) is not the scheme kernel's (triangular)"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("same 'lattice'"), std::string::npos) << m;
    }
    const std::string same = "kernel: { type: fvpAsin, fvpAsin: { lattice: triangular } }\n"
                             "freeSurface: { kernel: { type: fvpAsin, fvpAsin: { reOverDl: 2.1, "
                             "lattice: triangular } } }\n";
    EXPECT_NO_THROW(FvpSystem(settingsFrom(plateMotion, same), tinyFluidOn(""), maxDeltaT));
}

/// The tiny fluid with its last `count` fluid particles (top right of the block) put above the
/// domain's top (0.012 m); their indices.
std::vector<Label> pushFluidOut(FluidState& fluid, int count) {
    auto& type = fluid.particles.get<std::int32_t>(field::type);
    auto& x = fluid.particles.get<Vector>(field::position);
    std::vector<Label> victims;
    for (std::size_t i = type.size(); i-- > 0 && static_cast<int>(victims.size()) < count;)
        if (type[i] == code(ParticleType::Fluid)) {
            x[i] = Vector(0.001 * static_cast<double>(victims.size() + 1), 0.02);
            victims.push_back(static_cast<Label>(i));
        }
    return victims;
}

Label countType(const FvpSystem& s, ParticleType t) {
    const auto& type = s.particles().get<std::int32_t>(field::type);
    return static_cast<Label>(std::count(type.begin(), type.end(), code(t)));
}

TEST(FvpSystem, FluidOutsideTheDomainStopsTheRunWhenAskedNamingTheParticle) {
    registerCoreModels();
    registerFvpModels();
    FluidState fluid = tinyFluid();
    const Label victim = pushFluidOut(fluid, 1).at(0);
    FvpSystem s(settingsFrom(std::string(plateMotion) + "leavingDomain: { fluid: stop }\n"),
                std::move(fluid), maxDeltaT);
    try {
        s.advance(0.0, s.maxDeltaT(0.0), 1);
        ADD_FAILURE() << "no error for a fluid particle outside the domain";
    } catch (const NumericalError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find(fmt::format("particle {} left the domain", victim)), std::string::npos)
            << m;
        EXPECT_NE(m.find(fmt::format("fluid particle {}", victim)), std::string::npos) << m;
        EXPECT_NE(m.find("enlarge the domain"), std::string::npos) << m;
        EXPECT_NE(m.find("leavingDomain: { fluid: remove }"), std::string::npos) << m;
    }
}

TEST(FvpSystem, FluidOutsideTheDomainBecomesInactiveCountedInTheReportAndTheState) {
    registerCoreModels();
    registerFvpModels();
    const ThreadCount tc(1);
    FluidState fluid = tinyFluid();
    const Label victim = pushFluidOut(fluid, 1).at(0);
    const FvpSettings settings = settingsFrom(plateMotion); // leavingDomain: the default, remove
    FvpSystem s(settings, std::move(fluid), maxDeltaT);
    const Label fluidBefore = countType(s, ParticleType::Fluid);
    double t = 0.0;
    const double dt = s.maxDeltaT(t);
    s.advance(t, dt, 1);
    t += dt;
    EXPECT_EQ(s.particles().get<std::int32_t>(field::type)[at(victim)],
              code(ParticleType::Inactive));
    EXPECT_EQ(s.particles().get<Vector>(field::velocity)[at(victim)], Vector::Zero());
    EXPECT_EQ(countType(s, ParticleType::Fluid), fluidBefore - 1);
    EXPECT_EQ(s.lastStep().removed, 1);
    EXPECT_EQ(s.lastStep().removedTotal, 1);
    EXPECT_NE(
        formatStepReport(s.lastStep()).find("left the domain 1 (total 1, last at (0.001, 0.02))"),
        std::string::npos)
        << formatStepReport(s.lastStep());

    // The next step removes nothing more, the total stays, also through a restart.
    s.advance(t, s.maxDeltaT(t), 2);
    t += s.lastStep().deltaT;
    EXPECT_EQ(s.lastStep().removed, 0);
    EXPECT_EQ(s.lastStep().removedTotal, 1);
    const StateReader r = writtenState(s, "removed");
    EXPECT_EQ(r.getInt("fvp.removedFluid"), 1);
    FvpSystem restarted(settings, readFluidState(r), maxDeltaT);
    restarted.readState(r, maxDeltaT);
    restarted.advance(t, restarted.maxDeltaT(t), 3);
    EXPECT_EQ(restarted.lastStep().removedTotal, 1);
    EXPECT_EQ(countType(restarted, ParticleType::Fluid), fluidBefore - 1);
    EXPECT_NE(formatStepReport(restarted.lastStep()).find("left the domain 0 (total 1)"),
              std::string::npos)
        << formatStepReport(restarted.lastStep());
}

TEST(FvpSystem, RemovingMoreThanMaxFractionOfTheFluidIsANumericalError) {
    registerCoreModels();
    registerFvpModels();
    FluidState fluid = tinyFluid();
    const auto& type = fluid.particles.get<std::int32_t>(field::type);
    const auto nFluid = std::count(type.begin(), type.end(), code(ParticleType::Fluid));
    pushFluidOut(fluid, 2);
    // Two of the fluid particles gone: allowed at 2/n, an error just below it.
    const double fraction = 2.0 / static_cast<double>(nFluid);
    const auto withFraction = [&](double f) {
        return settingsFrom(std::string(plateMotion) +
                            fmt::format("leavingDomain: {{ maxFraction: {:.17g} }}\n", f));
    };
    {
        FluidState copy = fluid;
        FvpSystem s(withFraction(fraction), std::move(copy), maxDeltaT);
        EXPECT_NO_THROW(s.advance(0.0, s.maxDeltaT(0.0), 1));
        EXPECT_EQ(s.lastStep().removed, 2);
    }
    FvpSystem s(withFraction(0.99 * fraction), std::move(fluid), maxDeltaT);
    try {
        s.advance(0.0, s.maxDeltaT(0.0), 1);
        ADD_FAILURE() << "no error for more fluid removed than maxFraction";
    } catch (const NumericalError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find(fmt::format("2 fluid particles ({:.3g} % of the fluid) have left the "
                                     "domain, more than leavingDomain.maxFraction",
                                     100.0 * fraction)),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("raise the walls"), std::string::npos) << m;
    }
}

TEST(FvpSystem, APressureSystemWithoutFreeSurfaceIsANumericalErrorNamingTheCause) {
    // Water filling a closed box: no particle has n_i < beta n0, nothing fixes the pressure's
    // constant. With compressibility the same box runs.
    const char* const closedBox = "generators:\n"
                                  "  water:\n    type: fluidBlock\n"
                                  "    fluidBlock: { min: [0, 0], max: [0.01, 0.01] }\n"
                                  "  box:\n    type: tank\n"
                                  "    tank: { min: [0, 0], max: [0.01, 0.01], walls: [floor, "
                                  "left, right, top] }\n";
    const StateReader state = sceneState(closedBox, Vector(-0.004, -0.004), Vector(0.014, 0.014));
    {
        FvpSystem s(settingsFrom("{}"), readFluidState(state), maxDeltaT);
        try {
            s.advance(0.0, s.maxDeltaT(0.0), 1);
            ADD_FAILURE() << "no error for a pressure system without a free surface";
        } catch (const NumericalError& e) {
            const std::string m = e.paragraph();
            EXPECT_NE(m.find("no particle of the pressure system is on the free surface in PISO "
                             "corrector 1"),
                      std::string::npos)
                << m;
            EXPECT_NE(m.find("ppe.compressibility > 0"), std::string::npos) << m;
            EXPECT_EQ(e.step(), 1);
        }
    }
    FvpSystem s(settingsFrom("{}", "ppe: { compressibility: 1.0e-6 }\n"), readFluidState(state),
                maxDeltaT);
    EXPECT_NO_THROW(s.advance(0.0, s.maxDeltaT(0.0), 1));
    EXPECT_EQ(s.lastStep().surfaceParticles, 0);
}

TEST(FvpSystem, ANonFiniteVelocityIsANumericalErrorNamingTheParticleStepAndTime) {
    registerCoreModels();
    registerFvpModels();
    FluidState fluid = tinyFluid();
    const auto& type = fluid.particles.get<std::int32_t>(field::type);
    auto& u = fluid.particles.get<Vector>(field::velocity);
    Label victim = -1;
    for (std::size_t i = 0; i < type.size() && victim < 0; ++i)
        if (type[i] == code(ParticleType::Fluid))
            victim = static_cast<Label>(i);
    ASSERT_GE(victim, 0);
    u[at(victim)] = Vector(std::numeric_limits<double>::quiet_NaN(), 0.0);
    FvpSystem s(settingsFrom(plateMotion), std::move(fluid), maxDeltaT);
    const double dt = s.maxDeltaT(0.0);
    try {
        s.advance(0.0, dt, 7);
        ADD_FAILURE() << "no error for a NaN velocity";
    } catch (const NumericalError& e) {
        EXPECT_EQ(e.step(), 7);
        EXPECT_EQ(e.time(), dt);
        // The provisional positions of the first corrector show the NaN before any solve sees
        // it: the error names that particle.
        const std::string m = e.paragraph();
        EXPECT_NE(m.find(fmt::format("particle {} has a non-finite position or velocity", victim)),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find(fmt::format("fluid particle {}", victim)), std::string::npos) << m;
        EXPECT_NE(m.find("step 7, time"), std::string::npos) << m;
    }
}

TEST(FvpSystem, UnknownMotionGroupIsAnInputError) {
    registerCoreModels();
    registerFvpModels();
    try {
        FvpSystem s(settingsFrom("motion:\n  plat: { type: translate, translate: { velocity: "
                                 "[0, 2] } }\n"),
                    tinyFluid(), maxDeltaT);
        ADD_FAILURE() << "no error for a motion of an unknown group";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("motion 'plat' names no boundary group"), std::string::npos) << m;
        EXPECT_NE(m.find("Did you mean 'plate'?"), std::string::npos) << m;
    }
}

TEST(FvpSystem, ASpacingTheKernelCannotRepresentIsAnIoError) {
    // fuzzStateReader: a state with particles.spacing = 1e-300 made the kernel's lattice sum
    // underflow to n0 = 0, an InternalError instead of a report on the file.
    registerCoreModels();
    registerFvpModels();
    for (const double spacing : {0.0, -1e-3, 1e-300, 1e300, std::nan("")}) {
        FluidState fluid = tinyFluid();
        fluid.spacing = spacing;
        try {
            FvpSystem s(settingsFrom(""), std::move(fluid), maxDeltaT);
            ADD_FAILURE() << "no error for the spacing " << spacing;
        } catch (const IoError& e) {
            const std::string m = e.paragraph();
            EXPECT_NE(m.find("particles.spacing"), std::string::npos) << m;
            EXPECT_NE(m.find("outside [1e-09, 1000] m"), std::string::npos) << m;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (e) periodic boundaries

/// A channel periodic in x: 12 x 6 water particles between a floor and a lid (tank walls
/// [floor, top], 1 wall + 2 dummy layers), moving at 1 m/s along x and pushed by a body force
/// along x, so that the right-hand column crosses the periodic side within the first steps.
/// Closed (no free surface): the PPE has the compressibility term.
const char* const channelScene =
    "generators:\n"
    "  water:\n    type: fluidBlock\n"
    "    fluidBlock: { min: [0, 0], max: [0.012, 0.006], velocity: [1, 0] }\n"
    "  walls:\n    type: tank\n"
    "    tank: { min: [0, 0], max: [0.012, 0.006], walls: [floor, top] }\n";

const char* const channelProperties = "gravity: [2, 0]\n"
                                      "domain: { min: [0, -0.004], max: [0.012, 0.010] }\n"
                                      "periodic: [true, false]\n";
const char* const channelSchemes = "ppe: { compressibility: 0.45e-9 }\n"
                                   "laplacianNormalisation: lattice\n";

StateReader channelState() {
    return sceneState(channelScene, Vector(0, -0.004), Vector(0.012, 0.010));
}

Snapshot runChannel(int threads, long steps = nSteps) {
    const ThreadCount tc(threads);
    const StateReader initial = channelState();
    FvpSystem s(settingsFrom(channelProperties, channelSchemes), readFluidState(initial),
                maxDeltaT);
    s.readState(initial, maxDeltaT);
    const double t = run(s, 0.0, 1, steps);
    return Snapshot::of(s, t);
}

TEST(FvpSettings, PeriodicAxesAreReadAndNeedADomain) {
    const FvpSettings s = settingsFrom(channelProperties);
    EXPECT_TRUE(s.periodic[0]);
    EXPECT_FALSE(s.periodic[1]);
    EXPECT_FALSE(settingsFrom("{}").periodic[0]);
    for (const auto& [props, expected] :
         {std::pair{"periodic: [true, false]\n", "periodic axes need the period box"},
          std::pair{"domain: { min: [0, 0], max: [1, 1] }\nperiodic: [true]\n",
                    "'periodic' needs 2 values, found 1"},
          std::pair{"domain: { min: [0, 0], max: [1, 1] }\nperiodic: [yes, false]\n",
                    "'yes' is not a valid value of 'periodic'"}}) {
        try {
            (void)settingsFrom(props);
            ADD_FAILURE() << "no error for " << props;
        } catch (const InputError& e) {
            EXPECT_NE(e.paragraph().find(expected), std::string::npos) << e.paragraph();
        }
    }
}

TEST(FvpSystem, PeriodicChannelWrapsParticlesAndKeepsTheLatticeWhole) {
    registerCoreModels();
    registerFvpModels();
    const ThreadCount tc(1);
    const StateReader initial = channelState();
    FvpSystem s(settingsFrom(channelProperties, channelSchemes), readFluidState(initial),
                maxDeltaT);
    EXPECT_TRUE(s.periodicBox().periodic(0));
    EXPECT_FALSE(s.periodicBox().periodic(1));
    s.readState(initial, maxDeltaT);
    const double t = run(s, 0.0, 1, nSteps);
    const ParticleSet& p = s.particles();
    const auto& x = p.get<Vector>(field::position);
    const auto& u = p.get<Vector>(field::velocity);
    const auto& n = p.get<double>(fvpField::numberDensity);
    const auto& type = p.get<std::int32_t>(field::type);
    const auto& surface = p.get<std::int32_t>(fvpField::freeSurface);
    const double n0 = s.kernel().n0();
    Label fluid = 0, wrapped = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_TRUE(x[i].allFinite()) << "particle " << i;
        EXPECT_GE(x[i].x(), 0.0) << "particle " << i;
        EXPECT_LT(x[i].x(), 0.012) << "particle " << i;
        if (type[i] != code(ParticleType::Fluid))
            continue;
        ++fluid;
        // The initial column i = 11 (x = 11.5 mm) moved by >= 0.6 mm and re-entered at x = 0.
        wrapped += x[i].x() < 0.5 * dl ? 1 : 0;
        // No side: every fluid particle keeps a full neighbourhood and nobody is free surface.
        EXPECT_NEAR(n[i], n0, 0.01 * n0) << "particle " << i;
        EXPECT_EQ(surface[i], 0) << "particle " << i;
    }
    EXPECT_EQ(fluid, 72);
    EXPECT_EQ(wrapped, 6); // one column of the 6 rows
    // No seam: the flow is the same at every x, so the 12 particles of a row (the wrapped one
    // included) carry the same velocity, number density and pressure (to the solver tolerances);
    // and the channel is mirror-symmetric about y = 3 mm (v antisymmetric; the rows next to the
    // walls first move inwards, a start-up transient of the impulsive 1 m/s along fixed walls).
    const auto& pr = p.get<double>(field::pressure);
    std::vector<std::size_t> first(6, x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (type[i] != code(ParticleType::Fluid))
            continue;
        const auto row = static_cast<std::size_t>(std::lround(x[i].y() / dl - 0.5));
        ASSERT_LT(row, 6u);
        if (first[row] == x.size()) {
            first[row] = i;
            continue;
        }
        const std::size_t f = first[row];
        EXPECT_NEAR(u[i].x(), u[f].x(), 1e-9) << "particle " << i << " row " << row;
        EXPECT_NEAR(u[i].y(), u[f].y(), 1e-9) << "particle " << i << " row " << row;
        EXPECT_NEAR(x[i].y(), x[f].y(), 1e-12) << "particle " << i << " row " << row;
        EXPECT_NEAR(n[i], n[f], 1e-12 * n0) << "particle " << i << " row " << row;
        EXPECT_NEAR(pr[i], pr[f], 1e-9 * std::abs(pr[f])) << "particle " << i << " row " << row;
    }
    for (std::size_t row = 0; row < 3; ++row) {
        const std::size_t lo = first[row], hi = first[5 - row];
        EXPECT_NEAR(u[lo].y(), -u[hi].y(), 1e-9) << "rows " << row << ", " << 5 - row;
        EXPECT_NEAR(u[lo].x(), u[hi].x(), 1e-9) << "rows " << row << ", " << 5 - row;
        EXPECT_LT(std::abs(u[lo].y()), 0.01) << "row " << row;
    }
    // The mid rows are far from the walls: moved by about u t + g t^2 / 2, all alike.
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (type[i] == code(ParticleType::Fluid) && std::abs(x[i].y() - 0.003) < 0.6 * dl) {
            EXPECT_NEAR(u[i].x(), 1.0 + 2.0 * t, 0.05) << "particle " << i;
        }
    }
    // The fixed walls stay at rest (and active).
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (type[i] != code(ParticleType::Fluid)) {
            EXPECT_EQ(u[i], Vector::Zero()) << "particle " << i;
            EXPECT_NE(type[i], code(ParticleType::Inactive)) << "particle " << i;
        }
    }
}

TEST(FvpSystem, PeriodicOneAndTwoThreadsAreBitwiseIdentical) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    const Snapshot one = runChannel(1);
    const Snapshot two = runChannel(2);
    expectBitwiseEqual(one, two, "periodic, 1 vs 2 threads");
}

TEST(FvpSystem, PeriodicRestartContinuesBitwiseIdentically) {
    registerCoreModels();
    registerFvpModels();
    const Snapshot straight = runChannel(1);
    const ThreadCount tc(1);
    const FvpSettings settings = settingsFrom(channelProperties, channelSchemes);
    const StateReader initial = channelState();
    FvpSystem first(settings, readFluidState(initial), maxDeltaT);
    first.readState(initial, maxDeltaT);
    const long half = nSteps / 2;
    const double tHalf = run(first, 0.0, 1, half);
    const StateReader r = writtenState(first, "periodicRestart");
    FvpSystem second(settings, readFluidState(r), maxDeltaT);
    second.readState(r, maxDeltaT);
    const double t2 = run(second, tHalf, half + 1, nSteps - half);
    expectBitwiseEqual(straight, Snapshot::of(second, t2), "periodic restart vs straight run");
}

TEST(FvpSystem, PeriodicBoxErrorsSayWhatToChange) {
    registerCoreModels();
    registerFvpModels();
    // A period shorter than 3 r_e = 9.3 mm.
    try {
        FvpSystem s(
            settingsFrom("domain: { min: [0, -0.004], max: [0.009, 0.010] }\n"
                         "periodic: [true, false]\n",
                         channelSchemes),
            readFluidState(sceneState("generators:\n  water:\n    type: fluidBlock\n"
                                      "    fluidBlock: { min: [0, 0], max: [0.009, 0.006] }\n",
                                      Vector(0, -0.004), Vector(0.009, 0.010))),
            maxDeltaT);
        ADD_FAILURE() << "no error for a period shorter than 3 r_e";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("the period along x is 0.009 m, shorter than 2 r_e + one cell"),
                  std::string::npos)
            << m;
        EXPECT_NE(m.find("lengthen the domain along x to at least 0.0093 m"), std::string::npos)
            << m;
    }
    // Walls across the periodic axis: the tank's side walls lie outside the period box.
    try {
        FvpSystem s(settingsFrom(channelProperties, channelSchemes),
                    readFluidState(sceneState(
                        "generators:\n  walls:\n    type: tank\n"
                        "    tank: { min: [0, 0], max: [0.012, 0.006], walls: [floor, left] }\n",
                        Vector(-0.004, -0.004), Vector(0.012, 0.010))),
                    maxDeltaT);
        ADD_FAILURE() << "no error for walls across a periodic axis";
    } catch (const InputError& e) {
        const std::string m = e.paragraph();
        EXPECT_NE(m.find("lies outside the periodic box"), std::string::npos) << m;
        EXPECT_NE(m.find("walls: [floor, top]"), std::string::npos) << m;
    }
}

const char* const restScene = "generators:\n"
                              "  water:\n    type: fluidBlock\n"
                              "    fluidBlock: { min: [0, 0], max: [0.012, 0.016] }\n"
                              "  tank:\n    type: tank\n"
                              "    tank: { min: [0, 0], max: [0.012, 0.02] }\n";

struct RestMotion {
    double bulk = 0.0;   ///< mean u_y of the fluid 3..10 dl above the floor, away from the walls
    double column = 0.0; ///< mean u_y of the first fluid column at each side wall, same rows
};

RestMotion runRest(const std::string& schemes, long steps) {
    registerCoreModels();
    registerFvpModels();
    const ThreadCount tc(1);
    const StateReader initial = sceneState(restScene, Vector(-0.004, -0.004), Vector(0.016, 0.024));
    FvpSystem s(settingsFrom("{}", schemes), readFluidState(initial), maxDeltaT);
    s.readState(initial, maxDeltaT);
    run(s, 0.0, 1, steps);
    const ParticleSet& p = s.particles();
    const auto& x = p.get<Vector>(field::position);
    const auto& u = p.get<Vector>(field::velocity);
    const auto& type = p.get<std::int32_t>(field::type);
    RestMotion m;
    long nb = 0, nc = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (type[i] != code(ParticleType::Fluid) || x[i].y() < 3 * dl || x[i].y() > 10 * dl)
            continue;
        const double wallDistance = std::min(x[i].x(), 0.012 - x[i].x());
        if (wallDistance < dl) {
            m.column += u[i].y();
            ++nc;
        } else if (wallDistance > 3 * dl) {
            m.bulk += u[i].y();
            ++nb;
        }
    }
    m.bulk /= static_cast<double>(std::max(nb, 1L));
    m.column /= static_cast<double>(std::max(nc, 1L));
    return m;
}

TEST(FvpSystem, ConsistentProjectionStopsTheInflowIntoTheFloor) {
    // L != div grad (METHOD §3.3-3.4; at a wall the PPE flux is r/R times that of D G): with
    // L p = div u~ / dt the fluid at rest keeps sinking into the floor at about 0.6 g dt; the
    // defect-corrected source (ppe.projection: consistent) converges to div u** = 0.
    const long steps = 40;
    const RestMotion approx = runRest("{}", steps);
    const RestMotion consistent = runRest("ppe: { projection: consistent }\n", steps);
    const double gdt = 9.81 * maxDeltaT;
    // Measured (40 steps): approximate -0.78 g dt, consistent +0.27 g dt (the surface rows'
    // start-up, not the floor).
    EXPECT_LT(approx.bulk, -0.5 * gdt) << "the approximate projection no longer leaks";
    EXPECT_LT(std::abs(consistent.bulk), 0.5 * std::abs(approx.bulk)) << consistent.bulk;
}

TEST(FvpSystem, HydrostaticSplitStopsTheWallColumnFromSliding) {
    // With DUMMY out of grad p (METHOD §3.1) the first column at a side wall misses 2.5 % of
    // the hydrostatic gradient along the wall and slides down; the split gives the hydrostatic
    // part rho g.r the corrected gradient, exact on the truncated stencil.
    const long steps = 40;
    const RestMotion pmin = runRest("ppe: { projection: consistent }\n", steps);
    const RestMotion split =
        runRest("ppe: { projection: consistent }\nhydrostaticSplit: true\n", steps);
    const double slide = 0.025 * 9.81 * steps * maxDeltaT; // 2.5 % of g over the run
    EXPECT_LT(pmin.column - pmin.bulk, -0.3 * slide);
    EXPECT_LT(std::abs(split.column - split.bulk), 0.1 * slide);
}

// ---------------------------------------------------------------------------------------------
// (f) particle shifting and the dynamic stabilizer (METHOD §12) in the step

TEST(FvpSettings, ShiftingAndStabilizerAreReadAndBadValuesNameTheKey) {
    const FvpSettings s = settingsFrom(
        "{}", "shifting: { type: fickian, coefficient: 3, maxShift: 0.1, velocityCorrection: "
              "true }\ndynamicStabilizer: { enabled: true, distance: 0.8 }\n");
    EXPECT_EQ(s.shifting.type, Shifting::Fickian);
    EXPECT_EQ(s.shifting.coefficient, 3.0);
    EXPECT_EQ(s.shifting.maxShift, 0.1);
    EXPECT_TRUE(s.shifting.velocityCorrection);
    EXPECT_TRUE(s.dynamicStabilizer.enabled);
    EXPECT_EQ(s.dynamicStabilizer.distance, 0.8);
    for (const auto& [schemes, key, expected] :
         {std::tuple{"shifting: { type: fickian, coefficient: -1 }\n", "shifting.coefficient",
                     "value -1 of 'coefficient' is out of range: must be >= 0"},
          std::tuple{"shifting: { type: fickian, maxShift: 0 }\n", "shifting.maxShift",
                     "value 0 of 'maxShift' is out of range: must be (0, 1]"},
          std::tuple{"shifting: { maxShift: -0.2 }\n", "shifting.maxShift", "out of range"},
          std::tuple{"dynamicStabilizer: { enabled: true, distance: 0 }\n",
                     "dynamicStabilizer.distance",
                     "value 0 of 'distance' is out of range: must be (0, 1]"},
          std::tuple{"dynamicStabilizer: { distance: -1 }\n", "dynamicStabilizer.distance",
                     "out of range"},
          std::tuple{"shifting: { type: fickan }\n", "shifting.type", "Did you mean 'fickian'?"}}) {
        const std::string e = inputErrorOf("{}", schemes);
        EXPECT_NE(e.find(key), std::string::npos) << schemes << ": " << e;
        EXPECT_NE(e.find(expected), std::string::npos) << schemes << ": " << e;
        EXPECT_NE(e.find("system/fvpSchemes.yaml"), std::string::npos) << e;
    }
}

TEST(FvpSystem, ShiftingAndStabilizerOffOrInertLeaveTheStepBitwiseUnchanged) {
    registerCoreModels();
    registerFvpModels();
    const Snapshot defaults = runTiny(1);
    // Off with other coefficients, and on with nothing to do (A = 0: every shift is zero; a
    // stabilizer distance no pair is closer than): the same state bitwise, so the passes and
    // their place in finishStep change nothing by themselves.
    expectBitwiseEqual(defaults,
                       runTiny(1, nSteps,
                               "shifting: { type: off, coefficient: 7, maxShift: 0.5 }\n"
                               "dynamicStabilizer: { enabled: false, distance: 0.3 }\n"),
                       "explicitly off");
    expectBitwiseEqual(defaults,
                       runTiny(1, nSteps,
                               "shifting: { type: fickian, coefficient: 0, velocityCorrection: "
                               "true }\ndynamicStabilizer: { enabled: true, distance: 1e-6 }\n"),
                       "inert");
}

/// The tiny dam break run `steps` steps with the defaults, then continued from its state by a
/// system with `schemes`: both advanced one more step.
struct OneStepApart {
    std::unique_ptr<FvpSystem> off, on;
    double t = 0.0;
};

OneStepApart oneStepApart(const std::string& schemes, long steps) {
    registerCoreModels();
    registerFvpModels();
    OneStepApart r;
    const StateReader initial = tinyState();
    r.off =
        std::make_unique<FvpSystem>(settingsFrom(plateMotion), readFluidState(initial), maxDeltaT);
    r.off->readState(initial, maxDeltaT);
    r.t = run(*r.off, 0.0, 1, steps);
    const StateReader state = writtenState(*r.off, "oneStepApart");
    r.on = std::make_unique<FvpSystem>(settingsFrom(plateMotion, schemes), readFluidState(state),
                                       maxDeltaT);
    r.on->readState(state, maxDeltaT);
    return r;
}

TEST(FvpSystem, ShiftingMovesOnlyFluidParticlesByAtMostMaxShift) {
    const ThreadCount tc(1);
    // A huge A, so that the cap acts where the collapse has started (|u| ~ 0.02 m/s).
    OneStepApart r =
        oneStepApart("shifting: { type: fickian, coefficient: 1e6, maxShift: 0.2 }\n", 20);
    const double dt = r.off->maxDeltaT(r.t);
    ASSERT_EQ(dt, r.on->maxDeltaT(r.t));
    r.off->advance(r.t, dt, 21);
    r.on->advance(r.t, dt, 21);
    const FvpStepReport& rep = r.on->lastStep();
    EXPECT_GT(rep.shifted, 20);
    EXPECT_NEAR(rep.maxShift, 0.2 * dl, 1e-15 * dl); // the cap
    EXPECT_EQ(r.off->lastStep().shifted, 0);
    const auto& xOff = r.off->particles().get<Vector>(field::position);
    const auto& xOn = r.on->particles().get<Vector>(field::position);
    const auto& uOff = r.off->particles().get<Vector>(field::velocity);
    const auto& uOn = r.on->particles().get<Vector>(field::velocity);
    const auto& type = r.on->particles().get<std::int32_t>(field::type);
    Label moved = 0;
    for (std::size_t i = 0; i < xOn.size(); ++i) {
        if (type[i] != code(ParticleType::Fluid)) {
            EXPECT_EQ(xOn[i], xOff[i]) << "particle " << i;
            EXPECT_EQ(uOn[i], uOff[i]) << "particle " << i;
            continue;
        }
        EXPECT_LE((xOn[i] - xOff[i]).norm(), 0.2 * dl * (1.0 + 1e-9)) << "particle " << i;
        EXPECT_EQ(uOn[i], uOff[i]) << "particle " << i; // no velocity correction asked for
        moved += xOn[i] != xOff[i] ? 1 : 0;
    }
    EXPECT_EQ(moved, rep.shifted);
    // The report's log line says so.
    EXPECT_NE(formatStepReport(rep).find(fmt::format(", shifted {} (max", rep.shifted)),
              std::string::npos)
        << formatStepReport(rep);
}

TEST(FvpSystem, DynamicStabilizerPushesClosePairsApartInFinishStep) {
    // After one FVP stage of water at rest, two interior particles are put 0.7 dl apart and one
    // of the first row 0.6 dl above a floor wall particle; finishStep with d_DS = 0.9 dl gives
    // the pair equal and opposite momentum and the one at the wall the whole correction.
    registerCoreModels();
    registerFvpModels();
    const ThreadCount tc(1);
    const StateReader initial = sceneState(restScene, Vector(-0.004, -0.004), Vector(0.016, 0.024));
    FvpSystem s(settingsFrom("{}", "dynamicStabilizer: { enabled: true, distance: 0.9 }\n"),
                readFluidState(initial), maxDeltaT);
    s.readState(initial, maxDeltaT);
    const double dt = s.maxDeltaT(0.0);
    s.advanceFluid(0.0, dt, 1);
    ParticleSet& p = s.mutableParticles();
    auto& x = p.get<Vector>(field::position);
    const auto& type = p.get<std::int32_t>(field::type);
    auto closest = [&](const Vector& where, ParticleType t) {
        std::size_t best = x.size();
        for (std::size_t i = 0; i < x.size(); ++i)
            if (type[i] == code(t) &&
                (best == x.size() || (x[i] - where).norm() < (x[best] - where).norm()))
                best = i;
        return best;
    };
    const std::size_t a = closest(Vector(5.5 * dl, 8.5 * dl), ParticleType::Fluid);
    const std::size_t b = closest(Vector(6.5 * dl, 8.5 * dl), ParticleType::Fluid);
    const std::size_t c = closest(Vector(8.5 * dl, 0.5 * dl), ParticleType::Fluid);
    const std::size_t wall = closest(Vector(8.5 * dl, -0.5 * dl), ParticleType::Wall);
    // Along the row: b's other neighbours stay beyond 0.9 dl (the diagonal ones at 1.04 dl).
    const Vector e = Vector(1.0, 0.0);
    x[b] = x[a] + 0.7 * dl * e;
    x[c] = x[wall] + Vector(0.0, 0.6 * dl);
    const std::vector<Vector> before = p.get<Vector>(field::velocity);
    s.finishStep(0.0, dt, 1);
    const auto& u = p.get<Vector>(field::velocity);
    EXPECT_EQ(s.lastStep().stabilized, 3);
    EXPECT_EQ(s.lastStep().collisions, 0);
    const double kick = (0.9 - 0.7) * dl / dt; // 2 m/s
    const Vector duA = u[a] - before[a], duB = u[b] - before[b];
    EXPECT_NEAR((duA + 0.5 * kick * e).norm(), 0.0, 1e-12 * kick);
    EXPECT_NEAR((duB - 0.5 * kick * e).norm(), 0.0, 1e-12 * kick);
    // Equal masses: the corrections cancel to round-off.
    EXPECT_LE((duA + duB).norm(), 1e-15 * duA.norm());
    // The wall takes nothing, the fluid particle all of (0.9 - 0.6) dl / dt, away from it.
    EXPECT_EQ(u[wall], before[wall]);
    const Vector duC = u[c] - before[c];
    EXPECT_NEAR(duC.x(), 0.0, 1e-12);
    EXPECT_NEAR(duC.y(), (0.9 - 0.6) * dl / dt, 1e-12);
    // Nobody else is closer than 0.9 dl: untouched, bitwise.
    for (std::size_t i = 0; i < u.size(); ++i)
        if (i != a && i != b && i != c) {
            EXPECT_EQ(u[i], before[i]) << "particle " << i;
        }
}

TEST(FvpSystem, StabilisersOneAndTwoThreadsAreBitwiseIdentical) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    // ctest fvp.stabilisersParallel runs this with OPENFVP_PARALLEL_THRESHOLD=1, so that the
    // tiny case's loops take their parallel paths.
    const std::string schemes =
        "shifting: { type: fickian, coefficient: 2e3, velocityCorrection: true }\n"
        "dynamicStabilizer: { enabled: true, distance: 1.0 }\n";
    const Snapshot one = runTiny(1, nSteps, schemes);
    const Snapshot two = runTiny(2, nSteps, schemes);
    expectBitwiseEqual(one, two, "shifting and stabilizer, 1 vs 2 threads");
    EXPECT_FALSE(bitwiseEqual(one.x, runTiny(1).x)) << "the options changed nothing";
}

} // namespace
} // namespace fvp
