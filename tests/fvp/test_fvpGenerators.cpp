// particleGen generators of libfvp (METHOD §5.3, §5.4): fluidBlock, tank and plate place their
// particles on the cell-centred lattice — the paper's water column has 60 x 120 particles, the
// tank's wall layer lies dl/2 outside the physical wall and its dummy layers beyond, the corners
// are filled as square rings, the plate stands on the floor without overlapping it, a tank and
// a fluid block with lines dl/2 inside the plates make a channel with wall rows on them — refuse
// boxes that are not whole cells, and the overlap search finds the first close pair. The
// initial state round-trips through a state file.
#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/preprocessing/InitialParticles.hpp"
#include "libfvp/registerFvpModels.hpp"

#include "FvpTestSupport.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>

namespace fvp {
namespace {

constexpr double dl = 1.0e-3;
constexpr double eps = 1e-12;

/// Run the generators of `yaml` (a `generators:` block) in order on a scene of spacing `dl`
/// and the given lattice.
Scene generate(const std::string& yaml, double spacing = dl,
               SceneLattice lattice = SceneLattice::Square) {
    registerFvpModels();
    ParameterSchema s("test");
    s.modelMap("generators", "particleGenerator");
    const ParameterValues p = s.read(Dictionary::fromString(yaml, "particleGenDict.yaml"));
    Scene scene;
    scene.spacing = spacing;
    scene.lattice = lattice;
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    return scene;
}

/// The message and hint of the InputError `yaml` raises ("" when it raises none).
std::string inputError(const std::string& yaml, double spacing = dl) {
    try {
        generate(yaml, spacing);
    } catch (const InputError& e) {
        return std::string(e.what()) + "\nfix: " + e.hint();
    }
    return {};
}

const std::string paperTank =
    "  tank:\n    type: tank\n    tank: { min: [0, 0], max: [0.26, 0.26] }\n";
const std::string paperWater =
    "  water:\n    type: fluidBlock\n    fluidBlock: { min: [0, 0], max: [0.06, 0.12] }\n";

std::int32_t code(ParticleType t) {
    return static_cast<std::int32_t>(t);
}

/// Index of `x / dl - 1/2` on the lattice (asserts that it is a lattice value).
long cellIndex(double x) {
    const double c = x / dl - 0.5;
    EXPECT_NEAR(c, std::round(c), 1e-9) << "not a cell centre: " << x;
    return std::lround(c);
}

TEST(FvpGenerators, FluidBlockIsThePapersWaterColumn) {
    const Scene s = generate("generators:\n  water:\n    type: fluidBlock\n    fluidBlock: "
                             "{ min: [0, 0], max: [0.06, 0.12], velocity: [0.5, -1] }\n");
    ASSERT_EQ(s.particles.size(), 7200u); // 60 x 120
    EXPECT_TRUE(s.groups.empty());
    Vector lo = Vector::Constant(1.0), hi = Vector::Constant(-1.0);
    for (const auto& p : s.particles) {
        EXPECT_EQ(p.type, code(ParticleType::Fluid));
        EXPECT_EQ(p.group, -1);
        EXPECT_EQ(p.bodyId, -1);
        EXPECT_EQ(p.velocity, Vector(0.5, -1.0));
        cellIndex(p.position.x());
        cellIndex(p.position.y());
        lo = lo.cwiseMin(p.position);
        hi = hi.cwiseMax(p.position);
    }
    EXPECT_NEAR(lo.x(), 0.5 * dl, eps);
    EXPECT_NEAR(lo.y(), 0.5 * dl, eps);
    EXPECT_NEAR(hi.x(), 0.06 - 0.5 * dl, eps);
    EXPECT_NEAR(hi.y(), 0.12 - 0.5 * dl, eps);
    // Rows outer, x inner: particle 61 is the second of the second row.
    EXPECT_NEAR(s.particles[61].position.x(), 1.5 * dl, eps);
    EXPECT_NEAR(s.particles[61].position.y(), 1.5 * dl, eps);
    // A perfect lattice: nearest neighbours at dl, none closer.
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);
    EXPECT_GE(firstParticleOverlap(s.particles, 1.001 * dl).first, 0);
}

TEST(FvpGenerators, FluidBlockRefusesBoxesThatAreNotWholeCells) {
    const std::string bad = inputError("generators:\n  water:\n    type: fluidBlock\n    "
                                       "fluidBlock: { min: [0, 0], max: [0.0605, 0.12] }\n");
    EXPECT_NE(bad.find("max.x - min.x = 0.0605 m is not a whole number of particle spacings"),
              std::string::npos)
        << bad;
    EXPECT_NE(bad.find("0.5 dl"), std::string::npos) << bad;
    EXPECT_NE(bad.find("max.x = 0.06 or 0.061"), std::string::npos) << bad;
    const std::string badY = inputError("generators:\n  water:\n    type: fluidBlock\n    "
                                        "fluidBlock: { min: [0, 0.0001], max: [0.06, 0.12] }\n");
    EXPECT_NE(badY.find("max.y - min.y"), std::string::npos) << badY;
    EXPECT_NE(badY.find("0.9 dl"), std::string::npos) << badY;
    // Within 1e-6 dl is whole.
    EXPECT_EQ(generate("generators:\n  water:\n    type: fluidBlock\n    fluidBlock: "
                       "{ min: [0, 0], max: [0.0100000000001, 0.01] }\n")
                  .particles.size(),
              100u);
    const std::string empty = inputError("generators:\n  water:\n    type: fluidBlock\n    "
                                         "fluidBlock: { min: [0, 0], max: [0.06, 0] }\n");
    EXPECT_NE(empty.find("less than one particle spacing"), std::string::npos) << empty;
    const std::string noSpacing = inputError("generators:\n" + paperWater, 0.0);
    EXPECT_NE(noSpacing.find("generator 'water' (fluidBlock) makes particles, but the particle "
                             "spacing is not set"),
              std::string::npos)
        << noSpacing;
}

TEST(FvpGenerators, TankLayersAreCellCentredWithFilledCorners) {
    const Scene s = generate("generators:\n" + paperTank);
    ASSERT_EQ(s.groups, (std::vector<std::string>{"tank.floor", "tank.left", "tank.right"}));
    std::map<std::int32_t, std::size_t> perGroup, perType;
    for (const auto& p : s.particles) {
        ++perGroup[p.group];
        ++perType[p.type];
        EXPECT_EQ(p.bodyId, -1);
        EXPECT_EQ(p.velocity, Vector::Zero());
        // Cell index outside the walls: -1 is the first layer beyond x = 0 (y = 0), 260 beyond
        // x = 0.26.
        const long i = cellIndex(p.position.x()), j = cellIndex(p.position.y());
        const long m = i < 0 ? -1 - i : (i >= 260 ? i - 260 : -1); // layer beyond a side wall
        const long k = j < 0 ? -1 - j : -1;                        // layer below the floor
        ASSERT_TRUE(m >= 0 || k >= 0) << "particle inside the tank at " << p.position.transpose();
        ASSERT_LT(std::max(m, k), 3);
        EXPECT_LT(j, 260) << "side walls end at max.y";
        // Square rings: wall type in ring 0, dummy beyond; corners belong to the floor.
        const long ring = std::max(m, k);
        EXPECT_EQ(p.type, code(ring == 0 ? ParticleType::Wall : ParticleType::Dummy))
            << p.position.transpose();
        const std::int32_t group = k >= 0 ? 0 : (i < 0 ? 1 : 2);
        EXPECT_EQ(p.group, group) << p.position.transpose();
    }
    EXPECT_EQ(perGroup[0], 3u * (260u + 6u)); // 798
    EXPECT_EQ(perGroup[1], 3u * 260u);
    EXPECT_EQ(perGroup[2], 3u * 260u);
    EXPECT_EQ(perType[code(ParticleType::Wall)], 262u + 2u * 260u); // 782
    EXPECT_EQ(perType[code(ParticleType::Dummy)], s.particles.size() - 782u);
    // The floor rows at -dl/2 (wall), -3dl/2 and -5dl/2 (dummy), in order, x ascending.
    const auto& f = s.particles;
    EXPECT_NEAR(f[3].position.x(), 0.5 * dl, eps); // after the 3 corner particles
    EXPECT_NEAR(f[3].position.y(), -0.5 * dl, eps);
    EXPECT_EQ(f[3].type, code(ParticleType::Wall));
    EXPECT_NEAR(f[266 + 3].position.y(), -1.5 * dl, eps);
    EXPECT_EQ(f[266 + 3].type, code(ParticleType::Dummy));
    EXPECT_NEAR(f[2 * 266 + 3].position.y(), -2.5 * dl, eps);
    EXPECT_EQ(f[2 * 266 + 3].type, code(ParticleType::Dummy));
    // Corner particles of the first row: (-5dl/2, -dl/2) dummy, (-dl/2, -dl/2) wall.
    EXPECT_NEAR(f[0].position.x(), -2.5 * dl, eps);
    EXPECT_EQ(f[0].type, code(ParticleType::Dummy));
    EXPECT_NEAR(f[2].position.x(), -0.5 * dl, eps);
    EXPECT_EQ(f[2].type, code(ParticleType::Wall));
    EXPECT_NEAR(f[265].position.x(), 0.26 + 2.5 * dl, eps);
    // Side walls: the left wall's first row is x = -5dl/2, -3dl/2, -dl/2 at y = dl/2.
    const std::size_t left = 798;
    EXPECT_NEAR(f[left].position.x(), -2.5 * dl, eps);
    EXPECT_NEAR(f[left + 2].position.x(), -0.5 * dl, eps);
    EXPECT_NEAR(f[left + 2].position.y(), 0.5 * dl, eps);
    EXPECT_EQ(f[left + 2].type, code(ParticleType::Wall));
    EXPECT_NEAR(f[left + 3 * 259 + 2].position.y(), 0.26 - 0.5 * dl, eps);
    const std::size_t right = left + 780;
    EXPECT_NEAR(f[right].position.x(), 0.26 + 0.5 * dl, eps);
    EXPECT_EQ(f[right].type, code(ParticleType::Wall));
    // A lattice: no pair closer than dl.
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);
}

