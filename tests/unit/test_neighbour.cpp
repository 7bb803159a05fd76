// Unit tests of the cell-linked list and the CSR neighbour list (libcore/neighbour).
//
// Every neighbour list is compared with an O(N^2) brute force that applies the documented
// predicate: j != i is a neighbour of i iff sqrt((x_j - x_i).(x_j - x_i)) < radius.
#include "libcore/error/Error.hpp"
#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/neighbour/PeriodicBox.hpp"
#include "libcore/neighbour/VerletNeighbourList.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace fvp {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------

double distance(const Vector& xi, const Vector& xj) {
    const double dx = xj.x() - xi.x();
    const double dy = xj.y() - xi.y();
    return std::sqrt(dx * dx + dy * dy);
}

std::vector<Vector> randomCloud(std::uint64_t seed, std::size_t n, const Vector& lo,
                                const Vector& hi) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x());
    std::uniform_real_distribution<double> uy(lo.y(), hi.y());
    std::vector<Vector> x(n);
    for (auto& p : x) {
        const double px = ux(rng);
        p = Vector(px, uy(rng));
    }
    return x;
}

/// nx x ny lattice of spacing dl from `corner`, in row-major order (x fastest).
std::vector<Vector> lattice(Label nx, Label ny, double dl, const Vector& corner = Vector::Zero(),
                            double jitter = 0.0, std::uint64_t seed = 1) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<Vector> x;
    x.reserve(static_cast<std::size_t>(nx * ny));
    for (Label b = 0; b < ny; ++b)
        for (Label a = 0; a < nx; ++a) {
            Vector p(corner.x() + static_cast<double>(a) * dl,
                     corner.y() + static_cast<double>(b) * dl);
            if (jitter > 0.0) {
                const double jx = u(rng);
                p += Vector(jx, u(rng));
            }
            x.push_back(p);
        }
    return x;
}

/// Brute-force neighbour sets (ascending), honouring an optional activity mask.
std::vector<std::vector<Label>> bruteForce(const std::vector<Vector>& x, double radius,
                                           std::span<const std::uint8_t> active = {}) {
    const std::size_t n = x.size();
    std::vector<std::vector<Label>> result(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (!active.empty() && !active[i])
            continue;
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i || (!active.empty() && !active[j]))
                continue;
            if (distance(x[i], x[j]) < radius)
                result[i].push_back(static_cast<Label>(j));
        }
    }
    return result;
}

/// Check a neighbour list against the brute force, including the stored geometry and the
/// CSR invariants.
void expectMatchesBruteForce(const NeighbourList& list, const std::vector<Vector>& x, double radius,
                             std::span<const std::uint8_t> active = {}) {
    const auto expected = bruteForce(x, radius, active);
    ASSERT_EQ(list.size(), static_cast<Label>(x.size()));
    ASSERT_EQ(list.offsets().size(), x.size() + 1);
    EXPECT_EQ(list.offsets().front(), 0);
    Label total = 0;
    Label maxCount = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto il = static_cast<Label>(i);
        const auto got = list.neighbours(il);
        ASSERT_EQ(std::vector<Label>(got.begin(), got.end()), expected[i]) << "particle " << i;
        EXPECT_EQ(list.count(il), static_cast<Label>(expected[i].size()));
        total += static_cast<Label>(expected[i].size());
        maxCount = std::max(maxCount, static_cast<Label>(expected[i].size()));
        if (list.hasDistances()) {
            const auto r = list.distances(il);
            ASSERT_EQ(r.size(), got.size());
            for (std::size_t p = 0; p < got.size(); ++p) {
                const Vector& xj = x[static_cast<std::size_t>(got[p])];
                EXPECT_EQ(r[p], distance(x[i], xj));
                EXPECT_LT(r[p], radius);
            }
        }
        if (list.hasSeparations()) {
            const auto d = list.separations(il);
            ASSERT_EQ(d.size(), got.size());
            for (std::size_t p = 0; p < got.size(); ++p) {
                const Vector expectedD = x[static_cast<std::size_t>(got[p])] - x[i];
                EXPECT_EQ(d[p].x(), expectedD.x());
                EXPECT_EQ(d[p].y(), expectedD.y());
            }
        }
    }
    EXPECT_EQ(list.totalPairs(), total);
    EXPECT_EQ(list.maxNeighbours(), maxCount);
    EXPECT_EQ(static_cast<Label>(list.indices().size()), total);
}

/// Cell-list invariants: every particle appears once, in its own cell, ascending per cell.
void expectConsistentCellList(const CellList& cells, const std::vector<Vector>& x) {
    ASSERT_EQ(cells.size(), static_cast<Label>(x.size()));
    const auto start = cells.cellStart();
    ASSERT_EQ(start.size(), static_cast<std::size_t>(cells.numCells()) + 1);
    EXPECT_EQ(start.front(), 0);
    EXPECT_EQ(start.back(), static_cast<Label>(x.size()));
    std::vector<int> seen(x.size(), 0);
    for (Label c = 0; c < cells.numCells(); ++c) {
        const auto members = cells.particlesOf(c);
        EXPECT_TRUE(std::is_sorted(members.begin(), members.end()));
        for (const Label i : members) {
            EXPECT_EQ(cells.cellOf(i), c);
            ++seen[static_cast<std::size_t>(i)];
        }
        EXPECT_EQ(cells.cellIndex(cells.cellCoords(c)), c);
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_EQ(seen[i], 1) << "particle " << i;
        // The documented binning rule: floor((x - xmin) / h), clamped to the last cell.
        const auto coords = cells.cellCoords(cells.cellOf(static_cast<Label>(i)));
        for (int k = 0; k < dim; ++k) {
            const auto ku = static_cast<std::size_t>(k);
            const double t = (x[i][k] - cells.origin()[k]) / cells.cellSize();
            const auto expected =
                std::min(static_cast<Label>(std::floor(t)), cells.cellsPerAxis(k) - 1);
            EXPECT_EQ(coords[ku], expected) << "particle " << i << " axis " << k;
        }
    }
}

