#include "libfvp/preprocessing/FluidBlock.hpp"

#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvp {

ParameterSchema FluidBlock::schema() {
    ParameterSchema s("fluidBlock");
    s.vector("min").unit("m").required().doc("lower left corner of the box");
    s.vector("max").unit("m").required().doc(
        "upper right corner (max - min a whole number of spacings; with `surface` max.y is "
        "the mean surface level)");
    s.vector("velocity")
        .unit("m/s")
        .defaultValue(Vector(0.0, 0.0))
        .doc("initial velocity of every particle");
    auto surface = std::make_shared<ParameterSchema>("fluidBlock surface profile");
    surface->real("amplitude")
        .unit("m")
        .nonNegative()
        .doc("A: the top is y = max.y + A cos(2 pi (x - min.x)/lambda + phase), A < (max.y - "
             "min.y)/2");
    surface->real("wavelength").unit("m").positive().doc("lambda of the cosine profile");
    surface->real("phase").unit("rad").defaultValue(0.0).doc("phase of the cosine at x = min.x");
    s.dict("surface", surface)
        .doc("optional free-surface elevation profile: fill the cells whose centre lies below "
             "y = max.y + A cos(2 pi (x - min.x)/lambda + phase)");
    return s;
}

FluidBlock::FluidBlock(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), min_(choice.coeffs->vector("min")),
      max_(choice.coeffs->vector("max")), velocity_(choice.coeffs->vector("velocity")) {
    const ParameterValues& p = *choice.coeffs;
    if (!p.isSet("surface"))
        return;
    const ParameterValues& s = p.dict("surface");
    for (const char* key : {"amplitude", "wavelength"})
        if (!s.isSet(key))
            throw p.error(
                "surface",
                fmt::format("fluidBlock '{}': the surface profile needs '{}'", name(), key),
                "write e.g. surface: { amplitude: 0.005, wavelength: 0.52, phase: 0 } "
                "(A in m, lambda in m, phase in rad)");
    hasSurface_ = true;
    amplitude_ = s.real("amplitude");
    wavelength_ = s.real("wavelength");
    phase_ = s.real("phase");
    const double depth = max_.y() - min_.y();
    if (!(amplitude_ < 0.5 * depth))
        throw s.error("amplitude",
                      fmt::format("fluidBlock '{}': the surface amplitude A = {:g} m is not below "
                                  "half the depth (max.y - min.y)/2 = {:g} m: the troughs would "
                                  "reach the bottom half of the block",
                                  name(), amplitude_, 0.5 * depth),
                      fmt::format("use A < {:g} m (a linear wave has A much smaller than the "
                                  "depth), or raise max.y",
                                  0.5 * depth));
}

double FluidBlock::surfaceElevation(double x) const {
    if (!hasSurface_)
        return max_.y();
    return max_.y() +
           amplitude_ * std::cos(2.0 * std::numbers::pi * (x - min_.x()) / wavelength_ + phase_);
}

void FluidBlock::generateTriangular(Scene& scene) const {
    const TriangularLattice lattice(spacing(scene), scene.latticeOrigin);
    const double top = hasSurface_ ? max_.y() + amplitude_ : max_.y();
    const long j0 = lattice.firstRowAbove(min_.y());
    const long j1 = lattice.firstRowAbove(top);
    const double columns = std::ceil((max_.x() - min_.x()) / lattice.side) + 1.0;
    checkParticleCount(columns * static_cast<double>(std::max(j1 - j0, 0L)), "max");
    const std::size_t before = scene.particles.size();
    for (long j = j0; j < j1; ++j) {
        const double y = lattice.rowY(j);
        for (long i = lattice.firstNodeRightOf(min_.x(), j);; ++i) {
            const double x = lattice.nodeX(i, j);
            if (!(x < max_.x()))
                break;
            if (!(y < surfaceElevation(x)))
                continue;
            ParticleSpec p;
            p.position = Vector(x, y);
            p.velocity = velocity_;
            p.type = static_cast<std::int32_t>(ParticleType::Fluid);
            scene.particles.push_back(p);
        }
    }
    if (scene.particles.size() == before)
        throw error("max",
                    fmt::format("fluidBlock '{}': the box holds no node of the triangular lattice "
                                "(side a = {:.6g} m, rows {:.6g} m apart)",
                                name(), lattice.side, lattice.row),
                    "make the box larger than a row and a side (max > min on both axes)");
}

void FluidBlock::generate(Scene& scene) const {
    if (scene.lattice == SceneLattice::Triangular) {
        generateTriangular(scene);
        return;
    }
    const double dl = spacing(scene);
    const long nx = wholeCells(min_.x(), max_.x(), dl, "max", "min.x", "max.x");
    const long ny = wholeCells(min_.y(), max_.y(), dl, "max", "min.y", "max.y");
    checkParticleCount(static_cast<double>(nx) * static_cast<double>(ny), "max");
    if (!hasSurface_) {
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
        return;
    }
    // The top of each column at its cell centre; rows up to the highest crest.
    std::vector<double> top(static_cast<std::size_t>(nx));
    for (long i = 0; i < nx; ++i)
        top[static_cast<std::size_t>(i)] =
            surfaceElevation(min_.x() + (static_cast<double>(i) + 0.5) * dl);
    const long rows = ny + static_cast<long>(std::ceil(amplitude_ / dl)) + 1;
    for (long j = 0; j < rows; ++j) {
        const double y = min_.y() + (static_cast<double>(j) + 0.5) * dl;
        for (long i = 0; i < nx; ++i) {
            if (!(y < top[static_cast<std::size_t>(i)]))
                continue;
            ParticleSpec p;
            p.position = Vector(min_.x() + (static_cast<double>(i) + 0.5) * dl, y);
            p.velocity = velocity_;
            p.type = static_cast<std::int32_t>(ParticleType::Fluid);
            scene.particles.push_back(p);
        }
    }
}

} // namespace fvp