/// `generate` on the triangular lattice of origin (0, 0).
Scene generateTriangular(const std::string& yaml, double spacing) {
    return generate(yaml, spacing, SceneLattice::Triangular);
}

TEST(FvpGenerators, TriangularWaterAndTankMeshAndCompleteEveryStencil) {
    // The hydrostatic tank of docs/validation/hydrostatic.md on the triangular lattice (what
    // tutorials/fvp/hydrostaticTank/triangularTank.py built by hand): water 0.06 x 0.12 m, walls
    // to 0.15 m, dl = 2 mm.
    const double d = 2.0e-3;
    const Scene s = generateTriangular(
        "generators:\n"
        "  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0.12] } }\n"
        "  tank: { type: tank, tank: { min: [0, 0], max: [0.06, 0.15] } }\n",
        d);
    const TriangularLattice lattice(d, Vector::Zero());
    EXPECT_NEAR(lattice.side * lattice.row, d * d, 1e-18); // area dl^2 per node
    std::vector<Vector> fluid, all;
    std::map<std::int32_t, std::size_t> perType;
    double lowestFluid = 1.0;
    for (const auto& p : s.particles) {
        all.push_back(p.position);
        ++perType[p.type];
        if (p.type == code(ParticleType::Fluid)) {
            fluid.push_back(p.position);
            lowestFluid = std::min(lowestFluid, p.position.y());
            EXPECT_TRUE(p.position.x() > 0.0 && p.position.x() < 0.06 && p.position.y() > 0.0 &&
                        p.position.y() < 0.12)
                << p.position.transpose();
        } else {
            EXPECT_FALSE(p.position.x() > 0.0 && p.position.x() < 0.06 && p.position.y() > 0.0)
                << "boundary inside the tank at " << p.position.transpose();
            EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
        }
    }
    EXPECT_NEAR(lowestFluid, 0.5 * lattice.row, 1e-15); // h/2 above the floor line
    // N dl^2 is the water's area to within a row and a column of nodes.
    EXPECT_NEAR(static_cast<double>(fluid.size()) * d * d, 0.06 * 0.12, (0.06 + 0.12) * d);
    EXPECT_EQ(perType.size(), 3u); // fluid, wall, dummy
    // One lattice: no pair closer than its side a.
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * lattice.side).first, -1);
    // Every fluid particle more than r_e below the surface has the triangular lattice's n0:
    // the wall and dummy layers complete its stencil at the floor and in the zig-zag walls.
    const auto kernel = test::makeKernel("fvpAsin", 3.1, d, "triangular");
    std::size_t checked = 0, atWalls = 0;
    for (const Vector& x : fluid) {
        if (x.y() > 0.12 - kernel->cutoff() - lattice.row)
            continue;
        double n = 0.0;
        for (const Vector& y : all)
            if (&y != &x && (y - x).norm() > 0.0)
                n += kernel->weight((y - x).norm());
        EXPECT_NEAR(n, kernel->n0(), 1e-9 * kernel->n0()) << "at " << x.transpose();
        ++checked;
        if (x.x() < kernel->cutoff() || x.x() > 0.06 - kernel->cutoff() || x.y() < kernel->cutoff())
            ++atWalls;
    }
    EXPECT_GT(checked, 1000u);
    EXPECT_GT(atWalls, 300u);
    // Corner rings: the wall layer turns the corner (ring 0), the dummies beyond.
    for (const auto& p : s.particles) {
        if (p.type == code(ParticleType::Fluid))
            continue;
        const double mx = p.position.x() <= 0.0    ? -p.position.x() / lattice.side
                          : p.position.x() >= 0.06 ? (p.position.x() - 0.06) / lattice.side
                                                   : -1.0;
        const double ky = p.position.y() <= 0.0 ? -p.position.y() / lattice.row : -1.0;
        const double ring = std::max(std::floor(mx), std::floor(ky));
        EXPECT_LT(ring, 3.0);
        EXPECT_EQ(p.type, code(ring < 1.0 ? ParticleType::Wall : ParticleType::Dummy))
            << p.position.transpose();
        EXPECT_EQ(p.group, ky >= 0.0 ? 0 : (p.position.x() <= 0.0 ? 1 : 2));
    }
}

