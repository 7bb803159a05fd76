// Kernels of the fvpKernel family on the perfect lattice: the control-volume constants, the
// properties every registered kernel must have (iterated over the factory's names, so a new
// kernel is tested as soon as it is registered), and the lattice numbers of METHOD §1-3.
#include "FvpTestSupport.hpp"

#include "libcore/error/Error.hpp"
#include "libfvp/Dimension.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <tuple>

using namespace fvp;
using namespace fvp::test;

namespace {

// -- control volume and lattice (METHOD §1, DESIGN "Dimension") -----------------------------------

TEST(FvpDimension, ControlVolumeConstantsOfMethodSection1) {
    const ControlVolume c2 = controlVolume(2, dl);
    EXPECT_METHOD(c2.radius / dl, "0.564190");
    EXPECT_METHOD(c2.surface / dl, "3.544908");
    EXPECT_DOUBLE_EQ(c2.volume, dl * dl);
    const ControlVolume c3 = controlVolume(3, dl);
    EXPECT_METHOD(c3.radius / dl, "0.620350");
    EXPECT_METHOD(c3.surface / (dl * dl), "4.835976");
    EXPECT_DOUBLE_EQ(c3.volume, dl * dl * dl);
    // S R / V = d makes the FVP gradient exact on a lattice (METHOD §1, §3.1).
    EXPECT_NEAR(c2.surface * c2.radius / c2.volume, 2.0, 1e-14);
    EXPECT_NEAR(c3.surface * c3.radius / c3.volume, 3.0, 1e-14);
    EXPECT_EQ(controlVolume(dl).dimension, dim);
}

TEST(FvpDimension, ControlVolumeRejectsBadInput) {
    EXPECT_THROW(controlVolume(1, dl), Error);
    EXPECT_THROW(controlVolume(2, 0.0), Error);
    EXPECT_THROW(controlVolume(2, -dl), Error);
    EXPECT_THROW(controlVolume(2, std::numeric_limits<double>::infinity()), Error);
}

TEST(FvpDimension, PerfectLatticeIsTheFullSymmetricBlockWithoutItsCentre) {
    const std::vector<Vector> nodes = perfectLattice(dl, 6);
    ASSERT_EQ(nodes.size(), 13u * 13u - 1u); // |i|, |j| <= 6 in 2D
    Vector sum = Vector::Zero();
    for (const Vector& x : nodes) {
        EXPECT_GT(x.norm(), 0.5 * dl);
        EXPECT_LE(x.cwiseAbs().maxCoeff(), 6.0 * dl * (1 + 1e-15));
        sum += x;
    }
    EXPECT_LT(sum.norm(), 1e-15);
    EXPECT_EQ(latticeHalfWidth(3.1), 6);
    EXPECT_EQ(latticeHalfWidth(7.5), 8);
}

// -- properties of every registered kernel
// ----------------------------------------------------------

using KernelCase = std::tuple<std::string, double>;

std::string caseName(const ::testing::TestParamInfo<KernelCase>& info) {
    std::string re = fmt::format("{}", std::get<1>(info.param));
    std::replace(re.begin(), re.end(), '.', 'p');
    return std::get<0>(info.param) + "_re" + re;
}

class FvpKernelProperties : public ::testing::TestWithParam<KernelCase> {
protected:
    void SetUp() override {
        kernel = makeKernel(std::get<0>(GetParam()), std::get<1>(GetParam()));
        re = kernel->cutoff();
        R = kernel->radius();
    }
    std::unique_ptr<Kernel> kernel;
    double re = 0.0;
    double R = 0.0;
};

TEST_P(FvpKernelProperties, KnowsItsNameAndRadius) {
    EXPECT_EQ(kernel->name(), std::get<0>(GetParam()));
    EXPECT_DOUBLE_EQ(kernel->reOverDl(), std::get<1>(GetParam()));
    EXPECT_DOUBLE_EQ(re, std::get<1>(GetParam()) * dl);
    EXPECT_DOUBLE_EQ(R, controlVolume(dl).radius);
}

TEST_P(FvpKernelProperties, IsPositiveNonIncreasingAndZeroFromTheCutoffOn) {
    double previous = kernel->weight(0.0);
    for (int k = 1; k <= 1000; ++k) {
        const double r = re * k / 1000.0;
        const double w = kernel->weight(r);
        ASSERT_TRUE(std::isfinite(w)) << "r = " << r;
        EXPECT_GE(w, 0.0) << "r = " << r;
        EXPECT_LE(w, previous) << "r = " << r;
        previous = w;
    }
    EXPECT_EQ(kernel->weight(re), 0.0);
    EXPECT_EQ(kernel->weight(2.0 * re), 0.0);
    EXPECT_GT(kernel->weight(std::nextafter(re, 0.0)), 0.0);
    // Continuous at r_e: the profile itself vanishes there.
    EXPECT_LT(kernel->weight(re * (1.0 - 1e-9)), 1e-7 * kernel->maxWeight());
}

TEST_P(FvpKernelProperties, GuardSaturatesAtMaxWeightBelowR) {
    const double wMax = kernel->maxWeight();
    ASSERT_TRUE(std::isfinite(wMax));
    EXPECT_GT(wMax, 0.0);
    for (double r : {0.0, std::numeric_limits<double>::denorm_min(), 1e-300, 1e-12 * dl, 0.25 * R,
                     0.5 * R, 0.999999 * R, std::nextafter(R, 0.0), R}) {
        const double w = kernel->weight(r);
        EXPECT_FALSE(std::isnan(w)) << "r = " << r;
        EXPECT_EQ(w, wMax) << "r = " << r;
    }
    EXPECT_LT(kernel->weight(1.01 * R), wMax);
}

TEST_P(FvpKernelProperties, DerivativeMatchesFiniteDifferencesAndKeepsTheHsGuard) {
    const double guard = Kernel::derivativeGuard * R;
    for (int k = 1; k < 40; ++k) {
        const double r = guard + (re - guard) * k / 40.0;
        const double h = 1e-6 * dl;
        const double fd = (kernel->weight(r + h) - kernel->weight(r - h)) / (2.0 * h);
        EXPECT_NEAR(kernel->derivative(r), fd, 1e-6 * std::abs(fd) + 1e-9 / dl) << "r = " << r;
        EXPECT_LT(kernel->derivative(r), 0.0);
    }
    // Below 1.2 R the HS derivative is frozen at its value there (finite, METHOD §4.2).
    for (double r : {0.0, 0.5 * R, R, 1.1 * R}) {
        EXPECT_TRUE(std::isfinite(kernel->derivative(r)));
        EXPECT_EQ(kernel->derivative(r), kernel->derivative(guard));
    }
    EXPECT_EQ(kernel->derivative(re), 0.0);
    EXPECT_EQ(kernel->derivative(3.0 * re), 0.0);
}

TEST_P(FvpKernelProperties, LatticeConstantsAreConsistentSums) {
    const LatticeConstants& c = kernel->lattice();
    double n0 = 0.0;
    double r2w = 0.0;
    Label count = 0;
    for (const Vector& x : perfectLattice(dl, 6)) {
        const double r = x.norm();
        if (r < re)
            ++count;
        n0 += kernel->weight(r);
        r2w += r * r * kernel->weight(r);
    }
    EXPECT_EQ(c.neighbours, count);
    EXPECT_NEAR(c.n0, n0, 1e-13 * n0);
    EXPECT_DOUBLE_EQ(kernel->n0(), c.n0);
    EXPECT_NEAR(c.lambda, r2w / n0, 1e-13 * c.lambda);
    EXPECT_NEAR(c.kappaLattice * c.laplacianX2, 2.0, 1e-14);
}

TEST_P(FvpKernelProperties, N0IsResolutionIndependent) {
    const auto fine = makeKernel(std::get<0>(GetParam()), std::get<1>(GetParam()), 1e-5);
    const auto coarse = makeKernel(std::get<0>(GetParam()), std::get<1>(GetParam()), 0.04);
    EXPECT_NEAR(fine->n0(), kernel->n0(), 1e-12 * kernel->n0());
    EXPECT_NEAR(coarse->n0(), kernel->n0(), 1e-12 * kernel->n0());
    EXPECT_NEAR(fine->lattice().lambda / 1e-10, kernel->lattice().lambda / (dl * dl),
                1e-12 * kernel->lattice().lambda / (dl * dl));
    EXPECT_NEAR(fine->lattice().kappaLattice, kernel->lattice().kappaLattice, 1e-12);
}

// n0 is the interior value of a lattice-shaped cloud, and not the cloud's mean: the test below
// would fail for an n0 computed from the initial particles (boundary particles bias it).
TEST_P(FvpKernelProperties, N0EqualsInteriorNumberDensityButNotTheCloudMean) {
    const int h = 8;
    const Vector origin(0.37 * dl, -1.91 * dl); // not on the cell grid
    Cloud cloud = latticeBlock(h, 0.0, 7, origin);
    cloud.build(*kernel);
    std::vector<double> n(cloud.x.size());
    ops::numberDensity(cloud.stencil(), n);
    const std::vector<Label> inner = interior(cloud, h, re, origin);
    ASSERT_GT(inner.size(), 4u);
    for (Label i : inner) {
        EXPECT_NEAR(n[at(i)], kernel->n0(), 1e-12 * kernel->n0()) << "particle " << i;
        EXPECT_EQ(cloud.neighbours.count(i), kernel->lattice().neighbours);
    }
    const double mean = std::accumulate(n.begin(), n.end(), 0.0) / static_cast<double>(n.size());
    EXPECT_LT(mean, 0.95 * kernel->n0());
    const Label corner = nearest(cloud, origin + Vector(h * dl, h * dl));
    EXPECT_LT(n[at(corner)], 0.5 * kernel->n0());
}

TEST_P(FvpKernelProperties, WeightedDirectionsCancelAtInteriorNodes) {
    const int h = 8;
    Cloud cloud = latticeBlock(h);
    cloud.build(*kernel);
    for (Label i : interior(cloud, h, re)) {
        Vector sum = Vector::Zero();
        const auto js = cloud.neighbours.neighbours(i);
        const auto rs = cloud.neighbours.separations(i);
        const auto ds = cloud.neighbours.distances(i);
        for (std::size_t k = 0; k < js.size(); ++k)
            sum += kernel->weight(ds[k]) * rs[k] / ds[k];
        EXPECT_LT(sum.norm(), 1e-12 * kernel->n0()) << "particle " << i;
    }
}

TEST_P(FvpKernelProperties, TriangularLatticeConstantsMakeTheGradientOfALinearFieldExact) {
    // lattice: triangular sums n0 over the equilateral lattice of area dl^2 per node; there,
    // as on the square lattice, (d/n0) sum_j w e e^T = I and sum_j w e = 0, so the pmin and
    // diff gradients of a linear field are exact on a triangular cloud.
    const auto tri = makeKernel(std::get<0>(GetParam()), std::get<1>(GetParam()), dl, "triangular");
    EXPECT_TRUE(tri->triangularLattice());
    EXPECT_FALSE(kernel->triangularLattice());
    const std::vector<Vector> nodes = triangularLattice(dl, latticeHalfWidth(tri->reOverDl()));
    double n0 = 0.0;
    Vector first = Vector::Zero();
    Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
    Label inside = 0;
    for (const Vector& x : nodes) {
        const double r = x.norm();
        EXPECT_GT(r, 1.07 * dl); // nearest neighbours a = (4/3)^(1/4) dl = 1.0746 dl
        if (r >= tri->cutoff())
            continue;
        const double w = tri->weight(r);
        n0 += w;
        first += w * x / r;
        second += w * (x / r) * (x / r).transpose();
        ++inside;
    }
    EXPECT_EQ(inside, tri->lattice().neighbours);
    EXPECT_NEAR(n0, tri->n0(), 1e-13 * n0);
    EXPECT_LT(first.norm(), 1e-13 * n0);
    EXPECT_LT((2.0 / n0 * second - Eigen::Matrix2d::Identity()).norm(), 1e-13);
    // The lattice changes the constants (a little: the same area per node).
    EXPECT_NE(tri->n0(), kernel->n0());
    EXPECT_NEAR(tri->n0() / kernel->n0(), 1.0, 0.05);
    // The outermost rows and columns of the node set lie beyond r_e: nothing was cut off.
    double farthest = 0.0;
    for (const Vector& x : nodes)
        farthest = std::max(farthest, std::min(std::abs(x.x()), std::abs(x.y())));
    EXPECT_GT(farthest, tri->cutoff());
}

TEST(FvpKernelFamily, TriangularN0OfTheAsinKernel) {
    // n0 on the triangular lattice (area dl^2 per node) against 3.659293 on the square one.
    EXPECT_NEAR(makeKernel("fvpAsin", 3.1, dl, "triangular")->n0(), 3.664963, 5e-7);
    EXPECT_THROW(makeKernel("fvpAsin", 3.1, dl, "hexagonal"), InputError);
}

TEST_P(FvpKernelProperties, HsRateOfUniformCompressionIsTheScalingDerivativeOfN0) {
    // x(t) = x (1 - eps t): Dn/Dt = d/dt sum_j w(r_j (1 - eps t)) at t = 0.
    const int h = 8;
    const double eps = 3.0; // 1/s
    Cloud cloud = latticeBlock(h);
    cloud.build(*kernel);
    std::vector<Vector> u(cloud.x.size());
    for (std::size_t i = 0; i < u.size(); ++i)
        u[i] = -eps * cloud.x[i];
    std::vector<double> rate(cloud.x.size());
    const OperatorCoefficients c = operatorCoefficients(*kernel, LaplacianNormalisation::Paper);
    ops::numberDensityRate(cloud.stencil(), *kernel, c, u, rate);
    const double dt = 1e-7;
    double nPlus = 0.0;
    double nMinus = 0.0;
    for (const Vector& x : perfectLattice(dl, 6)) {
        nPlus += kernel->weight(x.norm() * (1.0 - eps * dt));
        nMinus += kernel->weight(x.norm() * (1.0 + eps * dt));
    }
    const double expected = (nPlus - nMinus) / (2.0 * dt);
    EXPECT_GT(expected, 0.0); // compression raises n (METHOD §4.2 sign)
    for (Label i : interior(cloud, h, re))
        EXPECT_NEAR(rate[at(i)], expected, 1e-6 * expected) << "particle " << i;
}

TEST_P(FvpKernelProperties, SchemaDeclaresReOverDlWithUnitDefaultAndRange) {
    const auto& entry = KernelFactory::instance().entry(std::get<0>(GetParam()));
    const ParameterSpec* spec = entry.schema->find("reOverDl");
    ASSERT_NE(spec, nullptr);
    EXPECT_EQ(spec->unitText(), ""); // dimensionless, shown as "-"
    EXPECT_EQ(spec->defaultText(), "default 3.1");
    EXPECT_FALSE(spec->docText().empty());
    EXPECT_FALSE(entry.description.empty());
    EXPECT_EQ(entry.origin, "libfvp");
    EXPECT_THROW(makeKernel(std::get<0>(GetParam()), 0.9), InputError);
    EXPECT_THROW(makeKernel(std::get<0>(GetParam()), 11.0), InputError);
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredKernel, FvpKernelProperties,
                         ::testing::Combine(::testing::ValuesIn(kernelNames()),
                                            ::testing::Values(2.1, 3.1)),
                         caseName);

TEST(FvpKernelFamily, RegistersTheKernelsOfThisDimension) {
    const std::vector<std::string> names = kernelNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "fvpAsin"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "mps"), names.end());
    EXPECT_EQ(Kernel::familyName(), "fvpKernel");
}

