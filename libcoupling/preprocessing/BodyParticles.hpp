// bodyParticles: the SOLID particles of every rigid body placed so far, and the fluid they
// displace removed (METHOD §13.2 [derived]).
//
// Each disc of diameter D centred at r_c gets the particles of its own body-local lattice,
//     r_i = r_c + Rot(theta) q,   q in dl Z^2,  |q| < D/2 (strict; 69 particles for D = 10 dl),
// of type solid with the body's bodyId (its index in the scene). The bodies' lattices need not
// fall on the fluid's (a hexagonal stack does not): every fluid particle with |x - r_c| < D/2,
// or closer than `clearance` dl to a solid particle, is deleted. The settling phase of the case
// relaxes the gaps that remain.
//
// YAML (system/particleGenDict.yaml), after the fluid and the body generators:
//     generators:
//       water:     { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0.12] } }
//       stack:     { type: cylinderLayers, cylinderLayers: { layers: 6, ... } }
//       cylinders:
//         type: bodyParticles
//         bodyParticles:
//           clearance: 0.75        # dl; fluid closer than this to a solid particle is deleted
//
// Errors: no bodies yet, bodies that have particles already (bodyParticles listed twice), or a
// body's particle closer than dl/2 to a wall, dummy or plate particle (a body in a wall; the
// generic overlap check of particleGen reports it with both generators named).
#pragma once

#include "libcore/preprocessing/Scene.hpp"

#include <vector>

namespace fvp::coupling {

/// The body-local lattice points q in dl Z^2 with |q| < D/2 (ascending rows, then columns).
std::vector<Vector> bodyLattice(double diameter, double spacing);

class BodyParticles : public SceneGenerator {
public:
    static ParameterSchema schema();
    static std::string description() {
        return "solid particles of every body placed so far, on its own lattice; removes the "
               "fluid they displace";
    }
    BodyParticles(const ModelChoice& choice, const SceneGenerator::Context& context);
    void generate(Scene& scene) const override;

private:
    double clearance_;
};

} // namespace fvp::coupling
