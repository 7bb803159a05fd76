#include "libcore/functionObjects/FieldMinMax.hpp"

#include "libcore/driver/SolverModule.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp {

ParameterSchema FieldMinMax::schema() {
    ParameterSchema s("fieldMinMax");
    s.wordList("fields").required().doc("particle fields to report (see the VTU output)");
    return s;
}

FieldMinMax::FieldMinMax(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), fields_(choice.coeffs->words("fields")),
      coeffs_(choice.coeffs) {}

void FieldMinMax::check(const RunState& state) const {
    const ParticleSet& ps = state.module.particles();
    checkFieldNames(ps, fields_, *coeffs_, "fields", name());
    if (!state.savedState)
        return;
    for (const auto& f : fields_)
        if (!ps.field(f).info.flags.restart)
            throw coeffs_->error(
                "fields",
                fmt::format("function object '{}': field '{}' is not saved in the time "
                            "directories (the solver computes it while it steps), so it has no "
                            "values on saved times",
                            name(), f),
                "leave it out for fvpPostProcess, or monitor it while the solver runs");
}

void FieldMinMax::execute(const RunState& state) {
    const ParticleSet& ps = state.module.particles();
    if (!file_) {
        std::vector<DatColumn> cols;
        for (const auto& f : fields_) {
            const auto& info = ps.field(f).info;
            const std::string label = info.type == FieldType::Vec ? "mag(" + f + ")" : f;
            cols.push_back({"min(" + label + ")", info.unit == "-" ? "" : info.unit});
            cols.push_back({"max(" + label + ")", info.unit == "-" ? "" : info.unit});
        }
        file_ = std::make_unique<DatFile>(outputDir(state) / "fieldMinMax.dat",
                                          "fieldMinMax of " + join(fields_), cols);
    }
    std::vector<double> values;
    for (const auto& f : fields_) {
        double lo = great, hi = -great;
        std::visit(
            [&](const auto& vec) {
                for (const auto& v : vec) {
                    double x;
                    if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vector>)
                        x = v.norm();
                    else
                        x = static_cast<double>(v);
                    lo = std::min(lo, x);
                    hi = std::max(hi, x);
                }
            },
            ps.field(f).data);
        if (ps.empty())
            lo = hi = std::nan("");
        values.push_back(lo);
        values.push_back(hi);
    }
    file_->write(state.time, values);
}

} // namespace fvp