TEST(FvpKernelFamily, DefaultReOverDlIsThePapers) {
    registerFvpModels();
    ParameterSchema s("fvpSchemes");
    s.model("kernel", "fvpKernel").required();
    const ParameterValues p = s.read(Dictionary::fromString("kernel: fvpAsin\n", "s.yaml"));
    const auto k = KernelFactory::instance().create(p.model("kernel"), dl);
    EXPECT_DOUBLE_EQ(k->reOverDl(), 3.1);
    ModelChoice bare; // built by hand, without coefficients: the declared defaults apply
    bare.type = "mps";
    bare.family = "fvpKernel";
    EXPECT_DOUBLE_EQ(KernelFactory::instance().create(bare, dl)->reOverDl(), 3.1);
}

TEST(FvpKernelFamily, UnknownKernelAndUnknownKeyAreInputErrors) {
    registerFvpModels();
    ParameterSchema s("fvpSchemes");
    s.model("kernel", "fvpKernel").required();
    EXPECT_THROW(s.read(Dictionary::fromString("kernel: fvpAsn\n", "s.yaml")), InputError);
    EXPECT_THROW(
        s.read(Dictionary::fromString("kernel: {type: mps, mps: {reOverDL: 3}}\n", "s.yaml")),
        InputError);
}

// -- the numbers of METHOD.md
// ------------------------------------------------------------------------