std::vector<Vector> applyOrder(const std::vector<Vector>& x, std::span<const Label> newToOld) {
    std::vector<Vector> y(x.size());
    for (std::size_t k = 0; k < x.size(); ++k)
        y[k] = x[static_cast<std::size_t>(newToOld[k])];
    return y;
}

// ---------------------------------------------------------------------------------------------
// Against brute force
// ---------------------------------------------------------------------------------------------

TEST(NeighbourList, MatchesBruteForceOnRandomClouds) {
    const std::uint64_t seeds[] = {1, 2, 3, 20240607};
    const double radii[] = {0.02, 0.05, 0.13};
    const double cellFactors[] = {1.0, 1.37, 3.0};
    for (const auto seed : seeds) {
        // A non-square box away from the origin, with negative coordinates.
        const auto x = randomCloud(seed, 900, Vector(-0.3, 2.0), Vector(0.9, 2.6));
        for (const double radius : radii)
            for (const double factor : cellFactors) {
                SCOPED_TRACE(testing::Message() << "seed " << seed << " radius " << radius
                                                << " cell size " << factor << " r");
                CellList cells;
                cells.build(x, factor * radius);
                expectConsistentCellList(cells, x);
                NeighbourList list;
                list.build(cells, x, radius);
                expectMatchesBruteForce(list, x, radius);
            }
    }
}

TEST(NeighbourList, MatchesBruteForceOnClusteredCloud) {
    // Dense clusters and empty regions: many empty cells and some crowded ones.
    std::mt19937_64 rng(77);
    std::normal_distribution<double> g(0.0, 0.01);
    std::vector<Vector> x;
    const Vector centres[] = {Vector(0.0, 0.0), Vector(0.5, 0.1), Vector(0.2, 0.7)};
    for (const auto& c : centres)
        for (int k = 0; k < 300; ++k) {
            const double gx = g(rng);
            x.push_back(c + Vector(gx, g(rng)));
        }
    CellList cells;
    cells.build(x, 0.012);
    expectConsistentCellList(cells, x);
    NeighbourList list;
    list.build(cells, x, 0.012);
    expectMatchesBruteForce(list, x, 0.012);
}

// ---------------------------------------------------------------------------------------------
// Lattices: faces and exact distances
// ---------------------------------------------------------------------------------------------

TEST(CellList, PointsOnCellFacesLandInTheCellAboveAndTheLastFaceInTheLastCell) {
    // Spacing = cell size, exactly representable: every point lies on cell faces.
    const double h = 0.25;
    const auto x = lattice(9, 5, h, Vector(-1.0, 2.0));
    CellList cells;
    cells.build(x, h);
    EXPECT_EQ(cells.cellsPerAxis(0), 8);
    EXPECT_EQ(cells.cellsPerAxis(1), 4);
    EXPECT_EQ(cells.numCells(), 32);
    EXPECT_EQ(cells.origin(), Vector(-1.0, 2.0));
    for (Label b = 0; b < 5; ++b)
        for (Label a = 0; a < 9; ++a) {
            const Label i = b * 9 + a;
            const auto c = cells.cellCoords(cells.cellOf(i));
            EXPECT_EQ(c[0], std::min<Label>(a, 7)) << "point " << a << "," << b;
            EXPECT_EQ(c[1], std::min<Label>(b, 3)) << "point " << a << "," << b;
        }
    expectConsistentCellList(cells, x);
    // Interior cells hold one point, the last column/row two, the corner cell four.
    EXPECT_EQ(cells.particlesOf(cells.cellIndex({0, 0})).size(), 1u);
    EXPECT_EQ(cells.particlesOf(cells.cellIndex({7, 0})).size(), 2u);
    EXPECT_EQ(cells.particlesOf(cells.cellIndex({7, 3})).size(), 4u);
}

TEST(CellList, InexactSpacingFollowsTheBinningRule) {
    // 0.1 is not representable: the points sit on faces only up to rounding; the bins must
    // still follow floor((x - xmin)/h) clamped, and the neighbour list must stay exact.
    const double h = 0.1;
    const auto x = lattice(31, 17, h, Vector(0.3, -0.7));
    CellList cells;
    cells.build(x, h);
    expectConsistentCellList(cells, x);
    for (const double radius : {0.1, 0.1000000001, 0.15, 0.2}) {
        CellList c2;
        c2.build(x, std::max(radius, h));
        NeighbourList list;
        list.build(c2, x, radius);
        expectMatchesBruteForce(list, x, radius);
    }
}

TEST(NeighbourList, PairsAtExactlyTheRadiusAreExcluded) {
    // Unit lattice: distances 1, sqrt2, 2, sqrt5, ... are exact or correctly rounded.
    const auto x = lattice(15, 15, 1.0);
    const Label centre = 7 * 15 + 7;
    struct Case {
        double radius;
        Label interiorCount;
    };
    // radius 1: distance-1 pairs excluded; 2: the distance-2 pairs excluded; 3: distance 3
    // excluded; 3.1: the r_e of the paper, 28 neighbours on a lattice (METHOD §1).
    for (const Case c : {Case{1.0, 0}, Case{2.0, 8}, Case{3.0, 24}, Case{3.1, 28}}) {
        SCOPED_TRACE(testing::Message() << "radius " << c.radius);
        CellList cells;
        cells.build(x, c.radius);
        NeighbourList list;
        list.build(cells, x, c.radius);
        EXPECT_EQ(list.count(centre), c.interiorCount);
        EXPECT_EQ(list.maxNeighbours(), c.interiorCount);
        expectMatchesBruteForce(list, x, c.radius);
        for (const double r : list.distances())
            EXPECT_LT(r, c.radius);
    }
}

