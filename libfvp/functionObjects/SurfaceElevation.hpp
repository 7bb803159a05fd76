// surfaceElevation: the free-surface elevation at fixed x positions, for wave and sloshing
// cases (the standing wave of validation/README.md, tutorials/fvp/standingWave).
//
// Description
//   At each probe position x_k the elevation is the top of the highest bulk fluid particle's
//   cell in a vertical band of half-width b around x_k, above the still level:
//       eta_k = max_{i fluid, n_i >= beta n0, |x_i - x_k| <= b} y_i  +  dl/2  -  y_ref
//   with beta = bulkFraction (default 0.8, as surgeFront: spray and drops are left out),
//   b = band (default 1 dl, the particle spacing), dl/2 the half cell above the top particle
//   (a block of still water of depth h on the floor y = 0 gives max y_i = h - dl/2, so
//   eta = h - y_ref) and y_ref = reference (the still depth; default 0: eta is the height
//   above y = 0). NaN while no bulk particle is in the band; that includes the start time of a
//   run from particleGen's state, whose number density stays 0 until the first step.
//   Note: at r_e = 3.1 dl the top row of a free surface has n ~ 0.64 n0 on the lattice
//   (METHOD §5.1; ~0.73 n0 once the surface rows have settled), and 0.8-0.9 n0 next to a wall
//   that rises above the water. With the default beta = 0.8 the top row is not bulk in the open
//   (eta reads about one dl low there) and flickers at a wall (eta jumps by dl); beta = 0.5
//   counts the whole top row and still leaves isolated drops out (tutorials/fvp/standingWave).
//
// Usage (system/controlDict.yaml)
//     functions:
//       elevation:
//         type: surfaceElevation
//         writeControl: adjustableRunTime
//         writeInterval: 0.005
//         surfaceElevation:
//           points: [0, 0.26]          # x_0, x_1, ... (m): probe positions along x
//           band: 5.0e-3               # b, m (default 1 dl)
//           bulkFraction: 0.8          # bulk: numberDensity >= 0.8 n0
//           reference: 0.12            # y_ref, m (default 0): the still depth
//
// Output: postProcessing/<name>/<startTime>/surfaceElevation.dat, columns eta_0, eta_1, ... (m)
// in the order of `points`; the header lists the positions, b and y_ref.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace fvp::functionObjects {

class SurfaceElevation : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "free-surface elevation eta = max y + dl/2 - reference over bulk fluid particles "
               "in a band |x - x_k| <= b at probe positions x_k";
    }
    SurfaceElevation(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    /// eta = max y_i + dl/2 - reference over the fluid particles with n_i >= bulkFraction n0
    /// and |x_i - x| <= band; NaN when there is none.
    static double elevation(std::span<const Vector> position, std::span<const std::int32_t> type,
                            std::span<const double> numberDensity, double n0, double bulkFraction,
                            double x, double band, double spacing, double reference);

    const std::vector<double>& points() const { return points_; }

protected:
    void execute(const RunState& state) override;

private:
    /// b: the given band, else 1 dl of the fluid.
    double band(const RunState& state) const;

    std::vector<double> points_; ///< x_k, m
    double band_ = 0.0;          ///< m (0: 1 dl)
    double bulkFraction_;
    double reference_; ///< y_ref, m
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