/// One row of METHOD's lattice tables; empty strings are values METHOD does not print.
struct MethodRow {
    const char* kernel;
    double reOverDl;
    int dimension;
    Label neighbours;
    const char* n0;
    const char* lambdaOverDl2 = "";
    const char* laplacianX2 = ""; ///< paper Laplacian of x^2, §3.3
    const char* kappaL = "";      ///< lattice kappa_L, §3.3
    const char* literalDxDx = ""; ///< paper_literal d x / d x, §3.1
    const char* wMax = "";        ///< §2.1, §11.1
    const char* ppeDiagonal = ""; ///< sum_j a_ij rho dl^2 with kappa_L = 1, §3.4
    std::vector<std::pair<double, const char*>> w = {}; ///< (r / dl, w), §2.1, §11.1
};

void PrintTo(const MethodRow& r, std::ostream* os) {
    *os << r.kernel << " r_e = " << r.reOverDl << " dl, " << r.dimension << "D";
}

std::vector<MethodRow> methodRows() {
    const double s2 = std::sqrt(2.0);
    return {
        // 2D (METHOD §2.1, §2.2, §3.1, §3.3, §3.4)
        {"fvpAsin",
         3.1,
         2,
         28,
         "3.659293",
         "",
         "2.586490",
         "0.773249",
         "3.586",
         "1.387780",
         "2.718176",
         {{1.0, "0.416435"}, {s2, "0.227346"}, {2.0, "0.102960"}, {3.0, "0.0062"}}},
        // METHOD §3.1 prints 3.035 for the literal gradient at 2.1 dl, a truncation of its own
        // "1 + the eq.-13 value" = 1 + 2.035798 = 3.035798; rounded to its 3 decimals: 3.036.
        {"fvpAsin", 2.1, 2, 12, "1.919125", "", "2.035798", "0.982416", "3.036"},
        {"mps", 3.1, 2, 28, "18.976417", "2.448472"},
        // 3D (METHOD §2.2, §11.1): active once fvp::dim = 3 registers fvpSolidAngle
        {"fvpSolidAngle",
         3.1,
         3,
         122,
         "3.534201",
         "",
         "2.531650",
         "0.789999",
         "3.532",
         "0.979773",
         "",
         {{1.0, "0.195448"}}},
        {"fvpSolidAngle", 2.1, 3, 32, "1.908728", "", "1.981241", "1.009469"},
        {"fvpAsin", 3.1, 3, 122, "11.501218", "", "2.734026", "0.731522"},
        {"mps", 2.1, 3, 32, "14.418575", "1.701738"},
    };
}