TEST(FvpGenerators, TriangularLatticeRefusesAFloorOffTheRowLinesAndEmptyBlocksAndPlates) {
    const double d = 2.0e-3;
    const auto message = [&](const std::string& yaml) {
        try {
            generateTriangular(yaml, d);
        } catch (const InputError& e) {
            return std::string(e.what()) + "\nfix: " + e.hint();
        }
        return std::string();
    };
    const std::string off =
        message("generators:\n  tank: { type: tank, tank: { min: [0, 0.001], max: [0.06, 0.15] } "
                "}\n");
    EXPECT_NE(off.find("not halfway between two rows"), std::string::npos) << off;
    EXPECT_NE(off.find("latticeOrigin"), std::string::npos) << off;
    // The top line of a closed tank is checked too; an open tank's is not.
    EXPECT_NE(message("generators:\n  tank: { type: tank, tank: { min: [0, 0], max: [0.06, 0.15], "
                      "walls: [floor, left, right, top] } }\n")
                  .find("the top line"),
              std::string::npos);
    EXPECT_EQ(message("generators:\n  tank: { type: tank, tank: { min: [0, 0], max: [0.06, 0.15] "
                      "} }\n"),
              "");
    const std::string empty = message(
        "generators:\n  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0] } "
        "}\n");
    EXPECT_NE(empty.find("holds no node of the triangular lattice"), std::string::npos) << empty;
    const std::string plate = message(
        "generators:\n  plate: { type: plate, plate: { x: 0.06, bottom: 0, top: 0.0005 } }\n");
    EXPECT_NE(plate.find("no row of the triangular lattice"), std::string::npos) << plate;
}

