#include "libfvp/preprocessing/Plate.hpp"

#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fvp {

ParameterSchema Plate::schema() {
    ParameterSchema s("plate");
    s.real("x").unit("m").required().doc("line of the wet face (the fluid side of the plate)");
    s.real("bottom").unit("m").required().doc(
        "lower end of the plate: the tank floor line (rows start dl/2 above it)");
    s.real("top").unit("m").required().doc(
        "upper end of the plate (top - bottom a whole number of spacings on the square "
        "lattice; on the triangular lattice the rows below top)");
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

void Plate::generateTriangular(Scene& scene) const {
    const TriangularLattice lattice(spacing(scene), scene.latticeOrigin);
    const long layers = wallLayers_ + dummyLayers_;
    const double a = lattice.side;
    checkParticleCount(static_cast<double>(layers + 1) * ((top_ - bottom_) / lattice.row + 1.0),
                       "top");
    const std::int32_t group = addGroup(scene, name());
    const std::size_t before = scene.particles.size();
    // The dry side in layers of thickness a from the wet face, as the tank's side walls: layer
    // m holds the row's nodes with m a <= s (x - x_p) < (m + 1) a, one node per row and layer.
    const double xFrom = side_ > 0 ? x_ : x_ - static_cast<double>(layers) * a;
    const double xTo = side_ > 0 ? x_ + static_cast<double>(layers) * a : x_;
    for (long j = lattice.firstRowAbove(bottom_); lattice.rowY(j) < top_; ++j) {
        const double y = lattice.rowY(j);
        for (long i = lattice.firstNodeRightOf(xFrom - a, j); lattice.nodeX(i, j) <= xTo; ++i) {
            const double x = lattice.nodeX(i, j);
            const double beyond = side_ * (x - x_);
            // A node on the face line belongs to the plate, as to a tank wall: a fluidBlock
            // ending (or starting) at x_p holds only the nodes strictly inside it.
            if (beyond < 0.0)
                continue;
            const long m = static_cast<long>(std::floor(beyond / a));
            if (m >= layers)
                continue;
            ParticleSpec p;
            p.position = Vector(x, y);
            p.type = static_cast<std::int32_t>(m < wallLayers_ ? ParticleType::Plate
                                                               : ParticleType::Dummy);
            p.group = group;
            p.normal = Vector(-side_, 0.0);
            scene.particles.push_back(p);
        }
    }
    if (scene.particles.size() == before)
        throw error("top",
                    fmt::format("plate '{}': no row of the triangular lattice lies between bottom "
                                "= {:g} m and top = {:g} m (rows {:.6g} m apart)",
                                name(), bottom_, top_, lattice.row),
                    "make top - bottom larger than a row of the lattice");
}

void Plate::generate(Scene& scene) const {
    if (scene.lattice == SceneLattice::Triangular) {
        generateTriangular(scene);
        return;
    }
    const double dl = spacing(scene);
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
