#include "libfvp/preprocessing/FluidBlock.hpp"

#include "libfvp/particles/ParticleType.hpp"

namespace fvp {

ParameterSchema FluidBlock::schema() {
    ParameterSchema s("fluidBlock");
    s.vector("min").unit("m").required().doc("lower left corner of the box");
    s.vector("max").unit("m").required().doc(
        "upper right corner (max - min a whole number of spacings)");
    s.vector("velocity")
        .unit("m/s")
        .defaultValue(Vector(0.0, 0.0))
        .doc("initial velocity of every particle");
    return s;
}

FluidBlock::FluidBlock(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), min_(choice.coeffs->vector("min")),
      max_(choice.coeffs->vector("max")), velocity_(choice.coeffs->vector("velocity")) {}

void FluidBlock::generate(Scene& scene) const {
    const double dl = spacing(scene);
    const long nx = wholeCells(min_.x(), max_.x(), dl, "max", "min.x", "max.x");
    const long ny = wholeCells(min_.y(), max_.y(), dl, "max", "min.y", "max.y");
    scene.particles.reserve(scene.particles.size() + static_cast<std::size_t>(nx * ny));
    for (long j = 0; j < ny; ++j)
        for (long i = 0; i < nx; ++i) {
            ParticleSpec p;
            p.position =
                min_ + dl * Vector(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5);
            p.velocity = velocity_;
            p.type = static_cast<std::int32_t>(ParticleType::Fluid);
            scene.particles.push_back(p);
        }
}

} // namespace fvp