TEST(FvpGenerators, TriangularPlateHoldsTheWaterWithCompleteStencils) {
    // The paper's dam (damBreakPlate, damBreakCylinders) on the triangular lattice: water 0.06 x
    // 0.12 m in the 0.26 m tank, the plate's wet face at x = 0.06 m, dl = 2 mm.
    const double d = 2.0e-3;
    const Scene s = generateTriangular(
        "generators:\n"
        "  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0.12] } }\n"
        "  tank: { type: tank, tank: { min: [0, 0], max: [0.26, 0.26] } }\n"
        "  plate: { type: plate, plate: { x: 0.06, bottom: 0, top: 0.14 } }\n",
        d);
    const TriangularLattice lattice(d, Vector::Zero());
    const std::int32_t plateGroup = s.findGroup("plate");
    ASSERT_GE(plateGroup, 0);
    std::vector<Vector> fluid, all;
    std::map<long, std::vector<double>> plateRows; // row index -> x of its plate nodes
    for (const auto& p : s.particles) {
        all.push_back(p.position);
        if (p.type == code(ParticleType::Fluid))
            fluid.push_back(p.position);
        if (p.group != plateGroup)
            continue;
        const double m = std::floor((p.position.x() - 0.06) / lattice.side);
        EXPECT_GE(m, 0.0) << p.position.transpose();
        EXPECT_LT(m, 3.0) << p.position.transpose();
        EXPECT_EQ(p.type, code(m < 1.0 ? ParticleType::Plate : ParticleType::Dummy))
            << p.position.transpose();
        EXPECT_EQ(p.normal, Vector(-1.0, 0.0));
        EXPECT_GT(p.position.y(), 0.0);
        EXPECT_LT(p.position.y(), 0.14);
        const double j = p.position.y() / lattice.row - 0.5;
        EXPECT_NEAR(j, std::round(j), 1e-9) << "off the lattice's rows: " << p.position.transpose();
        plateRows[std::lround(j)].push_back(p.position.x());
    }
    // Every row below 0.14 m, three nodes each (one per layer): a zig-zag face.
    EXPECT_EQ(plateRows.size(), static_cast<std::size_t>(lattice.firstRowAbove(0.14)));
    for (const auto& [j, xs] : plateRows)
        EXPECT_EQ(xs.size(), 3u) << "row " << j;
    // One lattice: no pair closer than its side.
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * lattice.side).first, -1);
    // Every fluid particle more than r_e below the surface has n0: the plate completes the
    // stencil at the wet face as the tank's walls do at theirs.
    const auto kernel = test::makeKernel("fvpAsin", 3.1, d, "triangular");
    std::size_t atPlate = 0;
    for (const Vector& x : fluid) {
        if (x.y() > 0.12 - kernel->cutoff() - lattice.row)
            continue;
        double n = 0.0;
        for (const Vector& y : all)
            if ((y - x).norm() > 0.0)
                n += kernel->weight((y - x).norm());
        EXPECT_NEAR(n, kernel->n0(), 1e-9 * kernel->n0()) << "at " << x.transpose();
        atPlate += x.x() > 0.06 - kernel->cutoff();
    }
    EXPECT_GT(atPlate, 100u);
}