TEST(NeighbourList, FindsPairsThatRoundingBinsTwoCellsApart) {
    // Found by a search over doubles: a and b are closer than h, yet (x - xmin)/h rounds so that
    // they land two cells apart (576.9999999999999 -> cell 576, 578.0 -> cell 578). A plain +/-1
    // stencil misses such pairs; the list must not. One case along x, one along y.
    struct Case {
        double lo, h, a, b;
        Label cellsBeyond;
    };
    const Case cases[] = {
        {0.29057592971221036, 0.007330620079448087, 4.520343715553756, 4.527674335633204, 600},
        {0.31771380207572086, 0.00012914663606692012, 20.15915723421699, 20.159286380853057,
         153700},
    };
    for (int axis = 0; axis < dim; ++axis) {
        const Case& c = cases[axis];
        const auto at = [axis](double s) { return axis == 0 ? Vector(s, 0.0) : Vector(0.0, s); };
        const std::vector<Vector> x{at(c.lo), at(c.a), at(c.b),
                                    at(c.lo + static_cast<double>(c.cellsBeyond) * c.h)};
        CellList cells;
        cells.build(x, c.h);
        const auto ca = cells.cellCoords(cells.cellOf(1))[static_cast<std::size_t>(axis)];
        const auto cb = cells.cellCoords(cells.cellOf(2))[static_cast<std::size_t>(axis)];
        ASSERT_EQ(cb - ca, 2) << "the test case no longer reproduces the rounding";
        ASSERT_LT(distance(x[1], x[2]), c.h);
        NeighbourList list;
        list.build(cells, x, c.h);
        expectMatchesBruteForce(list, x, c.h);
        ASSERT_EQ(list.count(1), 1);
        EXPECT_EQ(list.neighbours(1)[0], 2);
        EXPECT_EQ(list.neighbours(2)[0], 1);
    }
}

TEST(NeighbourList, JitteredLatticeWithPaperRadius) {
    const double dl = 1e-3;
    const auto x = lattice(40, 30, dl, Vector(0.01, -0.02), 0.2 * dl, 5);
    for (const double cellFactor : {1.0, 1.5}) {
        CellList cells;
        cells.build(x, cellFactor * 3.1 * dl);
        NeighbourList list;
        list.build(cells, x, 3.1 * dl);
        expectMatchesBruteForce(list, x, 3.1 * dl);
    }
}

// ---------------------------------------------------------------------------------------------
// Degenerate sets
// ---------------------------------------------------------------------------------------------

TEST(NeighbourList, EmptySet) {
    const std::vector<Vector> x;
    CellList cells;
    cells.build(x, 0.1);
    EXPECT_EQ(cells.size(), 0);
    EXPECT_EQ(cells.numCells(), 0);
    EXPECT_EQ(cells.cellStart().size(), 1u);
    EXPECT_TRUE(cells.sortedOrder().empty());
    NeighbourList list;
    list.build(cells, x, 0.1);
    EXPECT_EQ(list.size(), 0);
    EXPECT_EQ(list.totalPairs(), 0);
    EXPECT_EQ(list.maxNeighbours(), 0);
    ASSERT_EQ(list.offsets().size(), 1u);
    EXPECT_EQ(list.offsets()[0], 0);
    EXPECT_TRUE(list.indices().empty());
}

TEST(NeighbourList, SingleParticle) {
    const std::vector<Vector> x{Vector(3.5, -2.0)};
    CellList cells;
    cells.build(x, 0.1);
    EXPECT_EQ(cells.numCells(), 1);
    EXPECT_EQ(cells.cellOf(0), 0);
    EXPECT_EQ(cells.sortedOrder(), std::vector<Label>{0});
    NeighbourList list;
    list.build(cells, x, 0.1);
    EXPECT_EQ(list.size(), 1);
    EXPECT_EQ(list.count(0), 0);
    EXPECT_EQ(list.totalPairs(), 0);
    EXPECT_TRUE(list.neighbours(0).empty());
}

TEST(NeighbourList, AllParticlesInOneCell) {
    const auto x = randomCloud(11, 60, Vector(1.0, 1.0), Vector(1.05, 1.04));
    CellList cells;
    cells.build(x, 0.1);
    EXPECT_EQ(cells.numCells(), 1);
    EXPECT_EQ(cells.particlesOf(0).size(), x.size());
    std::vector<Label> identity(x.size());
    std::iota(identity.begin(), identity.end(), Label{0});
    EXPECT_EQ(cells.sortedOrder(), identity);
    for (const double radius : {0.1, 0.03}) {
        NeighbourList list;
        list.build(cells, x, radius);
        expectMatchesBruteForce(list, x, radius);
    }
}

TEST(NeighbourList, CoincidentPointsAreNeighboursOfEachOther) {
    const std::vector<Vector> x{Vector(0.2, 0.3), Vector(0.2, 0.3), Vector(5.0, 5.0)};
    CellList cells;
    cells.build(x, 0.5);
    NeighbourList list;
    list.build(cells, x, 0.5);
    ASSERT_EQ(list.count(0), 1);
    ASSERT_EQ(list.count(1), 1);
    EXPECT_EQ(list.neighbours(0)[0], 1);
    EXPECT_EQ(list.neighbours(1)[0], 0);
    EXPECT_EQ(list.distances(0)[0], 0.0);
    EXPECT_EQ(list.separations(1)[0], Vector::Zero());
    EXPECT_EQ(list.count(2), 0);
}

// ---------------------------------------------------------------------------------------------
// Mask, options, ordering
// ---------------------------------------------------------------------------------------------