/// The rows of this build's dimension that print `field` (all rows for nullptr).
std::vector<MethodRow> rowsWith(const char* MethodRow::*field) {
    std::vector<MethodRow> rows;
    for (const MethodRow& r : methodRows())
        if (r.dimension == dim && (field == nullptr || *(r.*field) != '\0'))
            rows.push_back(r);
    return rows;
}

std::vector<MethodRow> rowsWithKernelValues() {
    std::vector<MethodRow> rows;
    for (const MethodRow& r : rowsWith(nullptr))
        if (*r.wMax != '\0' || !r.w.empty())
            rows.push_back(r);
    return rows;
}

std::string rowName(const ::testing::TestParamInfo<MethodRow>& info) {
    std::string re = fmt::format("{}", info.param.reOverDl);
    std::replace(re.begin(), re.end(), '.', 'p');
    return fmt::format("{}_re{}_{}d", info.param.kernel, re, info.param.dimension);
}

/// A kernel of a METHOD row on a perfect 17 x 17 block; `centre` has a full stencil.
class FvpMethodNumbers : public ::testing::TestWithParam<MethodRow> {
protected:
    void SetUp() override {
        const std::vector<std::string> names = kernelNames();
        ASSERT_NE(std::find(names.begin(), names.end(), GetParam().kernel), names.end())
            << "METHOD.md tabulates kernel '" << GetParam().kernel << "', which is not registered";
        kernel = makeKernel(GetParam().kernel, GetParam().reOverDl);
        cloud = latticeBlock(h);
        cloud.build(*kernel);
        inner = interior(cloud, h, kernel->cutoff());
        centre = nearest(cloud, Vector::Zero());
    }
    /// Keep the computed value in the XML report (--gtest_output=xml), quietly.
    void record(const std::string& what, double value) {
        RecordProperty(what, fmt::format("{:.9f}", value));
    }
    static constexpr int h = 8;
    std::unique_ptr<Kernel> kernel;
    Cloud cloud;
    std::vector<Label> inner;
    Label centre = 0;
};