TEST(FvpGenerators, TankWithTopAndTwoWallLayers) {
    const Scene s = generate("generators:\n  box:\n    type: tank\n    tank: { min: [0, 0], max: "
                             "[0.01, 0.02], wallLayers: 2, dummyLayers: 1, walls: [left, right, "
                             "floor, top] }\n");
    ASSERT_EQ(s.groups,
              (std::vector<std::string>{"box.floor", "box.left", "box.right", "box.top"}));
    std::map<std::int32_t, std::size_t> perGroup;
    std::size_t wall = 0;
    for (const auto& p : s.particles) {
        ++perGroup[p.group];
        wall += p.type == code(ParticleType::Wall);
    }
    EXPECT_EQ(perGroup[0], 3u * (10u + 6u));
    EXPECT_EQ(perGroup[1], 3u * 20u);
    EXPECT_EQ(perGroup[2], 3u * 20u);
    EXPECT_EQ(perGroup[3], 3u * (10u + 6u));
    // Rings 0 and 1 are wall: 2 (10 + 2*2) per horizontal wall, 2 * 20 per side wall.
    EXPECT_EQ(wall, 2u * 2u * 14u + 2u * 2u * 20u);
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);
    // A floor alone has no corners.
    EXPECT_EQ(generate("generators:\n  f:\n    type: tank\n    tank: { min: [0, 0], max: [0.01, "
                       "0.02], walls: [floor] }\n")
                  .particles.size(),
              30u);
    EXPECT_NE(inputError("generators:\n  f:\n    type: tank\n    tank: { min: [0, 0], max: [0.01, "
                         "0.02], walls: [floor, floor] }\n")
                  .find("listed twice"),
              std::string::npos);
}

TEST(FvpGenerators, ChannelWithWallRowsOnThePlates) {
    // tutorials/fvp/poiseuille: plates y = 0 and y = L = 20 dl, a period of 12 dl along x. The
    // tank and the fluid block get the lines y = dl/2 and L - dl/2, so that the tank's wall rows
    // (dl/2 outside its lines) lie on the plates and 19 fluid rows at y = dl .. 19 dl fill the
    // gap; every particle lies in [0, 12 dl) along x (the periodic box), one lattice throughout.
    const double L = 20 * dl;
    const Scene s = generate(
        fmt::format("generators:\n"
                    "  water:\n    type: fluidBlock\n"
                    "    fluidBlock: {{ min: [0, {0}], max: [{1}, {2}] }}\n"
                    "  walls:\n    type: tank\n"
                    "    tank: {{ min: [0, {0}], max: [{1}, {2}], walls: [floor, top] }}\n",
                    0.5 * dl, 12 * dl, L - 0.5 * dl));
    ASSERT_EQ(s.groups, (std::vector<std::string>{"walls.floor", "walls.top"}));
    std::map<long, std::map<std::int32_t, int>> rows; // row y/dl -> type -> count
    for (const auto& p : s.particles) {
        const double k = p.position.y() / dl;
        ASSERT_NEAR(k, std::round(k), 1e-9) << "not on a row y = k dl: " << p.position.y();
        EXPECT_GE(p.position.x(), 0.0);
        EXPECT_LT(p.position.x(), 12 * dl);
        ++rows[std::lround(k)][p.type];
    }
    ASSERT_EQ(rows.size(), 19u + 2u * 3u); // 19 fluid rows, wall + 2 dummy rows per plate
    for (const auto& [k, types] : rows) {
        const std::int32_t expected = k >= 1 && k <= 19     ? code(ParticleType::Fluid)
                                      : (k == 0 || k == 20) ? code(ParticleType::Wall)
                                                            : code(ParticleType::Dummy);
        ASSERT_EQ(types.size(), 1u) << "row " << k;
        EXPECT_EQ(types.begin()->first, expected) << "row " << k;
        EXPECT_EQ(types.begin()->second, 12) << "row " << k;
    }
    EXPECT_EQ(rows.begin()->first, -2);
    EXPECT_EQ(rows.rbegin()->first, 22);
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);
}

