#include "libfvp/functionObjects/VelocityProfile.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fvp::functionObjects {

namespace {

int axisOf(const std::string& word) {
    return word == "x" ? 0 : 1;
}

} // namespace

ParameterSchema VelocityProfile::schema() {
    ParameterSchema s("velocityProfile");
    s.word("axis").options({"x", "y"}).defaultValue("y").doc("coordinate along which the bins lie");
    s.word("component")
        .options({"x", "y"})
        .defaultValue("x")
        .doc("velocity component averaged in each bin");
    s.real("min").unit("m").required().doc("lower end of the bins");
    s.real("max").unit("m").required().doc("upper end of the bins (> min)");
    s.integer("bins").required().range(1, 100000).doc("number of equal bins");
    return s;
}

VelocityProfile::VelocityProfile(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context) {
    const ParameterValues& p = *choice.coeffs;
    axis_ = axisOf(p.word("axis"));
    component_ = axisOf(p.word("component"));
    min_ = p.real("min");
    max_ = p.real("max");
    bins_ = static_cast<long>(p.integer("bins"));
    if (!(max_ > min_))
        throw p.error("max",
                      fmt::format("velocityProfile '{}': max {:g} m is not above min {:g} m",
                                  name(), max_, min_),
                      "give the bins' extent with min < max");
}

std::vector<double> VelocityProfile::profile(std::span<const Vector> position,
                                             std::span<const Vector> velocity,
                                             std::span<const std::int32_t> type, int axis,
                                             int component, double lo, double hi, long bins) {
    const auto nb = static_cast<std::size_t>(bins);
    std::vector<double> sum(nb, 0.0);
    std::vector<long> count(nb, 0);
    const double h = (hi - lo) / static_cast<double>(bins);
    const std::int32_t fluid = static_cast<std::int32_t>(ParticleType::Fluid);
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (type[i] != fluid)
            continue;
        const double y = position[i][axis];
        if (!(y >= lo && y < hi))
            continue;
        const auto b = std::min(static_cast<std::size_t>((y - lo) / h), nb - 1);
        sum[b] += velocity[i][component];
        ++count[b];
    }
    for (std::size_t b = 0; b < nb; ++b)
        sum[b] = count[b] > 0 ? sum[b] / static_cast<double>(count[b]) : std::nan("");
    return sum;
}

void VelocityProfile::check(const RunState& state) const {
    const ParticleSet& ps = fvpProvider(state, name()).fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<Vector>(field::velocity);
    (void)ps.get<std::int32_t>(field::type);
}

void VelocityProfile::execute(const RunState& state) {
    const ParticleSet& ps = fvpProvider(state, name()).fluidParticles();
    const char* axes = "xy";
    if (!file_) {
        std::vector<DatColumn> cols;
        std::string centres;
        const double h = (max_ - min_) / static_cast<double>(bins_);
        for (long b = 0; b < bins_; ++b) {
            cols.push_back({fmt::format("u_{}", b), "m/s"});
            centres +=
                fmt::format("{}{:.9g}", b ? " " : "", min_ + (static_cast<double>(b) + 0.5) * h);
        }
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "velocityProfile.dat",
            fmt::format("mean u_{} of the fluid in {} bins along {} from {:.9g} to {:.9g} m; bin "
                        "centres (m): {}",
                        axes[component_], bins_, axes[axis_], min_, max_, centres),
            cols);
    }
    file_->write(state.time,
                 profile(ps.get<Vector>(field::position), ps.get<Vector>(field::velocity),
                         ps.get<std::int32_t>(field::type), axis_, component_, min_, max_, bins_));
}

} // namespace fvp::functionObjects
