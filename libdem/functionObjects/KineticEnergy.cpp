#include "libdem/functionObjects/KineticEnergy.hpp"

#include "libdem/solver/DemSystem.hpp"

#include <algorithm>

namespace fvp::dem {

KineticEnergy::KineticEnergy(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context) {}

KineticEnergy::Energy KineticEnergy::of(const BodyFields& f) {
    Energy e;
    for (std::size_t i = 0; i < f.mass.size(); ++i) {
        const double u2 = f.velocity[i].squaredNorm();
        e.translational += 0.5 * f.mass[i] * u2;
        e.rotational += 0.5 * f.inertia[i] * f.angularVelocity[i] * f.angularVelocity[i];
        e.maxSpeed = std::max(e.maxSpeed, std::sqrt(u2));
    }
    return e;
}

void KineticEnergy::check(const RunState& state) const {
    (void)demSystemOf(state.module, name());
}

void KineticEnergy::execute(const RunState& state) {
    const DemSystem& dem = demSystemOf(state.module, name());
    if (!file_)
        file_ = std::make_unique<DatFile>(outputDir(state) / "kineticEnergy.dat",
                                          "kinetic energy of the bodies per unit length",
                                          std::vector<DatColumn>{{"translational", "J/m"},
                                                                 {"rotational", "J/m"},
                                                                 {"total", "J/m"},
                                                                 {"maxSpeed", "m/s"}});
    const Energy e = of(dem.fields());
    file_->write(state.time,
                 {e.translational, e.rotational, e.translational + e.rotational, e.maxSpeed});
}

} // namespace fvp::dem