class FvpMethodN0 : public FvpMethodNumbers {};
class FvpMethodLambda : public FvpMethodNumbers {};
class FvpMethodKernelValues : public FvpMethodNumbers {};
class FvpMethodLaplacian : public FvpMethodNumbers {};
class FvpMethodLiteralGradient : public FvpMethodNumbers {};
class FvpMethodPpeDiagonal : public FvpMethodNumbers {};

TEST_P(FvpMethodN0, N0AndNeighbourCount) {
    const MethodRow& row = GetParam();
    record("n0", kernel->n0());
    EXPECT_METHOD(kernel->n0(), row.n0);
    EXPECT_EQ(kernel->lattice().neighbours, row.neighbours);
    std::vector<double> n(cloud.x.size());
    ops::numberDensity(cloud.stencil(), n);
    EXPECT_METHOD(n[at(centre)], row.n0);
}

TEST_P(FvpMethodLambda, LambdaOfTheMpsLaplacian) {
    const double lambda = kernel->lattice().lambda / (dl * dl);
    record("lambdaOverDl2", lambda);
    EXPECT_METHOD(lambda, GetParam().lambdaOverDl2);
}

TEST_P(FvpMethodKernelValues, KernelValuesAndMaxWeight) {
    const MethodRow& row = GetParam();
    if (*row.wMax != '\0') {
        record("wMax", kernel->maxWeight());
        EXPECT_METHOD(kernel->maxWeight(), row.wMax);
        EXPECT_METHOD(kernel->weight(0.5 * kernel->radius()), row.wMax);
    }
    for (const auto& [rOverDl, value] : row.w) {
        record(fmt::format("w({:.4f})", rOverDl), kernel->weight(rOverDl * dl));
        EXPECT_METHOD(kernel->weight(rOverDl * dl), value) << "r = " << rOverDl << " dl";
    }
}

