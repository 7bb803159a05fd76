#include "libfvp/functionObjects/ColumnHeight.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/functionObjects/SurgeFront.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::functionObjects {

ParameterSchema ColumnHeight::schema() {
    ParameterSchema s("columnHeight");
    s.vector("origin")
        .unit("m")
        .defaultValue(Vector(Vector::Zero()))
        .doc("foot of the back wall's inner face: x of the band, y the height is measured from");
    s.real("band").unit("m").positive().doc(
        "half-width of the band |x - origin.x| <= band (default 2 dl)");
    s.real("bulkFraction")
        .defaultValue(0.8)
        .positive()
        .doc("bulk particles have numberDensity >= bulkFraction n0 (spray excluded)");
    s.real("columnWidth")
        .unit("m")
        .positive()
        .doc("initial column width a: also write H = eta/(n^2 a) and tau = t sqrt(g/a)");
    s.real("columnHeightRatio")
        .positive()
        .doc("n^2 = initial column height / width (required with columnWidth)");
    return s;
}

ColumnHeight::ColumnHeight(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), origin_(choice.coeffs->vector("origin")),
      bulkFraction_(choice.coeffs->real("bulkFraction")), coeffs_(choice.coeffs) {
    const ParameterValues& p = *coeffs_;
    if (p.has("band"))
        band_ = p.real("band");
    if (p.has("columnWidth") != p.has("columnHeightRatio"))
        throw p.error(p.has("columnWidth") ? "columnWidth" : "columnHeightRatio",
                      "columnHeight: columnWidth (a) and columnHeightRatio (n^2) go together: "
                      "H = eta/(n^2 a) needs both",
                      "give both, e.g. columnWidth: 0.05715 and columnHeightRatio: 2, or neither");
    if (p.has("columnWidth")) {
        columnWidth_ = p.real("columnWidth");
        columnHeightRatio_ = p.real("columnHeightRatio");
    }
}

ColumnHeight::Height ColumnHeight::height(std::span<const Vector> position,
                                          std::span<const std::int32_t> type,
                                          std::span<const double> numberDensity, double n0,
                                          double bulkFraction, const Vector& origin, double band) {
    Height h;
    double best = -great;
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (!SurgeFront::isBulkFluid(type[i], numberDensity[i], n0, bulkFraction))
            continue;
        const Vector r = position[i] - origin;
        if (std::abs(r.x()) > band)
            continue;
        ++h.bulk;
        best = std::max(best, r.y());
    }
    h.height = h.bulk > 0 ? best : std::nan("");
    return h;
}

std::pair<double, double> ColumnHeight::scaled(double height, double time, double columnWidth,
                                               double columnHeightRatio, double gravity) {
    return {height / (columnHeightRatio * columnWidth), time * std::sqrt(gravity / columnWidth)};
}

double ColumnHeight::band(const RunState& state) const {
    return band_ > 0.0 ? band_ : 2.0 * fvpProvider(state, name()).fluidConstants().spacing;
}

void ColumnHeight::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<std::int32_t>(field::type);
    (void)ps.get<double>(fvpField::numberDensity);
    const FluidConstants& k = fvp.fluidConstants();
    FVP_CHECK(k.n0 > 0.0 && (band_ > 0.0 || k.spacing > 0.0),
              InternalError(fmt::format("columnHeight '{}': the fluid reports n0 = {:g}, dl = {:g}",
                                        name(), k.n0, k.spacing)));
    if (columnWidth_ > 0.0 && !(k.gravity.norm() > 0.0))
        throw coeffs_->error("columnWidth",
                             fmt::format("columnHeight '{}': tau = t sqrt(g/a) needs gravity, but "
                                         "the fluid has none",
                                         name()),
                             "remove columnWidth and columnHeightRatio, or set the gravity");
}

void ColumnHeight::execute(const RunState& state) {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    const FluidConstants& k = fvp.fluidConstants();
    const double b = band(state);
    const bool scale = columnWidth_ > 0.0;
    if (!file_) {
        std::vector<DatColumn> cols{{"eta", "m"}, {"bulk", ""}};
        if (scale) {
            cols.push_back({"H", ""});
            cols.push_back({"tau", ""});
        }
        std::string title = fmt::format(
            "column height eta = max (y - o_y) over fluid with n >= {:g} n0 and |x - o_x| <= "
            "{:g} m, o = ({:g}, {:g}) m",
            bulkFraction_, b, origin_.x(), origin_.y());
        if (scale)
            title += fmt::format("; H = eta/(n^2 a), tau = t sqrt(g/a), a = {:g} m, n^2 = {:g}, "
                                 "g = {:g} m/s^2",
                                 columnWidth_, columnHeightRatio_, k.gravity.norm());
        file_ = std::make_unique<DatFile>(outputDir(state) / "columnHeight.dat", title, cols);
    }
    const Height h =
        height(ps.get<Vector>(field::position), ps.get<std::int32_t>(field::type),
               ps.get<double>(fvpField::numberDensity), k.n0, bulkFraction_, origin_, b);
    std::vector<double> values{h.height, static_cast<double>(h.bulk)};
    if (scale) {
        const auto [hh, tau] =
            scaled(h.height, state.time, columnWidth_, columnHeightRatio_, k.gravity.norm());
        values.push_back(hh);
        values.push_back(tau);
    }
    file_->write(state.time, values);
}

} // namespace fvp::functionObjects
