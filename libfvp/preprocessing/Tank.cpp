#include "libfvp/preprocessing/Tank.hpp"

#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace fvp {

ParameterSchema Tank::schema() {
    ParameterSchema s("tank");
    s.vector("min").unit("m").required().doc(
        "lower left inner corner: floor line y = min.y, left wall line x = min.x");
    s.vector("max").unit("m").required().doc(
        "upper right inner corner: right wall line x = max.x, top line y = max.y");
    s.integer("wallLayers").defaultValue(1).min(1).doc("layers of type wall next to the fluid");
    s.integer("dummyLayers").defaultValue(2).nonNegative().doc("layers of type dummy beyond");
    s.wordList("walls")
        .options({"floor", "left", "right", "top"})
        .defaultValue(ParamValue(std::vector<std::string>{"floor", "left", "right"}))
        .doc("which walls exist");
    return s;
}

Tank::Tank(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), min_(choice.coeffs->vector("min")),
      max_(choice.coeffs->vector("max")), wallLayers_(choice.coeffs->integer("wallLayers")),
      dummyLayers_(choice.coeffs->integer("dummyLayers")) {
    const auto& walls = choice.coeffs->words("walls");
    if (walls.empty())
        throw error("walls", "a tank needs at least one wall",
                    "list some of floor, left, right, top");
    std::set<std::string> seen;
    for (const auto& w : walls)
        if (!seen.insert(w).second)
            throw error("walls", fmt::format("wall '{}' is listed twice", w),
                        "list each wall once");
    floor_ = seen.count("floor") != 0;
    left_ = seen.count("left") != 0;
    right_ = seen.count("right") != 0;
    top_ = seen.count("top") != 0;
}

void Tank::checkRowLine(const TriangularLattice& lattice, double line, const std::string& key,
                        const char* what) const {
    const double k = (line - lattice.origin.y()) / lattice.row;
    if (std::abs(k - std::round(k)) <= 1e-6)
        return;
    const double below = lattice.origin.y() + std::floor(k) * lattice.row;
    throw error(key,
                fmt::format("tank '{}': the {} line y = {:g} m is not halfway between two rows "
                            "of the triangular lattice (rows h = {:.9g} m apart, lines at y0 + k h "
                            "with latticeOrigin y0 = {:g} m)",
                            name(), what, line, lattice.row, lattice.origin.y()),
                fmt::format("use y = {:.9g} or {:.9g} m, or set latticeOrigin: [x0, {:g}] in "
                            "particleGenDict (with the floor on the origin's line)",
                            below, below + lattice.row, line));
}

void Tank::generateTriangular(Scene& scene) const {
    const TriangularLattice lattice(spacing(scene), scene.latticeOrigin);
    if (floor_)
        checkRowLine(lattice, min_.y(), "min", "floor");
    if (top_)
        checkRowLine(lattice, max_.y(), "max", "top");
    const long layers = wallLayers_ + dummyLayers_;
    const double a = lattice.side, h = lattice.row;
    checkParticleCount(2.0 * static_cast<double>(layers + 2) *
                           ((max_.x() - min_.x()) / a + (max_.y() - min_.y()) / h +
                            4.0 * static_cast<double>(layers)),
                       "max");
    // Layer of v beyond [lo, hi] in layers of thickness `step`; -1: inside.
    auto layerBeyond = [](double v, double lo, double hi, double step) {
        if (v <= lo)
            return static_cast<long>(std::floor((lo - v) / step));
        if (v >= hi)
            return static_cast<long>(std::floor((v - hi) / step));
        return -1L;
    };
    // Beyond the side walls (m) and below the floor / above the top (k).
    auto sideLayer = [&](double x) { return layerBeyond(x, min_.x(), max_.x(), a); };
    auto endLayer = [&](double y) { return layerBeyond(y, min_.y(), max_.y(), h); };
    auto sideExists = [&](double x) { return x <= min_.x() ? left_ : right_; };
    // Which wall a node outside the box belongs to (the corners to the floor or the top, as on
    // the square lattice); None inside the box, beyond the layers, or at a missing wall.
    enum Part { Floor, Left, Right, Top, None };
    auto partOf = [&](double x, double y, long m, long k) {
        if (m >= layers || k >= layers || (m < 0 && k < 0))
            return None;
        if (k >= 0) {
            const bool exists = y <= min_.y() ? floor_ : top_;
            if (!exists || (m >= 0 && !sideExists(x)))
                return None;
            return y <= min_.y() ? Floor : Top;
        }
        if (!sideExists(x))
            return None;
        return x <= min_.x() ? Left : Right;
    };
    // One pass over the rows, x ascending; the parts are appended in group order.
    std::vector<ParticleSpec> parts[4];
    const long j0 = lattice.firstRowAbove(min_.y() - static_cast<double>(layers + 1) * h);
    const long j1 = lattice.firstRowAbove(max_.y() + static_cast<double>(layers + 1) * h);
    const double xFrom = min_.x() - static_cast<double>(layers + 1) * a;
    const double xTo = max_.x() + static_cast<double>(layers + 1) * a;
    for (long j = j0; j < j1; ++j) {
        const double y = lattice.rowY(j);
        for (long i = lattice.firstNodeRightOf(xFrom, j); lattice.nodeX(i, j) < xTo; ++i) {
            const double x = lattice.nodeX(i, j);
            const long m = sideLayer(x), k = endLayer(y);
            const Part part = partOf(x, y, m, k);
            if (part == None)
                continue;
            ParticleSpec p;
            p.position = Vector(x, y);
            p.type = static_cast<std::int32_t>(std::max(m, k) < wallLayers_ ? ParticleType::Wall
                                                                            : ParticleType::Dummy);
            const Vector inward((x <= min_.x() ? 1.0 : 0.0) - (x >= max_.x() ? 1.0 : 0.0),
                                (y <= min_.y() ? 1.0 : 0.0) - (y >= max_.y() ? 1.0 : 0.0));
            p.normal = inward.normalized();
            parts[part].push_back(p);
        }
    }
    const bool exists[4] = {floor_, left_, right_, top_};
    const char* suffix[4] = {".floor", ".left", ".right", ".top"};
    for (int part = Floor; part <= Top; ++part) {
        if (!exists[part])
            continue;
        const std::int32_t group = addGroup(scene, name() + suffix[part]);
        for (ParticleSpec& p : parts[part]) {
            p.group = group;
            scene.particles.push_back(p);
        }
    }
}

