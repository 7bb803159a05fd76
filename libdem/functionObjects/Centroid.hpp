// centroid: the mean of the body centres, normalised by a length L [Z09 eq. 48].
//
// Description
//     x_aver = (1/N) sum_i x_i,   y_aver = (1/N) sum_i y_i   (unweighted, as eq. 48)
//   measured from `origin`; written as x_aver/L and y_aver/L (L = 0.26 m, the tank length, in the
//   paper's cylinder collapse; compare t = 0 with zhang2009_initial_com_geometry.csv).
//
// Usage (system/controlDict.yaml)
//     functions:
//       com:
//         type: centroid
//         centroid: { length: 0.26 }
//
// Output: postProcessing/<name>/<startTime>/centroid.dat, columns x_aver/L, y_aver/L.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <memory>

namespace fvp::dem {

class Centroid : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "mean of the body centres over a length L (eq. 48): x_aver/L, y_aver/L";
    }
    Centroid(const ModelChoice& choice, const FunctionObjectContext& context);
    /// The case must have bodies (refused before anything is written).
    void check(const RunState& state) const override;

    /// (x_aver, y_aver) of a body set relative to `origin` (m); NaN for no bodies.
    static Vector centroid(const std::vector<Vector>& positions, const Vector& origin);

protected:
    void execute(const RunState& state) override;

private:
    double length_;
    Vector origin_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::dem