TEST(FvpGenerators, PlateStandsOnTheFloorBesideTheWater) {
    const Scene s = generate("generators:\n" + paperTank + paperWater +
                             "  plate:\n    type: plate\n    plate: { x: 0.06, bottom: 0, top: "
                             "0.14 }\n");
    ASSERT_EQ(s.groups,
              (std::vector<std::string>{"tank.floor", "tank.left", "tank.right", "plate"}));
    const std::size_t begin = 2358 + 7200;
    ASSERT_EQ(s.particles.size(), begin + 3u * 140u);
    std::size_t plate = 0;
    for (std::size_t n = begin; n < s.particles.size(); ++n) {
        const auto& p = s.particles[n];
        EXPECT_EQ(p.group, 3);
        const long i = cellIndex(p.position.x()) - 60, j = cellIndex(p.position.y());
        ASSERT_GE(i, 0);
        ASSERT_LT(i, 3);
        ASSERT_GE(j, 0);
        ASSERT_LT(j, 140);
        EXPECT_EQ(p.type, code(i == 0 ? ParticleType::Plate : ParticleType::Dummy));
        plate += p.type == code(ParticleType::Plate);
    }
    EXPECT_EQ(plate, 140u);
    EXPECT_NEAR(s.particles[begin].position.x(), 0.06 + 0.5 * dl, eps);
    EXPECT_NEAR(s.particles[begin].position.y(), 0.5 * dl, eps);
    // Tank, water and plate on one lattice: no pair closer than dl.
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);
    // On the left side the layers mirror, x ascending.
    const Scene l = generate("generators:\n  p:\n    type: plate\n    plate: { x: 0.06, bottom: 0, "
                             "top: 0.002, side: left, dummyLayers: 1 }\n");
    ASSERT_EQ(l.particles.size(), 4u);
    EXPECT_NEAR(l.particles[0].position.x(), 0.06 - 1.5 * dl, eps);
    EXPECT_EQ(l.particles[0].type, code(ParticleType::Dummy));
    EXPECT_NEAR(l.particles[1].position.x(), 0.06 - 0.5 * dl, eps);
    EXPECT_EQ(l.particles[1].type, code(ParticleType::Plate));
    EXPECT_NE(inputError("generators:\n  p:\n    type: plate\n    plate: { x: 0.06, bottom: 0, "
                         "top: 0.1405 }\n")
                  .find("top - bottom = 0.1405 m is not a whole number"),
              std::string::npos);
}

TEST(FvpGenerators, OverlapSearchFindsTheFirstClosePair) {
    std::vector<ParticleSpec> p(4);
    p[0].position = Vector(0, 0);
    p[1].position = Vector(1, 1);
    p[2].position = Vector(1.0004, 1);
    p[3].position = Vector(0.0003, 0.0003);
    EXPECT_EQ(firstParticleOverlap(p, 5e-4), (std::pair<long, long>{0, 3}));
    p[3].position = Vector(0.0005, 0); // exactly at the distance is allowed
    EXPECT_EQ(firstParticleOverlap(p, 5e-4), (std::pair<long, long>{1, 2}));
    EXPECT_EQ(firstParticleOverlap(p, 0.0).first, -1);
    EXPECT_EQ(firstParticleOverlap({}, 5e-4).first, -1);
    // Against brute force on a random cloud, including negative and far-apart coordinates.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    std::vector<ParticleSpec> cloud(400);
    for (auto& q : cloud) {
        const double y = u(rng); // sequenced (argument order is unspecified), gcc's order
        q.position = Vector(u(rng), y);
    }
    cloud.back().position = Vector(1e3, -1e3);
    for (double d : {1e-4, 1e-3, 3e-3}) {
        std::pair<long, long> brute{-1, -1};
        for (long i = 0; i < 400 && brute.first < 0; ++i)
            for (long j = i + 1; j < 400; ++j)
                if ((cloud[static_cast<std::size_t>(i)].position -
                     cloud[static_cast<std::size_t>(j)].position)
                        .norm() < d) {
                    brute = {i, j};
                    break;
                }
        EXPECT_EQ(firstParticleOverlap(cloud, d), brute) << d;
    }
    // A fluid block reaching into the tank's left wall layer.
    const Scene s = generate("generators:\n" + paperTank +
                             "  water:\n    type: fluidBlock\n    fluidBlock: { min: [-0.001, 0], "
                             "max: [0.06, 0.12] }\n");
    const auto [i, j] = firstParticleOverlap(s.particles, 0.5 * dl);
    ASSERT_GE(i, 0);
    EXPECT_EQ(s.particles[static_cast<std::size_t>(i)].group, 1); // tank.left
    EXPECT_EQ(s.particles[static_cast<std::size_t>(j)].type, code(ParticleType::Fluid));
}

TEST(FvpGenerators, GroupsAreUnique) {
    Scene s;
    EXPECT_EQ(s.addGroup("a"), 0);
    EXPECT_EQ(s.addGroup("b"), 1);
    EXPECT_EQ(s.findGroup("b"), 1);
    EXPECT_EQ(s.findGroup("c"), -1);
    EXPECT_THROW(s.addGroup("a"), Error);
}

