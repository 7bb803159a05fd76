// pressureProbes: the pressure at fixed points, a Shepard (normalised) average of the particle
// pressures around each point.
//
// Description
//   At each probe point x_k
//       p(x_k) = sum_j w_j p_j / sum_j w_j,    w_j = (1 - r_j/h)^2 for r_j = |r_j - x_k| < h
//   over the particles whose type enters the pressure sums of the solver (fluid, solid, wall,
//   plate; not dummy, whose pressure is not solved, nor inactive: ParticleType.hpp, METHOD §0).
//   h = radius (default 2 dl). The average reproduces a constant field exactly and a linear
//   one to O(h) near a free surface or a wall (where the neighbourhood is one-sided); NaN when
//   no particle is within h of the point (a probe in air). Free-surface particles enter with
//   their Dirichlet value p = 0.
//
// Usage (system/controlDict.yaml)
//     functions:
//       probes:
//         type: pressureProbes
//         writeControl: runTime
//         writeInterval: 0.001
//         pressureProbes:
//           points: [0.26, 0.003,       # x_0, y_0  (m): a flat list of coordinate pairs,
//                    0.26, 0.015]       # x_1, y_1  (the parameter layer has no list of vectors)
//           radius: 2.0e-3              # h, m (default 2 dl)
//
// Output: postProcessing/<name>/<startTime>/pressureProbes.dat, columns p_0, p_1, ... (Pa) in
// the order of `points`; the header lists the points.
#pragma once

#include "libcore/functionObjects/FunctionObject.hpp"

#include <cstdint>
#include <memory>
#include <span>

namespace fvp::functionObjects {

class PressureProbes : public FunctionObject {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "pressure at points: Shepard average sum w p / sum w, w = (1 - r/h)^2, over the "
               "particles of the pressure sums";
    }
    PressureProbes(const ModelChoice& choice, const FunctionObjectContext& context);

    void check(const RunState& state) const override;

    /// Shepard weight (1 - r/h)^2 for r < h, else 0.
    static double weight(double r, double h);
    /// p at `point`: sum w p / sum w over the particles whose type enters Sum::Pressure; NaN
    /// when no such particle is closer than h.
    static double probe(std::span<const Vector> position, std::span<const double> pressure,
                        std::span<const std::int32_t> type, const Vector& point, double h);

    const std::vector<Vector>& points() const { return points_; }

protected:
    void execute(const RunState& state) override;

private:
    double radius(const RunState& state) const;

    std::vector<Vector> points_;
    double radius_ = 0.0; ///< h, m (0: 2 dl)
    std::shared_ptr<const ParameterValues> coeffs_;
    std::unique_ptr<DatFile> file_;
};

} // namespace fvp::functionObjects
