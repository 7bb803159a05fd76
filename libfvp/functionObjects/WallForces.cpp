#include "libfvp/functionObjects/WallForces.hpp"

#include "libcore/util/Strings.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <fmt/format.h>

namespace fvp::functionObjects {

ParameterSchema WallForces::schema() {
    ParameterSchema s("wallForces");
    s.wordList("groups")
        .defaultValue(ParamValue(std::vector<std::string>{}))
        .doc("boundary groups to report, e.g. [tank.left, plate] (default: every group)");
    return s;
}

WallForces::WallForces(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), groups_(choice.coeffs->words("groups")),
      coeffs_(choice.coeffs) {}

std::vector<std::size_t> WallForces::selectGroups(const std::vector<std::string>& wanted,
                                                  const std::vector<std::string>& known,
                                                  const ParameterValues& coeffs,
                                                  const std::string& objectName) {
    std::vector<std::size_t> out;
    if (wanted.empty()) {
        if (known.empty())
            throw coeffs.error(
                "groups",
                fmt::format("wallForces '{}': the fluid has no boundary groups", objectName),
                "remove the function object, or add walls to the case "
                "(particleGen)");
        for (std::size_t g = 0; g < known.size(); ++g)
            out.push_back(g);
        return out;
    }
    for (const std::string& w : wanted) {
        std::size_t g = 0;
        while (g < known.size() && known[g] != w)
            ++g;
        if (g == known.size())
            throw coeffs.error("groups",
                               fmt::format("wallForces '{}': unknown boundary group '{}'.{}",
                                           objectName, w, didYouMean(w, known)),
                               known.empty() ? std::string("the fluid has no boundary groups")
                                             : "boundary groups of this case: " + join(known));
        for (std::size_t k : out)
            if (k == g)
                throw coeffs.error(
                    "groups",
                    fmt::format("wallForces '{}': group '{}' is listed twice", objectName, w),
                    "list each group once");
        out.push_back(g);
    }
    return out;
}

std::vector<double> WallForces::row(const BoundaryForce& f) {
    const Vector total = f.pressure + f.viscous;
    return {f.pressure.x(), f.pressure.y(), f.viscous.x(), f.viscous.y(), total.x(), total.y()};
}

void WallForces::check(const RunState& state) const {
    const FvpProvider& fvp = fvpProvider(state, name());
    (void)selectGroups(groups_, fvp.groupNames(), *coeffs_, name());
}

void WallForces::execute(const RunState& state) {
    const FvpProvider& fvp = fvpProvider(state, name());
    const std::vector<std::string>& names = fvp.groupNames();
    const std::span<const BoundaryForce> forces = fvp.boundaryForces();
    FVP_CHECK(forces.size() == names.size(),
              InternalError(fmt::format("wallForces '{}': {} boundary forces for {} groups", name(),
                                        forces.size(), names.size())));
    if (!file_) {
        index_ = selectGroups(groups_, names, *coeffs_, name());
        const std::string unit = dim == 2 ? "N/m" : "N";
        std::vector<DatColumn> cols;
        std::vector<std::string> chosen;
        for (std::size_t g : index_) {
            chosen.push_back(names[g]);
            for (const char* part : {"pressure", "viscous", "total"})
                for (const char* c : {"Fx", "Fy"})
                    cols.push_back({fmt::format("{}.{}.{}", names[g], part, c), unit});
        }
        file_ = std::make_unique<DatFile>(
            outputDir(state) / "wallForces.dat",
            fmt::format("force of the fluid on the boundary groups {} (pressure, viscous, total"
                        "{})",
                        join(chosen), dim == 2 ? ", per unit depth" : ""),
            cols);
    }
    std::vector<double> values;
    values.reserve(6 * index_.size());
    for (std::size_t g : index_) {
        const std::vector<double> r = row(forces[g]);
        values.insert(values.end(), r.begin(), r.end());
    }
    file_->write(state.time, values);
}

} // namespace fvp::functionObjects
