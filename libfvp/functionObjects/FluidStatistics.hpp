// fluidStatistics: global monitors of the fluid: particle count and volume, density drift,
// largest speed and energies (the hydrostatic-tank check of METHOD §13.3 item 2: max |u| and the
// drift of the mean n/n0).
//
// Description
//   Over the FLUID particles i (solids, walls and inactive particles excluded), m = rho_l V:
//       N,   volume N V (m^2 per unit depth in 2D)
//       <n/n0> = mean of n_i / n0 over the fluid particles NOT flagged freeSurface (the free
//                surface has a truncated neighbourhood; NaN when every particle is flagged)
//       max |u_i|
//       E_k = sum_i m |u_i|^2 / 2
//       E_p = - sum_i m g . (r_i - r_ref)     (= sum m |g| (y_i - y_ref) for g = (0, -|g|))
//       E = E_k + E_p                          all per unit depth in 2D (J/m)
//   r_ref = `reference` (default [0, 0]). Without viscosity and dissipation E stays constant;
//   its decay is the dissipated energy.
//
// Usage (system/controlDict.yaml)
//     functions:
//       fluid:
//         type: fluidStatistics
//         fluidStatistics: { reference: [0, 0] }
//
// Output: postProcessing/<name>/<startTime>/fluidStatistics.dat, columns count, volume (m^2),
// n/n0, maxSpeed (m/s), kineticEnergy, potentialEnergy, totalEnergy (J/m).
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"
#include "libfvp/solver/FvpProvider.hpp"

#include <cstdint>
#include <memory>
#include <span>

namespace fvp::functionObjects {

class FluidStatistics : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "fluid count, volume, mean n/n0 (density drift), max |u|, kinetic and potential "
               "energy (J/m)";
    }
    FluidStatistics(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    struct Statistics {
        Label count = 0;               ///< fluid particles
        double volume = 0.0;           ///< N V, m^d
        double meanDensityRatio = 0.0; ///< mean n/n0 over non-free-surface fluid (NaN if none)
        double maxSpeed = 0.0;         ///< m/s
        double kinetic = 0.0;          ///< J/m in 2D
        double potential = 0.0;        ///< J/m in 2D
    };
    /// The statistics of the fluid particles, summed in particle order (deterministic).
    static Statistics of(std::span<const Vector> position, std::span<const Vector> velocity,
                         std::span<const std::int32_t> type, std::span<const double> numberDensity,
                         std::span<const std::int32_t> freeSurface, const FluidConstants& fluid,
                         const Vector& reference);

protected:
    void execute(const RunState& state) override;

private:
    Vector reference_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
