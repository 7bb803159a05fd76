// surgeFront: position of the surge front of the fluid, the dam-break benchmark of Martin &
// Moyce (1952) and Koshizuka & Oka (1996) (validation/README.md §1.1, §1.2).
//
// Description
//   The front is the largest distance along `direction` d (a unit vector, default [1, 0]) from
//   `origin` o over the fluid particles that belong to the bulk:
//       x_f = max_{i fluid, n_i >= beta n0} (r_i - o) . d
//   with beta = bulkFraction (default 0.8, README §1.1): spray and isolated drops ahead of the
//   front have a number density far below n0 and are left out. NaN while no particle is bulk.
//   With the column width a (columnWidth) and n^2 = height/width (columnHeightRatio) also
//       Z = x_f / a,    T = n t sqrt(g/a),   n = sqrt(n^2), g = |gravity|
//   Time-scale convention of README §1.1: the FRONT uses T = n t sqrt(g/a), i.e. t sqrt(2g/a)
//   for n^2 = 2 and t sqrt(g/a) for n^2 = 1 (the residual height, columnHeight, uses
//   tau = t sqrt(g/a) without n; mixing the two is the classic mistake). Measure x_f from the
//   back wall's inner face (origin) so that Z = 1 at t = 0. t is the run time (the lifted gate
//   of the experiments delays the measured front: README §1.1 adds a shift when comparing).
//
// Usage (system/controlDict.yaml)
//     functions:
//       front:
//         type: surgeFront
//         surgeFront:
//           origin: [0, 0]            # m, the back wall's inner face
//           direction: [1, 0]         # unit vector (normalised)
//           bulkFraction: 0.8         # bulk: numberDensity >= 0.8 n0
//           columnWidth: 0.05715      # a, m (optional: adds Z and T)
//           columnHeightRatio: 2      # n^2 (required with columnWidth)
//
// Output: postProcessing/<name>/<startTime>/surgeFront.dat, columns x_f (m) and bulk (number of
// bulk fluid particles); with columnWidth also Z and T (dimensionless).
//
// Reference: J. C. Martin, W. J. Moyce, Phil. Trans. R. Soc. Lond. A 244 (1952) 312-324.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <utility>

namespace fvp::functionObjects {

class SurgeFront : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "surge front x_f = max (r - origin).d over bulk fluid particles (n >= 0.8 n0), "
               "optionally Z = x_f/a and T = n t sqrt(g/a)";
    }
    SurgeFront(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    /// True when particle i is fluid and in the bulk: type fluid and n >= bulkFraction * n0.
    static bool isBulkFluid(std::int32_t type, double numberDensity, double n0,
                            double bulkFraction);

    struct Front {
        double position = 0.0; ///< x_f, m (NaN without bulk particles)
        Label bulk = 0;        ///< number of bulk fluid particles
    };
    /// x_f = max (r_i - origin).direction over the bulk fluid particles.
    static Front front(std::span<const Vector> position, std::span<const std::int32_t> type,
                       std::span<const double> numberDensity, double n0, double bulkFraction,
                       const Vector& origin, const Vector& direction);
    /// (Z, T) = (x_f / a, n t sqrt(g/a)) with n = sqrt(n^2).
    static std::pair<double, double> scaled(double front, double time, double columnWidth,
                                            double columnHeightRatio, double gravity);

protected:
    void execute(const RunState& state) override;

private:
    Vector origin_;
    Vector direction_;
    double bulkFraction_;
    double columnWidth_ = 0.0;       ///< a, m (0: not given)
    double columnHeightRatio_ = 0.0; ///< n^2
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
