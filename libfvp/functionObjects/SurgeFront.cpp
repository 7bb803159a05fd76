#include "libfvp/functionObjects/SurgeFront.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/particles/ParticleType.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::functionObjects {

ParameterSchema SurgeFront::schema() {
    ParameterSchema s("surgeFront");
    s.vector("origin")
        .unit("m")
        .defaultValue(Vector(Vector::Zero()))
        .doc("point the front is measured from (the back wall's inner face)");
    s.vector("direction")
        .defaultValue(Vector(Vector::UnitX()))
        .doc("direction of propagation (normalised), x_f = max (r - origin).direction");
    s.real("bulkFraction")
        .defaultValue(0.8)
        .positive()
        .doc("bulk particles have numberDensity >= bulkFraction n0 (spray excluded)");
    s.real("columnWidth")
        .unit("m")
        .positive()
        .doc("initial column width a: also write Z = x_f/a and T = n t sqrt(g/a)");
    s.real("columnHeightRatio")
        .positive()
        .doc("n^2 = initial column height / width (required with columnWidth)");
    return s;
}

SurgeFront::SurgeFront(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), origin_(choice.coeffs->vector("origin")),
      direction_(choice.coeffs->vector("direction")),
      bulkFraction_(choice.coeffs->real("bulkFraction")), coeffs_(choice.coeffs) {
    const ParameterValues& p = *coeffs_;
    const double norm = direction_.norm();
    if (!(norm > 0.0) || !std::isfinite(norm))
        throw p.error("direction", "surgeFront: the direction must be a non-zero vector",
                      "write e.g. direction: [1, 0] (the front moves towards +x)");
    direction_ /= norm;
    if (p.has("columnWidth") != p.has("columnHeightRatio"))
        throw p.error(p.has("columnWidth") ? "columnWidth" : "columnHeightRatio",
                      "surgeFront: columnWidth (a) and columnHeightRatio (n^2) go together: "
                      "T = n t sqrt(g/a) needs both",
                      "give both, e.g. columnWidth: 0.05715 and columnHeightRatio: 2, or neither");
    if (p.has("columnWidth")) {
        columnWidth_ = p.real("columnWidth");
        columnHeightRatio_ = p.real("columnHeightRatio");
    }
}

bool SurgeFront::isBulkFluid(std::int32_t type, double numberDensity, double n0,
                             double bulkFraction) {
    return type == static_cast<std::int32_t>(ParticleType::Fluid) &&
           numberDensity >= bulkFraction * n0;
}

SurgeFront::Front SurgeFront::front(std::span<const Vector> position,
                                    std::span<const std::int32_t> type,
                                    std::span<const double> numberDensity, double n0,
                                    double bulkFraction, const Vector& origin,
                                    const Vector& direction) {
    Front f;
    double best = -great;
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (!isBulkFluid(type[i], numberDensity[i], n0, bulkFraction))
            continue;
        ++f.bulk;
        best = std::max(best, (position[i] - origin).dot(direction));
    }
    f.position = f.bulk > 0 ? best : std::nan("");
    return f;
}

std::pair<double, double> SurgeFront::scaled(double front, double time, double columnWidth,
                                             double columnHeightRatio, double gravity) {
    return {front / columnWidth,
            std::sqrt(columnHeightRatio) * time * std::sqrt(gravity / columnWidth)};
}

void SurgeFront::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<std::int32_t>(field::type);
    (void)ps.get<double>(fvpField::numberDensity);
    FVP_CHECK(fvp.fluidConstants().n0 > 0.0,
              InternalError(fmt::format("surgeFront '{}': the fluid reports n0 = {:g}", name(),
                                        fvp.fluidConstants().n0)));
    if (columnWidth_ > 0.0 && !(fvp.fluidConstants().gravity.norm() > 0.0))
        throw coeffs_->error("columnWidth",
                             fmt::format("surgeFront '{}': T = n t sqrt(g/a) needs gravity, but "
                                         "the fluid has none",
                                         name()),
                             "remove columnWidth and columnHeightRatio, or set the gravity");
}

void SurgeFront::execute(const RunState& state) {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    const FluidConstants& k = fvp.fluidConstants();
    const bool scale = columnWidth_ > 0.0;
    if (!file_) {
        std::vector<DatColumn> cols{{"x_f", "m"}, {"bulk", ""}};
        if (scale) {
            cols.push_back({"Z", ""});
            cols.push_back({"T", ""});
        }
        std::string title = fmt::format(
            "surge front x_f = max (r - o).d over fluid with n >= {:g} n0, o = ({:g}, {:g}) m, "
            "d = ({:g}, {:g})",
            bulkFraction_, origin_.x(), origin_.y(), direction_.x(), direction_.y());
        if (scale)
            title += fmt::format("; Z = x_f/a, T = n t sqrt(g/a), a = {:g} m, n^2 = {:g}, "
                                 "g = {:g} m/s^2",
                                 columnWidth_, columnHeightRatio_, k.gravity.norm());
        file_ = std::make_unique<DatFile>(outputDir(state) / "surgeFront.dat", title, cols);
    }
    const Front f =
        front(ps.get<Vector>(field::position), ps.get<std::int32_t>(field::type),
              ps.get<double>(fvpField::numberDensity), k.n0, bulkFraction_, origin_, direction_);
    std::vector<double> values{f.position, static_cast<double>(f.bulk)};
    if (scale) {
        const auto [z, t] =
            scaled(f.position, state.time, columnWidth_, columnHeightRatio_, k.gravity.norm());
        values.push_back(z);
        values.push_back(t);
    }
    file_->write(state.time, values);
}

} // namespace fvp::functionObjects