TEST(FvpGenerators, InitialParticlesRoundTripThroughAStateFile) {
    const Scene s = generate("generators:\n" + paperTank + paperWater);
    StateWriter w;
    writeInitialParticles(s, w);
    const auto file =
        std::filesystem::temp_directory_path() /
        fmt::format("fvpGenerators_{}.fvp", ::testing::UnitTest::GetInstance()->random_seed());
    w.write(file);
    const StateReader r = StateReader::read(file);
    std::filesystem::remove(file);
    EXPECT_EQ(r.getReal("particles.spacing"), dl);
    EXPECT_EQ(r.getString("particles.groups"), "tank.floor\ntank.left\ntank.right");
    ParticleSet set;
    r.getParticles("particles", set);
    ASSERT_EQ(set.size(), static_cast<Label>(s.particles.size()));
    const auto& x = set.get<Vector>(field::position);
    const auto& v = set.get<Vector>(field::velocity);
    const auto& pr = set.get<double>(field::pressure);
    const auto& t = set.get<std::int32_t>(field::type);
    const auto& g = set.get<std::int32_t>("group");
    const auto& b = set.get<std::int64_t>(field::bodyId);
    for (std::size_t n = 0; n < s.particles.size(); ++n) {
        EXPECT_EQ(x[n], s.particles[n].position);
        EXPECT_EQ(v[n], Vector::Zero());
        EXPECT_EQ(pr[n], 0.0);
        EXPECT_EQ(t[n], s.particles[n].type);
        EXPECT_EQ(g[n], s.particles[n].group);
        EXPECT_EQ(b[n], -1);
    }
    EXPECT_EQ(set.field(field::position).info.unit, "m");
    EXPECT_EQ(set.field("group").info.type, FieldType::Int32);
}

// -- fluidBlock with a surface profile ------------------------------------------------------------

/// A fluidBlock 20 x 10 cells (dl = 1 mm) with the surface block `surface` (YAML flow map).
std::string surfaceBlock(const std::string& surface) {
    return "generators:\n  water:\n    type: fluidBlock\n    fluidBlock: { min: [0, 0], max: "
           "[0.02, 0.01], surface: " +
           surface + " }\n";
}

TEST(FvpGenerators, FluidBlockSurfaceFillsTheCellsBelowTheProfile) {
    // y_top(x) = 0.01 + 0.003 cos(2 pi x / 0.04): a crest at x = 0, a trough at x = 0.02 (the
    // first sloshing mode of a tank of length 0.02, lambda = 2 L).
    const double A = 0.003, lambda = 0.04, pi = std::acos(-1.0);
    const Scene s = generate(surfaceBlock("{ amplitude: 0.003, wavelength: 0.04 }"));
    std::map<long, long> perColumn, topRow;
    for (const auto& p : s.particles) {
        EXPECT_EQ(p.type, code(ParticleType::Fluid));
        EXPECT_EQ(p.group, -1);
        const long i = cellIndex(p.position.x()), j = cellIndex(p.position.y());
        ASSERT_GE(i, 0);
        ASSERT_LT(i, 20);
        ASSERT_GE(j, 0);
        ++perColumn[i];
        topRow[i] = std::max(topRow[i], j);
        // Strictly below the profile at the cell centre.
        EXPECT_LT(p.position.y(), 0.01 + A * std::cos(2.0 * pi * p.position.x() / lambda));
    }
    ASSERT_EQ(perColumn.size(), 20u);
    long total = 0;
    for (long i = 0; i < 20; ++i) {
        // Whole columns from the floor up to the last centre below the profile.
        const double top =
            0.01 + A * std::cos(2.0 * pi * (static_cast<double>(i) + 0.5) * dl / lambda);
        const long expected = std::lround(std::ceil(top / dl - 0.5));
        EXPECT_EQ(perColumn[i], expected) << "column " << i;
        EXPECT_EQ(topRow[i], expected - 1) << "column " << i;
        total += expected;
    }
    EXPECT_EQ(s.particles.size(), static_cast<std::size_t>(total));
    // The crest column reaches 0.01 + 0.003 * 0.9969 = 12.99 mm: 13 cells; the trough 7.
    EXPECT_EQ(perColumn[0], 13);
    EXPECT_EQ(perColumn[19], 7);
    // Antisymmetric about the middle (cos(pi - a) = -cos a): the volume is the box's.
    EXPECT_EQ(total, 200);
    // Rows outer, x inner, as the plain box: the first row is complete and in x order.
    for (std::size_t n = 0; n < 20; ++n) {
        EXPECT_NEAR(s.particles[n].position.x(), (static_cast<double>(n) + 0.5) * dl, eps);
        EXPECT_NEAR(s.particles[n].position.y(), 0.5 * dl, eps);
    }
    EXPECT_EQ(firstParticleOverlap(s.particles, 0.999 * dl).first, -1);

    // phase pi: the trough at x = 0.
    const Scene flipped =
        generate(surfaceBlock("{ amplitude: 0.003, wavelength: 0.04, phase: 3.141592653589793 }"));
    std::map<long, long> flippedColumn;
    for (const auto& p : flipped.particles)
        ++flippedColumn[cellIndex(p.position.x())];
    EXPECT_EQ(flippedColumn[0], 7);
    EXPECT_EQ(flippedColumn[19], 13);

    // A = 0 is the plain box, particle for particle.
    const Scene flat = generate(surfaceBlock("{ amplitude: 0, wavelength: 0.04 }"));
    const Scene box = generate("generators:\n  water:\n    type: fluidBlock\n    fluidBlock: "
                               "{ min: [0, 0], max: [0.02, 0.01] }\n");
    ASSERT_EQ(flat.particles.size(), 200u);
    ASSERT_EQ(box.particles.size(), 200u);
    for (std::size_t n = 0; n < 200; ++n)
        EXPECT_EQ(flat.particles[n].position, box.particles[n].position) << n;

    // A short wavelength on a box that does not start at 0: x is measured from min.x.
    const Scene shifted = generate(
        "generators:\n  water:\n    type: fluidBlock\n    fluidBlock: { min: [0.1, 0.2], max: "
        "[0.104, 0.21], velocity: [0, 0.5], surface: { amplitude: 0.002, wavelength: 0.004 } }\n");
    std::map<long, long> shiftedColumn;
    for (const auto& p : shifted.particles) {
        EXPECT_EQ(p.velocity, Vector(0.0, 0.5));
        ++shiftedColumn[std::lround((p.position.x() - 0.1) / dl - 0.5)];
    }
    // top = 0.21 + 0.002 cos(2 pi (i + 1/2) / 4): 0.2114, 0.2086, 0.2086, 0.2114 -> 11, 9, 9, 11.
    EXPECT_EQ(shiftedColumn, (std::map<long, long>{{0, 11}, {1, 9}, {2, 9}, {3, 11}}));
}

