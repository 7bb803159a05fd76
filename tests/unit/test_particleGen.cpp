// particleGen geometry: the paper's cylinder stacks reproduce the geometric reference of their
// initial mass centre (shared/validation/zhang2009_initial_com_geometry.csv); packings never
// overlap and are reproducible from their seed.
#include "libcore/config/Parameters.hpp"
#include "libcore/preprocessing/Scene.hpp"
#include "libcoupling/registerAllModels.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace fvp {
namespace {

Scene generate(const std::string& yaml) {
    registerAllModels();
    ParameterSchema s("test");
    s.modelMap("generators", "particleGenerator");
    const ParameterValues p = s.read(Dictionary::fromString(yaml, "particleGenDict.yaml"));
    Scene scene;
    for (const auto& choice : p.models("generators")) {
        const SceneGenerator::Context ctx{scene};
        SceneGenerator::Factory::instance().create(choice, ctx)->generate(scene);
    }
    return scene;
}

struct ReferenceRow {
    int layers, count;
    double xL, yL;
};

std::vector<ReferenceRow> referenceRows() {
    std::ifstream in(std::string(OPENFVP_VALIDATION_DIR) + "/zhang2009_initial_com_geometry.csv");
    std::vector<ReferenceRow> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("layers", 0) == 0)
            continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream s(line);
        ReferenceRow r{};
        s >> r.layers >> r.count >> r.xL >> r.yL;
        rows.push_back(r);
    }
    return rows;
}

TEST(ParticleGen, CylinderStacksMatchTheGeometricReference) {
    const auto rows = referenceRows();
    ASSERT_EQ(rows.size(), 4u) << "validation CSV not found under " << OPENFVP_VALIDATION_DIR;
    const double L = 0.26;
    for (const auto& r : rows) {
        const Scene scene =
            generate(fmt::format("generators:\n  stack:\n    type: cylinderLayers\n    "
                                 "cylinderLayers: {{ layers: {} }}\n",
                                 r.layers));
        ASSERT_EQ(static_cast<int>(scene.bodies.size()), r.count) << r.layers << " layers";
        Vector c = Vector::Zero();
        for (const auto& b : scene.bodies)
            c += b.position;
        c /= static_cast<double>(scene.bodies.size());
        EXPECT_NEAR(c.x() / L, r.xL, 5e-6) << r.layers << " layers";
        EXPECT_NEAR(c.y() / L, r.yL, 5e-6) << r.layers << " layers";
        // Touching, never overlapping; the bottom row of 6 spans 0..0.06 m.
        EXPECT_EQ(firstBodyOverlap(scene.bodies).first, -1);
        double xmax = 0;
        for (const auto& b : scene.bodies)
            xmax = std::max(xmax, b.position.x() + 0.5 * b.diameter);
        EXPECT_NEAR(xmax, 0.06, 1e-12);
    }
}

TEST(ParticleGen, OverlapDetectionFindsTheFirstPair) {
    std::vector<BodySpec> b(3);
    b[0].position = Vector(0, 0);
    b[1].position = Vector(0.0099, 0);
    b[2].position = Vector(0.05, 0);
    for (auto& x : b)
        x.diameter = 0.01;
    EXPECT_EQ(firstBodyOverlap(b), (std::pair<long, long>{0, 1}));
    b[1].position = Vector(0.01, 0); // exactly touching is allowed
    EXPECT_EQ(firstBodyOverlap(b).first, -1);
}

TEST(ParticleGen, RandomPackingIsReproducibleAndNeverOverlaps) {
    const std::string yaml = "generators:\n  fill:\n    type: boxPacking\n    boxPacking: "
                             "{ min: [0, 0], max: [0.2, 0.2], diameter: 0.01, arrangement: random, "
                             "count: 150, clearance: 1e-4, seed: 3 }\n";
    const Scene a = generate(yaml), b = generate(yaml);
    ASSERT_EQ(a.bodies.size(), 150u);
    for (std::size_t i = 0; i < a.bodies.size(); ++i)
        EXPECT_EQ(a.bodies[i].position, b.bodies[i].position);
    EXPECT_EQ(firstBodyOverlap(a.bodies).first, -1);
    const Box box{Vector(0, 0), Vector(0.2, 0.2)};
    for (const auto& x : a.bodies)
        EXPECT_TRUE(box.contains(x.position, -0.005));
}

TEST(ParticleGen, HexagonalFillAndImpossibleCountsAreReported) {
    const Scene s = generate("generators:\n  fill:\n    type: boxPacking\n    boxPacking: "
                             "{ min: [0, 0], max: [0.1, 0.1], diameter: 0.01 }\n");
    EXPECT_EQ(s.bodies.size(), 6u * 10u + 5u * 9u); // 11 rows of 10 and 9 discs
    EXPECT_EQ(firstBodyOverlap(s.bodies).first, -1);
    EXPECT_THROW(generate("generators:\n  fill:\n    type: boxPacking\n    boxPacking: "
                          "{ min: [0, 0], max: [0.05, 0.05], diameter: 0.01, arrangement: random, "
                          "count: 100, maxAttempts: 10000 }\n"),
                 InputError);
    EXPECT_THROW(generate("generators:\n  fill:\n    type: boxPacking\n    boxPacking: "
                          "{ min: [0, 0], max: [0.05, 0.05], diameter: 0.01, arrangement: square, "
                          "count: 26 }\n"),
                 InputError);
}

} // namespace
} // namespace fvp
