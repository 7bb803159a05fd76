#include "libdem/functionObjects/BodyForces.hpp"

#include "libdem/solver/DemSystem.hpp"

#include <cmath>

namespace fvp::dem {

namespace {
// The body fields of the coupled solver (libcoupling CoupledSystem.hpp), in column order.
constexpr const char* splitFields[] = {bodyField::fluidPressureForce, bodyField::fluidViscousForce,
                                       bodyField::contactForceMean,   bodyField::gravityForce,
                                       bodyField::fluidTorque,        bodyField::contactTorqueMean};
} // namespace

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
        split_ = dem.bodies().has(splitFields[0]);
        std::vector<DatColumn> columns{
            {"bodyId", ""}, {"Fx", "N/m"}, {"Fy", "N/m"}, {"torque", "N"}};
        if (split_)
            for (const char* c : {"pressureFx", "pressureFy", "viscousFx", "viscousFy",
                                  "contactMeanFx", "contactMeanFy", "gravityFx", "gravityFy"})
                columns.push_back({c, "N/m"});
        if (split_)
            for (const char* c : {"fluidTorque", "contactMeanTorque"})
                columns.push_back({c, "N"});
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "bodyForces.dat",
            split_ ? "forces and torques per body: last DEM sub-step contact, fluid pressure and "
                     "viscous, step-mean contact, weight (long table)"
                   : "contact force and torque per body (long table)",
            std::move(columns));
    }
    std::vector<double> row;
    for (std::size_t i : index_) {
        row = {static_cast<double>(f.bodyId[i]), f.force[i].x(), f.force[i].y(), f.torque[i]};
        if (split_) {
            for (int k = 0; k < 4; ++k) {
                const Vector& v = dem.bodies().get<Vector>(splitFields[k])[i];
                row.push_back(v.x());
                row.push_back(v.y());
            }
            for (int k = 4; k < 6; ++k)
                row.push_back(dem.bodies().get<double>(splitFields[k])[i]);
        }
        file_->write(state.time, row);
    }
}

} // namespace fvp::dem