TEST(NeighbourList, ActiveMaskRemovesParticlesOnBothSides) {
    const auto x = randomCloud(9, 700, Vector(0.0, 0.0), Vector(1.0, 1.0));
    std::mt19937_64 rng(10);
    std::bernoulli_distribution keep(0.7);
    std::vector<std::uint8_t> active(x.size());
    for (auto& a : active)
        a = keep(rng) ? std::uint8_t{1} : std::uint8_t{0};
    CellList cells;
    cells.build(x, 0.08);
    NeighbourList list;
    list.build(cells, x, 0.08, active);
    expectMatchesBruteForce(list, x, 0.08, active);
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!active[i]) {
            EXPECT_EQ(list.count(static_cast<Label>(i)), 0);
        }
        for (const Label j : list.neighbours(static_cast<Label>(i)))
            EXPECT_TRUE(active[static_cast<std::size_t>(j)]);
    }
    // An all-zero mask leaves no pairs; a wrong length is a bug in the caller.
    const std::vector<std::uint8_t> none(x.size(), 0);
    list.build(cells, x, 0.08, none);
    EXPECT_EQ(list.totalPairs(), 0);
    const std::vector<std::uint8_t> tooShort(x.size() - 1, 1);
    EXPECT_THROW(list.build(cells, x, 0.08, tooShort), InternalError);
}

TEST(NeighbourList, GeometryStorageIsOptional) {
    const auto x = randomCloud(4, 300, Vector(0.0, 0.0), Vector(1.0, 1.0));
    CellList cells;
    cells.build(x, 0.1);
    NeighbourList list;
    list.build(cells, x, 0.1, {}, NeighbourList::Options{false, false});
    EXPECT_FALSE(list.hasDistances());
    EXPECT_FALSE(list.hasSeparations());
    EXPECT_TRUE(list.distances().empty());
    EXPECT_TRUE(list.separations(0).empty());
    expectMatchesBruteForce(list, x, 0.1);
    list.build(cells, x, 0.1, {}, NeighbourList::Options{true, false});
    EXPECT_TRUE(list.hasDistances());
    EXPECT_FALSE(list.hasSeparations());
    expectMatchesBruteForce(list, x, 0.1);
}

TEST(CellList, SortedOrderIsAPermutationOrderedByCellThenIndex) {
    const auto x = randomCloud(21, 2000, Vector(-1.0, -1.0), Vector(1.0, 0.5));
    CellList cells;
    cells.build(x, 0.07);
    const std::vector<Label> order = cells.sortedOrder();
    ASSERT_EQ(order.size(), x.size());
    std::vector<Label> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k)
        ASSERT_EQ(sorted[k], static_cast<Label>(k));
    for (std::size_t k = 1; k < order.size(); ++k) {
        const Label a = cells.cellOf(order[k - 1]);
        const Label b = cells.cellOf(order[k]);
        ASSERT_LE(a, b);
        if (a == b) {
            ASSERT_LT(order[k - 1], order[k]);
        }
    }

    // Reordering a ParticleSet by it makes the cell order the identity, and the neighbour
    // list of the reordered set is the old one relabelled.
    ParticleSet set;
    set.resize(static_cast<Label>(x.size()));
    auto& pos = set.add<Vector>(field::position, "m");
    auto& id = set.add<std::int64_t>("originalId", "-");
    for (std::size_t i = 0; i < x.size(); ++i) {
        pos[i] = x[i];
        id[i] = static_cast<std::int64_t>(i);
    }
    set.reorder(order);
    const auto& y = set.get<Vector>(field::position);
    EXPECT_EQ(y, applyOrder(x, order));
    CellList reordered;
    reordered.build(y, 0.07);
    std::vector<Label> identity(x.size());
    std::iota(identity.begin(), identity.end(), Label{0});
    EXPECT_EQ(reordered.sortedOrder(), identity);

    NeighbourList before;
    before.build(cells, x, 0.07);
    NeighbourList after;
    after.build(reordered, y, 0.07);
    EXPECT_EQ(after.totalPairs(), before.totalPairs());
    const auto& oldId = set.get<std::int64_t>("originalId");
    for (std::size_t k = 0; k < y.size(); ++k) {
        std::vector<Label> mapped;
        for (const Label j : after.neighbours(static_cast<Label>(k)))
            mapped.push_back(oldId[static_cast<std::size_t>(j)]);
        std::sort(mapped.begin(), mapped.end());
        const auto expected = before.neighbours(oldId[k]);
        ASSERT_EQ(mapped, std::vector<Label>(expected.begin(), expected.end()));
    }
}

TEST(CellList, PointQueriesAreClampedToTheGrid) {
    const auto x = lattice(5, 4, 1.0);
    CellList cells;
    cells.build(x, 1.0);
    EXPECT_EQ(cells.cellsPerAxis(0), 4);
    EXPECT_EQ(cells.cellsPerAxis(1), 3);
    EXPECT_EQ(cells.coordsOfPoint(Vector(-10.0, 1.5)), (CellList::CellCoords{0, 1}));
    EXPECT_EQ(cells.coordsOfPoint(Vector(2.5, 100.0)), (CellList::CellCoords{2, 2}));
    EXPECT_EQ(cells.coordsOfPoint(Vector(4.0, 3.0)), (CellList::CellCoords{3, 2}));
    EXPECT_EQ(cells.cellOfPoint(Vector(1.0, 1.0)), cells.cellIndex({1, 1}));
}

// ---------------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------------

