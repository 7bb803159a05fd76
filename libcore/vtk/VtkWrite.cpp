#include "libcore/vtk/VtkWrite.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/driver/SolverModule.hpp"

#include <fmt/format.h>

namespace fvp {

namespace fs = std::filesystem;

ParameterSchema VtkWrite::schema() {
    ParameterSchema s("vtkWrite");
    s.wordList("fields")
        .defaultValue(ParamValue(std::vector<std::string>{}))
        .doc("particle fields to write (empty: every field marked for output)");
    s.string("directory").defaultValue("VTK").doc("output directory, relative to the case");
    return s;
}

namespace {
fs::path pvdPath(const FunctionObjectContext& ctx, const fs::path& dir) {
    return ctx.runCase.dir() / dir / (ctx.runCase.name() + ".pvd");
}
} // namespace

VtkWrite::VtkWrite(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context), fields_(choice.coeffs->words("fields")),
      coeffs_(choice.coeffs), dir_(choice.coeffs->string("directory")),
      pvd_(fs::exists(pvdPath(context, dir_)) ? PvdCollection::read(pvdPath(context, dir_))
                                              : PvdCollection(pvdPath(context, dir_))) {
    // Keep the series written before this run's start; this run writes the rest again.
    pvd_.truncateFrom(context.startTime);
}

void VtkWrite::check(const RunState& state) const {
    checkFieldNames(state.module.particles(), fields_, *coeffs_, "fields", name());
}

void VtkWrite::execute(const RunState& state) {
    const fs::path file = state.runCase.dir() / dir_ /
                          fmt::format("{}_{}.vtu", state.runCase.name(), state.timeIndex);
    writeVtu(file, state.module.particles(), state.time, fields_);
    pvd_.add(state.time, file);
    pvd_.write();
}

} // namespace fvp
