#include "libfvp/solver/FvpProvider.hpp"

#include "libcore/driver/SolverModule.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"

#include <fmt/format.h>

namespace fvp {

const FvpProvider& fvpProvider(const RunState& state, const std::string& objectName) {
    if (const auto* p = dynamic_cast<const FvpProvider*>(&state.module))
        return *p;
    throw InputError(fmt::format("function object '{}' needs the FVP fluid, but the solver "
                                 "module of this case has none",
                                 objectName),
                     InputLocation{"system/controlDict.yaml", "functions." + objectName, -1, -1},
                     "remove the function object, or run the case with an FVP solver "
                     "(solver: fvpFlow, or a coupled FVP-DEM solver)");
}

} // namespace fvp