TEST(CellList, RejectsAbsurdGridsNonFinitePositionsAndBadCellSizes) {
    std::vector<Vector> x = randomCloud(3, 100, Vector(0.0, 0.0), Vector(1.0, 1.0));
    x.push_back(Vector(1.0e6, 1.0e6)); // one particle far away
    CellList cells;
    try {
        cells.build(x, 1e-3);
        FAIL() << "expected fvp::Error";
    } catch (const Error& e) {
        EXPECT_NE(e.hint().find("particles spread over a domain too large for the cell size"),
                  std::string::npos)
            << e.paragraph();
    }
    x.back() = Vector(0.5, std::nan(""));
    EXPECT_THROW(cells.build(x, 0.1), Error);
    x.back() = Vector(std::numeric_limits<double>::infinity(), 0.5);
    EXPECT_THROW(cells.build(x, 0.1), Error);
    x.pop_back();
    EXPECT_THROW(cells.build(x, 0.0), Error);
    EXPECT_THROW(cells.build(x, -1.0), Error);
    EXPECT_THROW(cells.build(x, std::nan("")), Error);
    EXPECT_NO_THROW(cells.build(x, 0.1));
}

TEST(NeighbourList, RejectsCellsSmallerThanTheRadiusAndMismatchedSizes) {
    const auto x = randomCloud(3, 100, Vector(0.0, 0.0), Vector(1.0, 1.0));
    CellList cells;
    cells.build(x, 0.1);
    NeighbourList list;
    EXPECT_THROW(list.build(cells, x, 0.1000001), InternalError);
    EXPECT_THROW(list.build(cells, x, 0.0), InternalError);
    const std::vector<Vector> fewer(x.begin(), x.end() - 1);
    EXPECT_THROW(list.build(cells, fewer, 0.1), InternalError);
    EXPECT_NO_THROW(list.build(cells, x, 0.1));
}

// ---------------------------------------------------------------------------------------------
// Determinism, storage reuse, linear time
// ---------------------------------------------------------------------------------------------

template <class T> bool bitwiseEqual(std::span<const T> a, std::span<const T> b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
}

TEST(NeighbourList, IdenticalForAnyThreadCount) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#else
    // Shuffled jittered lattice: neighbours are not found in ascending order, so the per-particle
    // sort is exercised too.
    auto x = lattice(120, 90, 1.0, Vector::Zero(), 0.3, 8);
    std::mt19937_64 rng(12);
    std::shuffle(x.begin(), x.end(), rng);
    std::vector<std::uint8_t> active(x.size(), 1);
    for (std::size_t i = 0; i < active.size(); i += 7)
        active[i] = 0;

    const int saved = omp_get_max_threads();
    struct Result {
        std::vector<Label> order, offsets, indices;
        std::vector<double> r;
        std::vector<Vector> d;
    };
    const auto run = [&](int threads) {
        omp_set_num_threads(threads);
        CellList cells;
        cells.build(x, 3.1);
        NeighbourList list;
        list.build(cells, x, 3.1, active);
        Result res;
        res.order = cells.sortedOrder();
        res.offsets.assign(list.offsets().begin(), list.offsets().end());
        res.indices.assign(list.indices().begin(), list.indices().end());
        res.r.assign(list.distances().begin(), list.distances().end());
        res.d.assign(list.separations().begin(), list.separations().end());
        return res;
    };
    const Result one = run(1);
    const Result two = run(2);
    const Result three = run(3);
    omp_set_num_threads(saved);
    for (const Result* other : {&two, &three}) {
        EXPECT_EQ(one.order, other->order);
        EXPECT_TRUE(bitwiseEqual<Label>(one.offsets, other->offsets));
        EXPECT_TRUE(bitwiseEqual<Label>(one.indices, other->indices));
        EXPECT_TRUE(bitwiseEqual<double>(one.r, other->r));
        EXPECT_TRUE(bitwiseEqual<Vector>(one.d, other->d));
    }
    EXPECT_GT(one.indices.size(), 20u * x.size());
#endif
}

TEST(NeighbourList, RebuildReusesStorage) {
    auto x = lattice(60, 60, 1.0, Vector::Zero(), 0.2, 3);
    CellList cells;
    cells.build(x, 3.1);
    NeighbourList list;
    list.build(cells, x, 3.1);
    const Label* offsets = list.offsets().data();
    const Label* indices = list.indices().data();
    const double* r = list.distances().data();
    const Vector* d = list.separations().data();
    const Label* sorted = cells.sortedIndices().data();
    // Move the particles a little (the pair count changes by far less than the 1/8 slack).
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (int step = 0; step < 5; ++step) {
        for (auto& p : x) {
            const double dx = u(rng);
            p += Vector(dx, u(rng));
        }
        cells.build(x, 3.1);
        list.build(cells, x, 3.1);
        EXPECT_EQ(cells.sortedIndices().data(), sorted);
        EXPECT_EQ(list.offsets().data(), offsets);
        EXPECT_EQ(list.indices().data(), indices);
        EXPECT_EQ(list.distances().data(), r);
        EXPECT_EQ(list.separations().data(), d);
    }
    expectMatchesBruteForce(list, x, 3.1);
}

TEST(NeighbourList, BuildTimeIsLinearInN) {
    // Per-particle time of a full build (cell list + neighbour list) for N and 8N particles on a
    // jittered lattice at the paper's r_e = 3.1 dl. Robust to a loaded machine: one thread, the
    // two sizes timed alternately so that both see the same load, the minimum of several
    // repetitions, storage reused so that allocation and first-touch page faults are excluded.
#ifdef _OPENMP
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
#endif
    struct Problem {
        std::vector<Vector> x;
        CellList cells;
        NeighbourList list;
        double best = great;
        explicit Problem(std::vector<Vector> points) : x(std::move(points)) {}
        void time() {
            const auto t0 = std::chrono::steady_clock::now();
            cells.build(x, 3.1);
            list.build(cells, x, 3.1);
            const auto t1 = std::chrono::steady_clock::now();
            best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
        }
        double perParticle() const { return best / static_cast<double>(x.size()); }
    };
    Problem small(lattice(64, 64, 1.0, Vector::Zero(), 0.25, 6));   // 4096 particles
    Problem large(lattice(181, 181, 1.0, Vector::Zero(), 0.25, 7)); // 32761 particles, 8.0 N
    small.time();                                                   // warm-up: allocates
    large.time();
    small.best = large.best = great;
    for (int rep = 0; rep < 5; ++rep) {
        small.time();
        large.time();
    }
#ifdef _OPENMP
    omp_set_num_threads(saved);
#endif
    RecordProperty("nsPerParticleSmall", std::to_string(small.perParticle() * 1e9));
    RecordProperty("nsPerParticleLarge", std::to_string(large.perParticle() * 1e9));
    EXPECT_GT(large.list.totalPairs(), 25 * static_cast<Label>(large.x.size()));
    EXPECT_LT(large.perParticle() / small.perParticle(), 3.0)
        << "per-particle time " << small.perParticle() * 1e9 << " ns at N = 4096, "
        << large.perParticle() * 1e9 << " ns at N = 32761";
}

