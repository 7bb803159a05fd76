#include "libdem/functionObjects/BodyForces.hpp"

#include "libdem/solver/DemSystem.hpp"

#include <cmath>

namespace fvp::dem {

ParameterSchema BodyForces::schema() {
    ParameterSchema s("bodyForces");
    s.realList("bodies")
        .defaultValue(ParamValue(std::vector<double>{}))
        .doc("bodyIds to report (default: every body)");
    return s;
}

BodyForces::BodyForces(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), ids_(choice.coeffs->reals("bodies")) {
    for (double id : ids_)
        if (std::floor(id) != id)
            throw choice.coeffs->error("bodies", fmt::format("bodyId {} is not an integer", id),
                                       "list integer bodyIds, e.g. bodies: [0, 12]");
}

void BodyForces::execute(const RunState& state) {
    const DemSystem& dem = demSystemOf(state.module, name());
    const BodyFields& f = dem.fields();
    if (!file_) {
        if (ids_.empty()) {
            for (std::size_t i = 0; i < f.bodyId.size(); ++i)
                index_.push_back(i);
        } else {
            for (double id : ids_) {
                std::size_t found = f.bodyId.size();
                for (std::size_t i = 0; i < f.bodyId.size(); ++i)
                    if (f.bodyId[i] == static_cast<std::int64_t>(id))
                        found = i;
                if (found == f.bodyId.size())
                    throw Error(
                        fmt::format("bodyForces '{}': there is no body with bodyId {}", name(), id),
                        "system/controlDict.yaml: functions." + name() + ".bodyForces.bodies",
                        fmt::format("bodyIds run from the state file; this case has {} "
                                    "bodies",
                                    f.bodyId.size()));
                index_.push_back(found);
            }
        }
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "bodyForces.dat", "contact force and torque per body (long table)",
            std::vector<DatColumn>{{"bodyId", ""}, {"Fx", "N/m"}, {"Fy", "N/m"}, {"torque", "N"}});
    }
    for (std::size_t i : index_)
        file_->write(state.time, {static_cast<double>(f.bodyId[i]), f.force[i].x(), f.force[i].y(),
                                  f.torque[i]});
}

} // namespace fvp::dem