TEST_P(FvpMethodLaplacian, LaplacianOfXSquaredPaperAndLattice) {
    const MethodRow& row = GetParam();
    std::vector<double> phi(cloud.x.size());
    for (std::size_t i = 0; i < phi.size(); ++i)
        phi[i] = cloud.x[i].x() * cloud.x[i].x();
    std::vector<double> lap(cloud.x.size());
    const OperatorCoefficients paper = operatorCoefficients(*kernel, LaplacianNormalisation::Paper);
    ops::laplacian(cloud.stencil(), paper, Sum::Pressure, phi, lap);
    record("laplacianX2Paper", lap[at(centre)]);
    EXPECT_METHOD(lap[at(centre)], row.laplacianX2);
    for (Label i : inner)
        EXPECT_NEAR(lap[at(i)], kernel->lattice().laplacianX2, 1e-10);

    const OperatorCoefficients lattice =
        operatorCoefficients(*kernel, LaplacianNormalisation::Lattice);
    record("kappaL", lattice.kappaL);
    EXPECT_METHOD(lattice.kappaL, row.kappaL);
    ops::laplacian(cloud.stencil(), lattice, Sum::Pressure, phi, lap);
    record("laplacianX2Lattice", lap[at(centre)]);
    for (Label i : inner)
        EXPECT_NEAR(lap[at(i)], 2.0, 1e-10) << "particle " << i;
}

