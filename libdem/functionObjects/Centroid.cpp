#include "libdem/functionObjects/Centroid.hpp"

#include "libdem/solver/DemSystem.hpp"

#include <cmath>

namespace fvp::dem {

ParameterSchema Centroid::schema() {
    ParameterSchema s("centroid");
    s.real("length").unit("m").required().positive().doc("normalising length L (tank length)");
    s.vector("origin")
        .unit("m")
        .defaultValue(Vector(0.0, 0.0))
        .doc("point the centres are measured from");
    return s;
}

Centroid::Centroid(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), length_(choice.coeffs->real("length")),
      origin_(choice.coeffs->vector("origin")) {}

Vector Centroid::centroid(const std::vector<Vector>& positions, const Vector& origin) {
    if (positions.empty())
        return Vector::Constant(std::nan(""));
    Vector sum = Vector::Zero();
    for (const Vector& x : positions)
        sum += x - origin;
    return sum / static_cast<double>(positions.size());
}

void Centroid::check(const RunState& state) const {
    (void)demSystemOf(state.module, name());
}

void Centroid::execute(const RunState& state) {
    const DemSystem& dem = demSystemOf(state.module, name());
    if (!file_)
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "centroid.dat",
            fmt::format("centroid of {} bodies (eq. 48), L = {:g} m", dem.size(), length_),
            std::vector<DatColumn>{{"x_aver/L", ""}, {"y_aver/L", ""}});
    const Vector c = centroid(dem.fields().position, origin_) / length_;
    file_->write(state.time, {c.x(), c.y()});
}

} // namespace fvp::dem