// ---------------------------------------------------------------------------------------------
// Periodic boxes (minimum image)
// ---------------------------------------------------------------------------------------------

TEST(PeriodicBox, MinimumImageAndWrap) {
    const PeriodicBox box(Vector(0.3, -1.0), Vector(10.3, 7.0), {true, false});
    EXPECT_TRUE(box.any());
    EXPECT_DOUBLE_EQ(box.length(0), 10.0);
    // x: shifted into [-L/2, L/2]; y (not periodic): unchanged.
    const Vector d = box.minimumImage(Vector(9.0, 20.0));
    EXPECT_DOUBLE_EQ(d.x(), -1.0);
    EXPECT_EQ(d.y(), 20.0);
    EXPECT_DOUBLE_EQ(box.minimumImage(Vector(-23.5, 0.0)).x(), -3.5);
    // Inside: bitwise unchanged; outside: the representative in [min, max).
    const Vector inside(0.3 + 1e-9, 100.0);
    EXPECT_EQ(box.wrap(inside), inside);
    EXPECT_DOUBLE_EQ(box.wrap(Vector(10.8, 0.0)).x(), 0.8);
    EXPECT_DOUBLE_EQ(box.wrap(Vector(-0.2, 0.0)).x(), 9.8);
    EXPECT_DOUBLE_EQ(box.wrap(Vector(35.3, 0.0)).x(), 5.3);
    EXPECT_EQ(box.wrap(Vector(10.3, 0.0)).x(), 0.3); // the max face is the min face
    const double below = std::nextafter(0.3, -1.0);
    const double w = box.wrap(Vector(below, 0.0)).x();
    EXPECT_TRUE(w >= 0.3 && w < 10.3) << w;
    EXPECT_TRUE(box.holds(Vector(10.3, -50.0)));
    EXPECT_FALSE(box.holds(Vector(10.31, 0.0)));
    // No periodic axis: the identity.
    const PeriodicBox none;
    EXPECT_FALSE(none.any());
    EXPECT_EQ(none.minimumImage(Vector(9.0, 20.0)), Vector(9.0, 20.0));
    EXPECT_EQ(none.wrap(Vector(-7.0, 3.0)), Vector(-7.0, 3.0));
}

/// Brute-force neighbour sets with minimum-image distances.
std::vector<std::vector<Label>> bruteForcePeriodic(const std::vector<Vector>& x, double radius,
                                                   const PeriodicBox& box) {
    std::vector<std::vector<Label>> result(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j == i)
                continue;
            const Vector d = box.minimumImage(x[j] - x[i]);
            if (std::sqrt(d.x() * d.x() + d.y() * d.y()) < radius)
                result[i].push_back(static_cast<Label>(j));
        }
    return result;
}

void expectMatchesPeriodicBruteForce(const NeighbourList& list, const std::vector<Vector>& x,
                                     double radius, const PeriodicBox& box) {
    const auto expected = bruteForcePeriodic(x, radius, box);
    ASSERT_EQ(list.size(), static_cast<Label>(x.size()));
    Label total = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto il = static_cast<Label>(i);
        const auto got = list.neighbours(il);
        ASSERT_EQ(std::vector<Label>(got.begin(), got.end()), expected[i]) << "particle " << i;
        total += static_cast<Label>(got.size());
        const auto r = list.distances(il);
        const auto sep = list.separations(il);
        for (std::size_t p = 0; p < got.size(); ++p) {
            const Vector d = box.minimumImage(x[static_cast<std::size_t>(got[p])] - x[i]);
            EXPECT_EQ(sep[p].x(), d.x()) << "pair " << i << "," << got[p];
            EXPECT_EQ(sep[p].y(), d.y()) << "pair " << i << "," << got[p];
            EXPECT_EQ(r[p], std::sqrt(d.x() * d.x() + d.y() * d.y()));
            EXPECT_LT(r[p], radius);
            EXPECT_LE(std::abs(d.x()), 0.5 * box.length(0) + 1e-12);
        }
    }
    EXPECT_EQ(list.totalPairs(), total);
}