TEST_P(FvpMethodLiteralGradient, PaperLiteralGradientOverestimates) {
    std::vector<double> phi(cloud.x.size());
    for (std::size_t i = 0; i < phi.size(); ++i)
        phi[i] = cloud.x[i].x();
    std::vector<Vector> g(cloud.x.size());
    const OperatorCoefficients c = operatorCoefficients(*kernel, LaplacianNormalisation::Paper);
    ops::gradient(cloud.stencil(), c, GradientForm::PaperLiteral, phi, g);
    record("literalDxDx", g[at(centre)].x());
    EXPECT_METHOD(g[at(centre)].x(), GetParam().literalDxDx);
    // METHOD §3.1: literal = 1 + the eq.-13 value of the Laplacian of x^2.
    EXPECT_NEAR(g[at(centre)].x(), 1.0 + kernel->lattice().laplacianX2, 1e-10);
}

TEST_P(FvpMethodPpeDiagonal, SumOfPairCoefficients) {
    const double rho = 1000.0;
    std::vector<double> density(cloud.x.size(), rho);
    std::vector<double> a(static_cast<std::size_t>(cloud.neighbours.totalPairs()));
    const OperatorCoefficients c = operatorCoefficients(*kernel, LaplacianNormalisation::Paper);
    ops::ppeCoefficients(cloud.stencil(), c, density, a);
    const auto offsets = cloud.neighbours.offsets();
    double diagonal = 0.0;
    for (Label k = offsets[at(centre)]; k < offsets[at(centre) + 1]; ++k)
        diagonal += a[at(k)];
    record("ppeDiagonal", diagonal * rho * dl * dl);
    EXPECT_METHOD(diagonal * rho * dl * dl, GetParam().ppeDiagonal);
}

INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodN0, ::testing::ValuesIn(rowsWith(nullptr)), rowName);
INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodLambda,
                         ::testing::ValuesIn(rowsWith(&MethodRow::lambdaOverDl2)), rowName);
INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodKernelValues,
                         ::testing::ValuesIn(rowsWithKernelValues()), rowName);
INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodLaplacian,
                         ::testing::ValuesIn(rowsWith(&MethodRow::laplacianX2)), rowName);
INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodLiteralGradient,
                         ::testing::ValuesIn(rowsWith(&MethodRow::literalDxDx)), rowName);
INSTANTIATE_TEST_SUITE_P(Lattice, FvpMethodPpeDiagonal,
                         ::testing::ValuesIn(rowsWith(&MethodRow::ppeDiagonal)), rowName);
// METHOD prints some quantities only in one dimension.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FvpMethodLambda);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FvpMethodKernelValues);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FvpMethodLiteralGradient);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FvpMethodPpeDiagonal);

} // namespace