void Tank::generate(Scene& scene) const {
    if (scene.lattice == SceneLattice::Triangular) {
        generateTriangular(scene);
        return;
    }
    const double dl = spacing(scene);
    const long nx = wholeCells(min_.x(), max_.x(), dl, "max", "min.x", "max.x");
    const long ny = wholeCells(min_.y(), max_.y(), dl, "max", "min.y", "max.y");
    const long layers = wallLayers_ + dummyLayers_;
    auto typeOf = [&](long ring) {
        return static_cast<std::int32_t>(ring < wallLayers_ ? ParticleType::Wall
                                                            : ParticleType::Dummy);
    };
    // The face normal points into the tank: towards its inside along each axis on which the
    // particle lies outside the fluid box (diagonal at the corners).
    auto add = [&](double x, double y, long ring, std::int32_t group) {
        ParticleSpec p;
        p.position = Vector(x, y);
        p.type = typeOf(ring);
        p.group = group;
        const Vector inward((x < min_.x() ? 1.0 : 0.0) - (x > max_.x() ? 1.0 : 0.0),
                            (y < min_.y() ? 1.0 : 0.0) - (y > max_.y() ? 1.0 : 0.0));
        if (inward.norm() > 0.0)
            p.normal = inward.normalized();
        scene.particles.push_back(p);
    };
    // Centre of the cell `k` cells from `line`: outward (-1: towards smaller coordinates).
    auto outside = [&](double line, long k, double direction) {
        return line + direction * (static_cast<double>(k) + 0.5) * dl;
    };
    // A horizontal wall (floor or top): rows k outward from `line`, x ascending, corners filled.
    auto horizontal = [&](double line, double direction, std::int32_t group) {
        for (long k = 0; k < layers; ++k) {
            const double y = outside(line, k, direction);
            if (left_)
                for (long m = layers - 1; m >= 0; --m)
                    add(outside(min_.x(), m, -1.0), y, std::max(m, k), group);
            for (long i = 0; i < nx; ++i)
                add(outside(min_.x(), i, 1.0), y, k, group);
            if (right_)
                for (long m = 0; m < layers; ++m)
                    add(outside(max_.x(), m, 1.0), y, std::max(m, k), group);
        }
    };
    // A side wall: rows j from the floor line up to max.y, x ascending.
    auto vertical = [&](double line, double direction, std::int32_t group) {
        for (long j = 0; j < ny; ++j) {
            const double y = outside(min_.y(), j, 1.0);
            for (long c = 0; c < layers; ++c) {
                const long m = direction < 0 ? layers - 1 - c : c;
                add(outside(line, m, direction), y, m, group);
            }
        }
    };
    if (floor_)
        horizontal(min_.y(), -1.0, addGroup(scene, name() + ".floor"));
    if (left_)
        vertical(min_.x(), -1.0, addGroup(scene, name() + ".left"));
    if (right_)
        vertical(max_.x(), 1.0, addGroup(scene, name() + ".right"));
    if (top_)
        horizontal(max_.y(), 1.0, addGroup(scene, name() + ".top"));
}

} // namespace fvp
