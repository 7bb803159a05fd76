#include "libfvp/preprocessing/Plate.hpp"

#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

namespace fvp {

ParameterSchema Plate::schema() {
    ParameterSchema s("plate");
    s.real("x").unit("m").required().doc("line of the wet face (the fluid side of the plate)");
    s.real("bottom").unit("m").required().doc(
        "lower end of the plate: the tank floor line (rows start dl/2 above it)");
    s.real("top").unit("m").required().doc(
        "upper end of the plate (top - bottom a whole number of spacings)");
    s.word("side")
        .options({"right", "left"})
        .defaultValue("right")
        .doc("side of x on which the plate's particles lie (the dry side)");
    s.integer("wallLayers").defaultValue(1).min(1).doc("layers of type plate along the wet face");
    s.integer("dummyLayers").defaultValue(2).nonNegative().doc("co-moving dummy layers beyond");
    return s;
}

Plate::Plate(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), x_(choice.coeffs->real("x")), bottom_(choice.coeffs->real("bottom")),
      top_(choice.coeffs->real("top")), side_(choice.coeffs->word("side") == "left" ? -1.0 : 1.0),
      wallLayers_(choice.coeffs->integer("wallLayers")),
      dummyLayers_(choice.coeffs->integer("dummyLayers")) {}

void Plate::generate(Scene& scene) const {
    const double dl = spacing(scene);
    if (scene.lattice == SceneLattice::Triangular)
        throw error("x",
                    fmt::format("plate '{}': plates are made on the square lattice only, and the "
                                "scene's lattice is triangular",
                                name()),
                    "use lattice: square in particleGenDict for a scene with a plate (the "
                    "triangular lattice serves fluid blocks and tanks)");
    const long ny = wholeCells(bottom_, top_, dl, "top", "bottom", "top");
    const long layers = wallLayers_ + dummyLayers_;
    const std::int32_t group = addGroup(scene, name());
    for (long j = 0; j < ny; ++j)
        for (long c = 0; c < layers; ++c) {
            const long k = side_ < 0 ? layers - 1 - c : c; // x ascending
            ParticleSpec p;
            p.position = Vector(x_ + side_ * (static_cast<double>(k) + 0.5) * dl,
                                bottom_ + (static_cast<double>(j) + 0.5) * dl);
            p.type = static_cast<std::int32_t>(k < wallLayers_ ? ParticleType::Plate
                                                               : ParticleType::Dummy);
            p.group = group;
            p.normal = Vector(-side_, 0.0); // the fluid is on the other side of x
            scene.particles.push_back(p);
        }
}

} // namespace fvp
