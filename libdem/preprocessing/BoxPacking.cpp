#include "libdem/preprocessing/BoxPacking.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

namespace fvp::dem {

ParameterSchema BoxPacking::schema() {
    ParameterSchema s("boxPacking");
    s.vector("min").unit("m").required().doc("lower corner of the box");
    s.vector("max").unit("m").required().doc("upper corner of the box");
    s.real("diameter").unit("m").required().positive().doc("disc diameter");
    s.integer("material")
        .defaultValue(0)
        .nonNegative()
        .doc("material index (bodies.density in constant/demProperties.yaml)");
    s.word("arrangement")
        .options({"square", "hexagonal", "random"})
        .defaultValue("hexagonal")
        .doc("how the discs are placed");
    s.integer("count").defaultValue(0).nonNegative().doc(
        "number of discs (random: required; lattices: 0 fills the box)");
    s.real("clearance")
        .unit("m")
        .defaultValue(0.0)
        .nonNegative()
        .doc("minimum gap between discs and to the box");
    s.integer("seed").defaultValue(1).nonNegative().doc("random seed (random arrangement)");
    s.integer("maxAttempts").defaultValue(1000000).min(1).doc("random: placements tried");
    return s;
}

BoxPacking::BoxPacking(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), min_(choice.coeffs->vector("min")),
      max_(choice.coeffs->vector("max")), diameter_(choice.coeffs->real("diameter")),
      material_(static_cast<std::int32_t>(choice.coeffs->integer("material"))),
      clearance_(choice.coeffs->real("clearance")),
      arrangement_(choice.coeffs->word("arrangement")), count_(choice.coeffs->integer("count")),
      seed_(choice.coeffs->integer("seed")), maxAttempts_(choice.coeffs->integer("maxAttempts")) {
    const double need = diameter_ + 2 * clearance_;
    if (max_.x() - min_.x() < need || max_.y() - min_.y() < need)
        throw error("max",
                    fmt::format("the box {}x{} m is smaller than one disc ({} m with clearance)",
                                max_.x() - min_.x(), max_.y() - min_.y(), need),
                    "enlarge the box or reduce diameter/clearance");
    if (arrangement_ == "random" && count_ == 0)
        throw error("count", "a random packing needs 'count'", "set count: <number of discs>");
}

void BoxPacking::generate(Scene& scene) const {
    const double r = 0.5 * diameter_;
    const double pitch = diameter_ + clearance_;
    auto add = [&](const Vector& p) {
        BodySpec b;
        b.position = p;
        b.diameter = diameter_;
        b.material = material_;
        b.source = name();
        scene.bodies.push_back(b);
    };
    const Vector lo = min_ + Vector::Constant(r + clearance_);
    const Vector hi = max_ - Vector::Constant(r + clearance_);
    long placed = 0;
    if (arrangement_ != "random") {
        const bool hex = arrangement_ == "hexagonal";
        const double rowPitch = hex ? pitch * std::sin(std::numbers::pi / 3.0) : pitch;
        for (long k = 0;; ++k) {
            const double y = lo.y() + static_cast<double>(k) * rowPitch;
            if (y > hi.y() + 1e-12 * pitch)
                break;
            const double shift = hex && (k % 2) ? 0.5 * pitch : 0.0;
            for (long i = 0;; ++i) {
                const double x = lo.x() + shift + static_cast<double>(i) * pitch;
                if (x > hi.x() + 1e-12 * pitch)
                    break;
                if (count_ > 0 && placed >= count_)
                    return;
                add(Vector(x, y));
                ++placed;
            }
        }
        if (count_ > 0 && placed < count_)
            throw error("count",
                        fmt::format("only {} discs fit in the box with a {} lattice, {} "
                                    "requested",
                                    placed, arrangement_, count_),
                        "enlarge the box, reduce count, or set count: 0 to fill the box");
        return;
    }
    // Random sequential addition on a hash grid of cell size D + clearance.
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed_));
    auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::map<std::pair<long, long>, std::vector<Vector>> grid;
    auto cell = [&](const Vector& p) {
        return std::pair<long, long>{static_cast<long>(std::floor(p.x() / pitch)),
                                     static_cast<long>(std::floor(p.y() / pitch))};
    };
    long attempts = 0;
    while (placed < count_ && attempts < maxAttempts_) {
        ++attempts;
        // Two statements: the order of evaluation of constructor arguments is unspecified, and
        // gcc and clang differ, which would give two packings for one seed. y is drawn first,
        // as gcc did, so that packings made before keep their positions.
        const double uy = uniform();
        const double ux = uniform();
        const Vector p(lo.x() + ux * (hi.x() - lo.x()), lo.y() + uy * (hi.y() - lo.y()));
        const auto c = cell(p);
        bool free = true;
        for (long dx = -1; dx <= 1 && free; ++dx)
            for (long dy = -1; dy <= 1 && free; ++dy) {
                auto it = grid.find({c.first + dx, c.second + dy});
                if (it == grid.end())
                    continue;
                for (const auto& q : it->second)
                    if ((p - q).norm() < pitch) {
                        free = false;
                        break;
                    }
            }
        if (!free)
            continue;
        grid[c].push_back(p);
        add(p);
        ++placed;
    }
    if (placed < count_)
        throw error("count",
                    fmt::format("placed only {} of {} discs at random in {} attempts", placed,
                                count_, attempts),
                    "enlarge the box, reduce count (random packings jam near 55 % area fraction), "
                    "or use arrangement: hexagonal");
}

} // namespace fvp::dem