TEST(NeighbourList, PeriodicMatchesMinimumImageBruteForce) {
    struct Case {
        Vector lo, hi;
        std::array<bool, dim> periodic;
        double radius, cellSize;
        std::size_t n;
    };
    // Long boxes, boxes of a few cells (the +/-1 stencil wraps onto all cells of an axis), cells
    // wider than the radius, one axis or both periodic.
    const Case cases[] = {
        {Vector(0.3, -1.0), Vector(20.3, 13.0), {true, false}, 3.1, 3.1, 900},
        {Vector(0.3, -1.0), Vector(20.3, 13.0), {false, true}, 3.1, 3.1, 900},
        {Vector(-5.0, -4.0), Vector(5.0, 9.5), {true, true}, 3.1, 3.1, 700},
        {Vector(0.0, 0.0), Vector(9.4, 9.4), {true, true}, 3.1, 3.1, 300},   // 3 cells per axis
        {Vector(0.0, 0.0), Vector(6.5, 30.0), {true, false}, 3.1, 3.1, 400}, // 2 cells along x
        {Vector(0.0, 0.0), Vector(6.3, 6.3), {true, true}, 3.1, 4.0, 200},   // 1 cell per axis
        {Vector(0.0, 0.0), Vector(25.0, 25.0), {true, true}, 2.0, 3.3, 800}, // cells > radius
    };
    std::uint64_t seed = 40;
    for (const Case& c : cases) {
        const PeriodicBox box(c.lo, c.hi, c.periodic);
        // Points inside the box on periodic axes (some on the faces), beyond it on the others.
        auto x = randomCloud(++seed, c.n, c.lo, c.hi);
        x[0] = c.lo;
        x[1] = c.hi;
        x[2] = Vector(c.hi.x(), c.lo.y());
        std::mt19937_64 rng(seed);
        std::shuffle(x.begin(), x.end(), rng);
        CellList cells;
        cells.build(x, c.cellSize, box);
        for (int k = 0; k < dim; ++k)
            if (c.periodic[static_cast<std::size_t>(k)]) {
                EXPECT_EQ(cells.origin()[k], c.lo[k]);
                EXPECT_GE(cells.cellWidth(k), c.cellSize * (1.0 - 1e-15));
                EXPECT_NEAR(cells.cellWidth(k) * static_cast<double>(cells.cellsPerAxis(k)),
                            c.hi[k] - c.lo[k], 1e-12);
            }
        NeighbourList list;
        list.build(cells, x, c.radius);
        SCOPED_TRACE(fmt::format("box [{}, {}] x [{}, {}], r = {}, h = {}", c.lo.x(), c.hi.x(),
                                 c.lo.y(), c.hi.y(), c.radius, c.cellSize));
        expectMatchesPeriodicBruteForce(list, x, c.radius, box);
        // Reordered by cell, the neighbours come out ascending without the per-particle sort.
        const auto y = applyOrder(x, cells.sortedOrder());
        cells.build(y, c.cellSize, box);
        list.build(cells, y, c.radius);
        expectMatchesPeriodicBruteForce(list, y, c.radius, box);
    }
}

TEST(NeighbourList, FullyPeriodicLatticeHasNoBoundary) {
    // Every node of a 12 x 10 lattice in its own period box has the 28 neighbours of an
    // interior node at r_e = 3.1 dl, with the separations of the infinite lattice.
    const double dl = 1e-3;
    const auto x = lattice(12, 10, dl, Vector(0.5 * dl, 0.5 * dl));
    const PeriodicBox box(Vector::Zero(), Vector(12 * dl, 10 * dl), {true, true});
    CellList cells;
    cells.build(x, 3.1 * dl, box);
    NeighbourList list;
    list.build(cells, x, 3.1 * dl);
    for (Label i = 0; i < list.size(); ++i) {
        ASSERT_EQ(list.count(i), 28) << "particle " << i;
        Vector sum = Vector::Zero();
        for (const Vector& d : list.separations(i))
            sum += d;
        EXPECT_NEAR(sum.norm(), 0.0, 1e-15) << "particle " << i;
    }
    // Periodic in x only: the rows at y = 0.5 dl and 9.5 dl miss the rows beyond, nothing else.
    const PeriodicBox xOnly(Vector::Zero(), Vector(12 * dl, 10 * dl), {true, false});
    cells.build(x, 3.1 * dl, xOnly);
    list.build(cells, x, 3.1 * dl);
    for (Label i = 0; i < list.size(); ++i) {
        const double y = x[static_cast<std::size_t>(i)].y();
        if (y > 3.0 * dl && y < 7.0 * dl)
            EXPECT_EQ(list.count(i), 28) << "particle " << i;
        else
            EXPECT_LT(list.count(i), 28) << "particle " << i;
    }
}

TEST(NeighbourList, PeriodicRejectsShortPeriodsAndPointsOutsideTheBox) {
    const PeriodicBox box(Vector::Zero(), Vector(6.2, 20.0), {true, false});
    std::vector<Vector> x = {Vector(1.0, 1.0), Vector(5.0, 2.0)};
    CellList cells;
    cells.build(x, 3.1, box);
    NeighbourList list;
    EXPECT_THROW(list.build(cells, x, 3.1), Error); // L = 2 r: the image is not unique
    x.push_back(Vector(6.3, 0.0));
    EXPECT_THROW(cells.build(x, 3.1, box), Error);
    x.back() = Vector(-0.01, 0.0);
    EXPECT_THROW(cells.build(x, 3.1, box), Error);
    x.back() = Vector(3.0, -100.0); // the non-periodic axis is not bounded by the box
    EXPECT_NO_THROW(cells.build(x, 3.1, box));
}

TEST(NeighbourList, PeriodicIdenticalForAnyThreadCount) {
#ifndef _OPENMP
    GTEST_SKIP() << "built without OpenMP";
#else
    const PeriodicBox box(Vector::Zero(), Vector(120.0, 90.0), {true, true});
    auto x = lattice(120, 90, 1.0, Vector(0.5, 0.5), 0.3, 9);
    for (auto& p : x)
        p = box.wrap(p);
    std::mt19937_64 rng(13);
    std::shuffle(x.begin(), x.end(), rng);
    const int saved = omp_get_max_threads();
    const auto run = [&](int threads) {
        omp_set_num_threads(threads);
        CellList cells;
        cells.build(x, 3.1, box);
        NeighbourList list;
        list.build(cells, x, 3.1);
        return std::tuple(
            std::vector<Label>(list.offsets().begin(), list.offsets().end()),
            std::vector<Label>(list.indices().begin(), list.indices().end()),
            std::vector<double>(list.distances().begin(), list.distances().end()),
            std::vector<Vector>(list.separations().begin(), list.separations().end()));
    };
    const auto one = run(1);
    const auto two = run(2);
    const auto three = run(3);
    omp_set_num_threads(saved);
    for (const auto* other : {&two, &three}) {
        EXPECT_TRUE(bitwiseEqual<Label>(std::get<0>(one), std::get<0>(*other)));
        EXPECT_TRUE(bitwiseEqual<Label>(std::get<1>(one), std::get<1>(*other)));
        EXPECT_TRUE(bitwiseEqual<double>(std::get<2>(one), std::get<2>(*other)));
        EXPECT_TRUE(bitwiseEqual<Vector>(std::get<3>(one), std::get<3>(*other)));
    }
    // Fully periodic jittered lattice: nobody is short of neighbours.
    const auto& offsets = std::get<0>(one);
    for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
        ASSERT_GE(offsets[i + 1] - offsets[i], 18) << "particle " << i;
#endif
}

