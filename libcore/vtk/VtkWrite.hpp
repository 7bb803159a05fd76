// vtkWrite: writes the particles as binary appended VTU files plus a .pvd collection with the
// times, for ParaView. (Built only when OpenFVP is configured with VTK.)
//
// YAML:
//     functions:
//       vtk:
//         type: vtkWrite
//         writeControl: adjustableRunTime
//         writeInterval: 0.01
//         vtkWrite: { fields: [velocity, pressure, type, bodyId], directory: VTK }
//
// Output: <directory>/<case>_<timeIndex>.vtu and <directory>/<case>.pvd. A restarted run keeps
// the series written before its start time and continues it.
//
// Not run by fvpPostProcess on saved times: fvpToVTK converts them (savedTimesLimitation()).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/vtk/VtuWriter.hpp"

namespace fvp {

class VtkWrite : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "particles as binary VTU files and a .pvd time collection for ParaView";
    }
    VtkWrite(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;
    std::string savedTimesLimitation() const override {
        return "fvpToVTK converts saved time directories to VTU files (the same files, from the "
               "saved fields)";
    }

protected:
    void execute(const RunState& state) override;

private:
    std::vector<std::string> fields_;
    std::shared_ptr<const ParameterValues> coeffs_;
    std::filesystem::path dir_;
    PvdCollection pvd_;
};

} // namespace fvp
