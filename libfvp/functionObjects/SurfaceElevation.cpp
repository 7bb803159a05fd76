#include "libfvp/functionObjects/SurfaceElevation.hpp"

#include "libcore/particles/ParticleSet.hpp"
#include "libfvp/functionObjects/SurgeFront.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp::functionObjects {

ParameterSchema SurfaceElevation::schema() {
    ParameterSchema s("surfaceElevation");
    s.realList("points").unit("m").required().doc(
        "probe positions along x: [x0, x1, ...]; eta_k in the band |x - x_k| <= band");
    s.real("band").unit("m").positive().doc(
        "half-width of the band |x - x_k| <= band (default 1 dl)");
    s.real("bulkFraction")
        .defaultValue(0.8)
        .positive()
        .doc("bulk particles have numberDensity >= bulkFraction n0 (spray excluded)");
    s.real("reference")
        .unit("m")
        .defaultValue(0.0)
        .doc("still level y_ref subtracted from the elevation (the still depth above y = 0)");
    return s;
}

SurfaceElevation::SurfaceElevation(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), points_(choice.coeffs->reals("points")),
      bulkFraction_(choice.coeffs->real("bulkFraction")),
      reference_(choice.coeffs->real("reference")), coeffs_(choice.coeffs) {
    const ParameterValues& p = *coeffs_;
    if (points_.empty())
        throw p.error("points", fmt::format("surfaceElevation '{}': no probe positions", name()),
                      "list the x positions, e.g. points: [0, 0.26]");
    for (double x : points_)
        if (!std::isfinite(x))
            throw p.error(
                "points",
                fmt::format("surfaceElevation '{}': a probe position is not finite", name()),
                "give finite x positions in m");
    if (p.has("band"))
        band_ = p.real("band");
}

double SurfaceElevation::elevation(std::span<const Vector> position,
                                   std::span<const std::int32_t> type,
                                   std::span<const double> numberDensity, double n0,
                                   double bulkFraction, double x, double band, double spacing,
                                   double reference) {
    bool found = false;
    double top = -great;
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (!SurgeFront::isBulkFluid(type[i], numberDensity[i], n0, bulkFraction))
            continue;
        if (std::abs(position[i].x() - x) > band)
            continue;
        found = true;
        top = std::max(top, position[i].y());
    }
    return found ? top + 0.5 * spacing - reference : std::nan("");
}

double SurfaceElevation::band(const RunState& state) const {
    return band_ > 0.0 ? band_ : fvpProvider(state, name()).fluidConstants().spacing;
}

void SurfaceElevation::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    (void)ps.get<Vector>(field::position);
    (void)ps.get<std::int32_t>(field::type);
    (void)ps.get<double>(fvpField::numberDensity);
    const FluidConstants& k = fvp.fluidConstants();
    FVP_CHECK(k.n0 > 0.0 && k.spacing > 0.0,
              InternalError(fmt::format("surfaceElevation '{}': the fluid reports n0 = {:g}, "
                                        "dl = {:g}",
                                        name(), k.n0, k.spacing)));
}

void SurfaceElevation::execute(const RunState& state) {
    const FvpProvider& fvp = fvpProvider(state, name());
    const ParticleSet& ps = fvp.fluidParticles();
    const FluidConstants& k = fvp.fluidConstants();
    const double b = band(state);
    if (!file_) {
        std::vector<DatColumn> cols;
        std::string where;
        for (std::size_t j = 0; j < points_.size(); ++j) {
            cols.push_back({fmt::format("eta_{}", j), "m"});
            where += fmt::format("{}eta_{} at x = {:g}", j ? ", " : "", j, points_[j]);
        }
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "surfaceElevation.dat",
            fmt::format("surface elevation eta = max y + dl/2 - y_ref over fluid with n >= {:g} "
                        "n0 and |x - x_k| <= {:g} m, dl = {:g} m, y_ref = {:g} m: {} m",
                        bulkFraction_, b, k.spacing, reference_, where),
            cols);
    }
    const auto& x = ps.get<Vector>(field::position);
    const auto& type = ps.get<std::int32_t>(field::type);
    const auto& n = ps.get<double>(fvpField::numberDensity);
    std::vector<double> values;
    values.reserve(points_.size());
    for (double xk : points_)
        values.push_back(elevation(x, type, n, k.n0, bulkFraction_, xk, b, k.spacing, reference_));
    file_->write(state.time, values);
}

} // namespace fvp::functionObjects