TEST(FvpGenerators, FluidBlockSurfaceIsValidated) {
    // A = half the depth (0.005 m) or more is refused, at the amplitude.
    const std::string deep = inputError(surfaceBlock("{ amplitude: 0.005, wavelength: 0.04 }"));
    EXPECT_NE(deep.find("the surface amplitude A = 0.005 m is not below half the depth "
                        "(max.y - min.y)/2 = 0.005 m"),
              std::string::npos)
        << deep;
    EXPECT_NE(deep.find("use A < 0.005 m"), std::string::npos) << deep;
    EXPECT_EQ(inputError(surfaceBlock("{ amplitude: 0.0049, wavelength: 0.04 }")), "");
    // lambda > 0 and A >= 0.
    const std::string zero = inputError(surfaceBlock("{ amplitude: 0.001, wavelength: 0 }"));
    EXPECT_NE(zero.find("value 0 of 'wavelength' is out of range: must be > 0"), std::string::npos)
        << zero;
    EXPECT_NE(inputError(surfaceBlock("{ amplitude: 0.001, wavelength: -0.04 }"))
                  .find("'wavelength' is out of range"),
              std::string::npos);
    EXPECT_NE(inputError(surfaceBlock("{ amplitude: -0.001, wavelength: 0.04 }"))
                  .find("'amplitude' is out of range: must be >= 0"),
              std::string::npos);
    // Both amplitude and wavelength are needed; unknown entries are refused.
    const std::string noLambda = inputError(surfaceBlock("{ amplitude: 0.001 }"));
    EXPECT_NE(noLambda.find("the surface profile needs 'wavelength'"), std::string::npos)
        << noLambda;
    EXPECT_NE(inputError(surfaceBlock("{ wavelength: 0.04 }")).find("needs 'amplitude'"),
              std::string::npos);
    EXPECT_NE(inputError(surfaceBlock("{ amplitude: 0.001, wavelength: 0.04, wavenumber: 1 }"))
                  .find("unknown entry 'wavenumber'"),
              std::string::npos);
    // The box must still be whole cells.
    EXPECT_NE(inputError("generators:\n  water:\n    type: fluidBlock\n    fluidBlock: { min: [0, "
                         "0], max: [0.0205, 0.01], surface: { amplitude: 0.001, wavelength: 0.04 "
                         "} }\n")
                  .find("not a whole number of particle spacings"),
              std::string::npos);
}

} // namespace
} // namespace fvp