// ---------------------------------------------------------------------------------------------
// Verlet candidates: the filtered list is the fresh cell search's, bitwise
// ---------------------------------------------------------------------------------------------

/// Fresh cell search of `x` (the reference a Verlet list must reproduce exactly).
NeighbourList freshList(const std::vector<Vector>& x, double radius, const PeriodicBox& box,
                        const std::vector<std::uint8_t>& active) {
    CellList cells;
    cells.build(x, radius, box);
    NeighbourList list;
    list.build(cells, x, radius, active);
    return list;
}

void expectBitwiseSameList(const NeighbourList& a, const NeighbourList& b, int update) {
    ASSERT_TRUE(bitwiseEqual<Label>(a.offsets(), b.offsets())) << "update " << update;
    ASSERT_TRUE(bitwiseEqual<Label>(a.indices(), b.indices())) << "update " << update;
    ASSERT_TRUE(bitwiseEqual<double>(a.distances(), b.distances())) << "update " << update;
    ASSERT_TRUE(bitwiseEqual<Vector>(a.separations(), b.separations())) << "update " << update;
    ASSERT_EQ(a.maxNeighbours(), b.maxNeighbours()) << "update " << update;
}

/// A random walk of a shuffled jittered lattice (steps of `stepSize`, some particles switched
/// off and on): every update of the Verlet list equals a fresh cell search, and the candidates
/// are reused between the rebuilds that the walk forces.
void walkAndCompare(const PeriodicBox& box, double skin, double stepSize, long& rebuilds,
                    long& updates) {
    const double re = 3.1;
    auto x = lattice(40, 30, 1.0, Vector(0.5, 0.5), 0.3, 21);
    for (auto& p : x)
        p = box.wrap(p);
    std::mt19937_64 rng(5);
    std::shuffle(x.begin(), x.end(), rng);
    std::uniform_real_distribution<double> u(-stepSize, stepSize);
    std::vector<std::uint8_t> active(x.size(), 1);
    VerletNeighbourList verlet;
    verlet.setSkin(skin);
    for (int update = 0; update < 60; ++update) {
        for (auto& p : x) {
            const double dx = u(rng);
            p = box.wrap(p + Vector(dx, u(rng)));
        }
        active[static_cast<std::size_t>(update * 37) % active.size()] ^= 1;
        const NeighbourList& list = verlet.update(x, re, box, active);
        expectBitwiseSameList(list, freshList(x, re, box, active), update);
    }
    rebuilds = verlet.rebuilds();
    updates = verlet.updates();
}

TEST(VerletNeighbourList, EveryUpdateIsTheFreshCellSearchBitwise) {
    long rebuilds = 0, updates = 0;
    // Steps of up to 0.05 dl against a half-skin of 0.25 dl: a rebuild every few updates.
    walkAndCompare(PeriodicBox(), 0.5, 0.05, rebuilds, updates);
    EXPECT_EQ(updates, 60);
    EXPECT_GT(rebuilds, 3);
    EXPECT_LT(rebuilds, 30);
}

TEST(VerletNeighbourList, PeriodicUpdatesAreTheFreshCellSearchBitwise) {
    long rebuilds = 0, updates = 0;
    walkAndCompare(PeriodicBox(Vector::Zero(), Vector(40.0, 30.0), {true, false}), 0.5, 0.05,
                   rebuilds, updates);
    EXPECT_GT(rebuilds, 3);
    EXPECT_LT(rebuilds, 30);
}

TEST(VerletNeighbourList, ZeroSkinSearchesEveryTime) {
    long rebuilds = 0, updates = 0;
    walkAndCompare(PeriodicBox(), 0.0, 0.05, rebuilds, updates);
    EXPECT_EQ(rebuilds, updates);
}

TEST(VerletNeighbourList, MovesBeyondHalfTheSkinForceACellSearch) {
    const double re = 3.1;
    std::vector<Vector> x = lattice(10, 10, 1.0);
    std::vector<std::uint8_t> active(x.size(), 1);
    VerletNeighbourList verlet;
    verlet.setSkin(1.0);
    verlet.update(x, re, PeriodicBox(), active);
    ASSERT_EQ(verlet.rebuilds(), 1);
    x[55] += Vector(0.49, 0.0); // within skin/2: the candidates hold
    verlet.update(x, re, PeriodicBox(), active);
    EXPECT_EQ(verlet.rebuilds(), 1);
    x[55] += Vector(0.02, 0.0); // 0.51 > skin/2 from the reference
    expectBitwiseSameList(verlet.update(x, re, PeriodicBox(), active),
                          freshList(x, re, PeriodicBox(), active), 2);
    EXPECT_EQ(verlet.rebuilds(), 2);
    verlet.update(x, 2.0, PeriodicBox(), active); // another radius: new candidates
    EXPECT_EQ(verlet.rebuilds(), 3);
    EXPECT_THROW(verlet.setSkin(-1.0), InternalError);
}

} // namespace
} // namespace fvp
