// columnHeight: residual height of the collapsing column at the back wall, the second quantity
// of the dam-break benchmark of Martin & Moyce (1952) (validation/README.md §1.1).
//
// Description
//   The height eta is the largest height above `origin` over the bulk fluid particles in a band
//   of half-width b next to the back wall:
//       eta = max_{i fluid, n_i >= beta n0, |x_i - o_x| <= b} (y_i - o_y)
//   with beta = bulkFraction (default 0.8, as surgeFront) and b = band (default 2 dl, the
//   particle spacing). NaN while no bulk particle is in the band. With the column width a
//   (columnWidth) and n^2 = height/width (columnHeightRatio) also
//       H = eta / (n^2 a),    tau = t sqrt(g/a),   g = |gravity|
//   Time-scale convention of README §1.1: the HEIGHT uses tau = t sqrt(g/a) WITHOUT the factor
//   n (the front, surgeFront, uses T = n t sqrt(g/a)). H = 1 at t = 0.
//
// Usage (system/controlDict.yaml)
//     functions:
//       height:
//         type: columnHeight
//         columnHeight:
//           origin: [0, 0]            # m, the back wall's inner face at the floor
//           band: 2.0e-3              # m, default 2 dl
//           bulkFraction: 0.8
//           columnWidth: 0.05715      # a, m (optional: adds H and tau)
//           columnHeightRatio: 2      # n^2 (required with columnWidth)
//
// Output: postProcessing/<name>/<startTime>/columnHeight.dat, columns eta (m) and bulk (number
// of bulk fluid particles in the band); with columnWidth also H and tau (dimensionless).
//
// Reference: J. C. Martin, W. J. Moyce, Phil. Trans. R. Soc. Lond. A 244 (1952) 312-324.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <utility>

namespace fvp::functionObjects {

class ColumnHeight : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "residual column height eta = max (y - origin.y) over bulk fluid within a band "
               "at the back wall, optionally H = eta/(n^2 a) and tau = t sqrt(g/a)";
    }
    ColumnHeight(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    struct Height {
        double height = 0.0; ///< eta, m (NaN without bulk particles in the band)
        Label bulk = 0;      ///< number of bulk fluid particles in the band
    };
    /// eta = max (y_i - origin.y) over bulk fluid particles with |x_i - origin.x| <= band.
    static Height height(std::span<const Vector> position, std::span<const std::int32_t> type,
                         std::span<const double> numberDensity, double n0, double bulkFraction,
                         const Vector& origin, double band);
    /// (H, tau) = (eta / (n^2 a), t sqrt(g/a)).
    static std::pair<double, double> scaled(double height, double time, double columnWidth,
                                            double columnHeightRatio, double gravity);

protected:
    void execute(const RunState& state) override;

private:
    /// b: the given band, else 2 dl of the fluid.
    double band(const RunState& state) const;

    Vector origin_;
    double bulkFraction_;
    double band_ = 0.0;              ///< m (0: 2 dl)
    double columnWidth_ = 0.0;       ///< a, m (0: not given)
    double columnHeightRatio_ = 0.0; ///< n^2
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
