#include "libcoupling/pms/RigidProjection.hpp"

#include "libcore/error/Error.hpp"
#include "libfvp/operators/EnumWords.hpp"

#include <fmt/format.h>

#include <array>

namespace fvp::coupling {

namespace {
// In enumerator order.
constexpr std::array<const char*, 3> inertiaWords{"particles", "particlesCell", "disc"};
constexpr std::array<const char*, 2> omegaWords{"direct", "incremental"};
} // namespace

InertiaModel parseInertiaModel(const std::string& word) {
    return enumWords::parse<InertiaModel>(word, inertiaWords, "PMS inertia model");
}

OmegaForm parseOmegaForm(const std::string& word) {
    return enumWords::parse<OmegaForm>(word, omegaWords, "PMS angular velocity form");
}

std::vector<std::string> inertiaModelNames() {
    return enumWords::words(inertiaWords);
}

std::vector<std::string> omegaFormNames() {
    return enumWords::words(omegaWords);
}

double bodyInertia(InertiaModel model, std::span<const Vector> q0, double particleMass,
                   double diameter, double spacing) {
    const double mass = particleMass * static_cast<double>(q0.size());
    switch (model) {
    case InertiaModel::Disc:
        return mass * diameter * diameter / 8.0;
    case InertiaModel::Particles:
    case InertiaModel::ParticlesCell: {
        double sum = 0.0;
        for (const Vector& q : q0)
            sum += q.squaredNorm();
        if (model == InertiaModel::ParticlesCell)
            sum += static_cast<double>(q0.size()) * spacing * spacing / 6.0;
        return particleMass * sum;
    }
    }
    return 0.0;
}

RigidVelocity projectRigid(std::span<const Vector> q, std::span<const Vector> u,
                           double particleMass, double inertia, OmegaForm form,
                           std::span<const Vector> uStart, double omegaStart) {
    FVP_CHECK(q.size() == u.size() && !q.empty() && inertia > 0.0,
              InternalError(fmt::format("projectRigid with {} lever arms, {} velocities, I = {}",
                                        q.size(), u.size(), inertia)));
    RigidVelocity r;
    for (const Vector& ui : u)
        r.velocity += ui;
    r.velocity /= static_cast<double>(u.size());
    double angular = 0.0;
    if (form == OmegaForm::Direct) {
        for (std::size_t i = 0; i < q.size(); ++i)
            angular += cross(q[i], u[i]);
        r.omega = particleMass * angular / inertia;
    } else {
        FVP_CHECK(uStart.size() == u.size(),
                  InternalError("projectRigid (incremental) without the start velocities"));
        for (std::size_t i = 0; i < q.size(); ++i)
            angular += cross(q[i], u[i] - uStart[i]);
        r.omega = omegaStart + particleMass * angular / inertia;
    }
    return r;
}

} // namespace fvp::coupling
