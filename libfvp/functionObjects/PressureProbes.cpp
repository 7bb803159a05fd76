#include "libfvp/functionObjects/PressureProbes.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fvp::functionObjects {

ParameterSchema PressureProbes::schema() {
    ParameterSchema s("pressureProbes");
    s.realList("points").unit("m").required().doc(
        fmt::format("probe points as a flat list of {} coordinates each: [x0, y0, x1, y1, "
                    "...]",
                    dim));
    s.real("radius").unit("m").positive().doc(
        "radius h of the Shepard average, w = (1 - r/h)^2 (default 2 dl)");
    return s;
}

PressureProbes::PressureProbes(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), coeffs_(choice.coeffs) {
    const ParameterValues& p = *coeffs_;
    const std::vector<double>& xs = p.reals("points");
    if (xs.empty() || xs.size() % static_cast<std::size_t>(dim) != 0)
        throw p.error("points",
                      fmt::format("pressureProbes '{}': points needs {} coordinates per point, "
                                  "found {} numbers",
                                  name(), dim, xs.size()),
                      "write the points as a flat list, e.g. points: [0.1, 0.02, 0.2, 0.02] for "
                      "(0.1, 0.02) and (0.2, 0.02)");
    for (std::size_t k = 0; k < xs.size(); k += static_cast<std::size_t>(dim)) {
        Vector x;
        for (int d = 0; d < dim; ++d)
            x[d] = xs[k + static_cast<std::size_t>(d)];
        points_.push_back(x);
    }
    if (p.has("radius"))
        radius_ = p.real("radius");
}

double PressureProbes::weight(double r, double h) {
    if (!(r < h))
        return 0.0;
    const double s = 1.0 - r / h;
    return s * s;
}

double PressureProbes::probe(std::span<const Vector> position, std::span<const double> pressure,
                             std::span<const std::int32_t> type, const Vector& point, double h) {
    const std::uint32_t mask = sumMask(Sum::Pressure);
    const double h2 = h * h;
    double sw = 0.0, swp = 0.0;
    for (std::size_t j = 0; j < position.size(); ++j) {
        if (!inMask(mask, type[j]))
            continue;
        const double r2 = (position[j] - point).squaredNorm();
        if (r2 >= h2)
            continue;
        const double w = weight(std::sqrt(r2), h);
        sw += w;
        swp += w * pressure[j];
    }
    return sw > 0.0 ? swp / sw : std::nan("");
}

double PressureProbes::radius(const RunState& state) const {
    return radius_ > 0.0 ? radius_ : 2.0 * fvpProvider(state, name()).fluidConstants().spacing;
}

void PressureProbes::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<double>(field::pressure);
    (void)ps.get<std::int32_t>(field::type);
    if (points_.empty()) // refused by the constructor already
        throw coeffs_->error("points", fmt::format("pressureProbes '{}': no points", name()),
                             "list at least one point: points: [x0, y0]");
    FVP_CHECK(radius_ > 0.0 || fvp.fluidConstants().spacing > 0.0,
              InternalError(fmt::format("pressureProbes '{}': the fluid reports dl = {:g}", name(),
                                        fvp.fluidConstants().spacing)));
    for (const Vector& x : points_)
        if (!x.allFinite())
            throw coeffs_->error("points",
                                 fmt::format("pressureProbes '{}': a point is not finite", name()),
                                 "give finite coordinates");
}

void PressureProbes::execute(const RunState& state) {
    const ParticleSet& ps = fvpProvider(state, name()).fluidParticles();
    const double h = radius(state);
    if (!file_) {
        std::vector<DatColumn> cols;
        std::string where;
        for (std::size_t k = 0; k < points_.size(); ++k) {
            cols.push_back({fmt::format("p_{}", k), "Pa"});
            where += fmt::format("{}p_{} at ({:g}, {:g})", k ? ", " : "", k, points_[k].x(),
                                 points_[k].y());
        }
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "pressureProbes.dat",
            fmt::format("pressure probes, Shepard average w = (1 - r/h)^2, h = {:g} m: {} m", h,
                        where),
            cols);
    }
    const auto& x = ps.get<Vector>(field::position);
    const auto& p = ps.get<double>(field::pressure);
    const auto& type = ps.get<std::int32_t>(field::type);
    std::vector<double> values;
    values.reserve(points_.size());
    for (const Vector& point : points_)
        values.push_back(probe(x, p, type, point, h));
    file_->write(state.time, values);
}

} // namespace fvp::functionObjects
