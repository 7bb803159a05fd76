#include "libdem/functionObjects/WallArrival.hpp"

namespace fvp::dem {

ParameterSchema WallArrival::schema() {
    ParameterSchema s("wallArrival");
    s.word("wall").doc("name of the wall in constant/demProperties.yaml (or give x)");
    s.real("x").unit("m").doc("watch the vertical line x = X instead of a wall");
    s.real("tolerance")
        .unit("m")
        .defaultValue(0.0)
        .nonNegative()
        .doc("arrival when a body surface is this close (0: touching)");
    s.real("startTime").unit("s").defaultValue(0.0).doc("arrivals before this time are ignored");
    return s;
}

WallArrival::WallArrival(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context) {
    const ParameterValues& p = *choice.coeffs;
    if (p.has("wall") == p.has("x"))
        throw p.error(p.has("wall") ? "x" : "wall",
                      "wallArrival needs either 'wall' or 'x', and not both",
                      "write e.g. wallArrival: { wall: right } or wallArrival: { x: 0.26 }");
    if (p.has("wall"))
        spec_.wall = p.word("wall");
    else
        spec_.x = p.real("x");
    spec_.tolerance = p.real("tolerance");
    spec_.startTime = p.real("startTime");
}

void WallArrival::start(const RunState& state) {
    dem_ = &demSystemOf(state.module, name());
    monitor_ = dem_->addArrivalMonitor(name(), spec_);
    FunctionObject::start(state);
}

void WallArrival::execute(const RunState& state) {
    const ArrivalRecord& r = dem_->arrival(monitor_);
    if (written_ || !r.arrived)
        return;
    file_ = std::make_unique<DatFile>(
        outputDir(state) / "wallArrival.dat",
        spec_.wall.empty() ? fmt::format("first arrival of a body at x = {:g} m", spec_.x)
                           : fmt::format("first arrival of a body at wall '{}'", spec_.wall),
        std::vector<DatColumn>{{"bodyId", ""}});
    file_->write(r.time, {static_cast<double>(r.bodyId)});
    written_ = true;
}

void WallArrival::end(const RunState& state) {
    if (enabled() && dem_)
        execute(state);
}

} // namespace fvp::dem
