// A linear solver built as a case builds it: from the `pressure` model block of a
// system/fvpSolution.yaml text (the solver tests of tests/fvp and tests/unit). Header only.
#pragma once

#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/registerFvpModels.hpp"

#include <memory>
#include <string>

namespace fvp::test {

/// The values of the pressure entry of `yaml` (a whole fvpSolution.yaml text), as a case reads
/// them (InputError for a bad entry).
inline ParameterValues readPressure(const std::string& yaml) {
    registerFvpModels();
    ParameterSchema s("fvpSolution");
    s.model("pressure", "fvpLinearSolver").required().doc("pressure solver");
    return s.read(Dictionary::fromString(yaml, "fvpSolution.yaml"));
}

/// The solver `type` with the coefficients `coeffs` (the content of a YAML flow map).
inline std::unique_ptr<LinearSolver> pressureSolver(const std::string& type,
                                                    const std::string& coeffs = "") {
    const ParameterValues p =
        readPressure("pressure: {type: " + type + ", " + type + ": {" + coeffs + "}}\n");
    return LinearSolverFactory::instance().create(p.model("pressure"));
}

} // namespace fvp::test
