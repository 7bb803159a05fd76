#include "libfvp/functionObjects/FluidStatistics.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/particles/ParticleType.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::functionObjects {

ParameterSchema FluidStatistics::schema() {
    ParameterSchema s("fluidStatistics");
    s.vector("reference")
        .unit("m")
        .defaultValue(Vector(Vector::Zero()))
        .doc("point of zero potential energy r_ref, E_p = - sum m g.(r - r_ref)");
    return s;
}

FluidStatistics::FluidStatistics(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), reference_(choice.coeffs->vector("reference")) {}

FluidStatistics::Statistics
FluidStatistics::of(std::span<const Vector> position, std::span<const Vector> velocity,
                    std::span<const std::int32_t> type, std::span<const double> numberDensity,
                    std::span<const std::int32_t> freeSurface, const FluidConstants& fluid,
                    const Vector& reference) {
    Statistics s;
    const double m = fluid.density * fluid.particleVolume;
    const std::int32_t fluidCode = static_cast<std::int32_t>(ParticleType::Fluid);
    double sumRatio = 0.0;
    Label inner = 0;
    double maxU2 = 0.0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (type[i] != fluidCode)
            continue;
        ++s.count;
        const double u2 = velocity[i].squaredNorm();
        maxU2 = std::max(maxU2, u2);
        s.kinetic += 0.5 * m * u2;
        s.potential -= m * fluid.gravity.dot(position[i] - reference);
        if (freeSurface[i] == 0) {
            sumRatio += numberDensity[i] / fluid.n0;
            ++inner;
        }
    }
    s.volume = static_cast<double>(s.count) * fluid.particleVolume;
    s.maxSpeed = std::sqrt(maxU2);
    s.meanDensityRatio = inner > 0 ? sumRatio / static_cast<double>(inner) : std::nan("");
    return s;
}

void FluidStatistics::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<Vector>(field::velocity);
    (void)ps.get<std::int32_t>(field::type);
    (void)ps.get<double>(fvpField::numberDensity);
    (void)ps.get<std::int32_t>(fvpField::freeSurface);
    const FluidConstants& k = fvp.fluidConstants();
    FVP_CHECK(k.n0 > 0.0 && k.particleVolume > 0.0,
              InternalError(fmt::format("fluidStatistics '{}': the fluid reports n0 = {:g}, "
                                        "V = {:g}",
                                        name(), k.n0, k.particleVolume)));
}

void FluidStatistics::execute(const RunState& state) {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    const FluidConstants& k = fvp.fluidConstants();
    if (!file_) {
        const std::string energy = dim == 2 ? "J/m" : "J";
        const std::string volume = dim == 2 ? "m^2" : "m^3";
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "fluidStatistics.dat",
            fmt::format("fluid particles: count, volume N V, mean n/n0 off the free surface, max "
                        "|u|, E_k = sum m u^2/2, E_p = -sum m g.(r - r_ref), r_ref = ({:g}, {:g}) "
                        "m, m = rho V = {:g} kg{}",
                        reference_.x(), reference_.y(), k.density * k.particleVolume,
                        dim == 2 ? "/m" : ""),
            std::vector<DatColumn>{{"count", ""},
                                   {"volume", volume},
                                   {"n/n0", ""},
                                   {"maxSpeed", "m/s"},
                                   {"kineticEnergy", energy},
                                   {"potentialEnergy", energy},
                                   {"totalEnergy", energy}});
    }
    const Statistics s =
        of(ps.get<Vector>(field::position), ps.get<Vector>(field::velocity),
           ps.get<std::int32_t>(field::type), ps.get<double>(fvpField::numberDensity),
           ps.get<std::int32_t>(fvpField::freeSurface), k, reference_);
    file_->write(state.time, {static_cast<double>(s.count), s.volume, s.meanDensityRatio,
                              s.maxSpeed, s.kinetic, s.potential, s.kinetic + s.potential});
}

} // namespace fvp::functionObjects
