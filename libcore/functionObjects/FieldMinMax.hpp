// fieldMinMax: minimum and maximum of particle fields over all particles (vector fields by
// magnitude), one line per execution.
//
// YAML:
//     functions:
//       minMax:
//         type: fieldMinMax
//         fieldMinMax: { fields: [pressure, velocity] }
//
// Output: postProcessing/<name>/<startTime>/fieldMinMax.dat with columns min(f), max(f) per field.
// On saved times (fvpPostProcess) only the fields the state files hold (FieldFlags::restart).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>

namespace fvp {

class FieldMinMax : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "minimum and maximum of particle fields (vectors by magnitude)";
    }
    FieldMinMax(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

protected:
    void execute(const RunState& state) override;

private:
    std::vector<std::string> fields_;
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp
