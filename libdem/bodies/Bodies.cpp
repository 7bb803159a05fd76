#include "libdem/bodies/Bodies.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

namespace fvp::dem {

BodyFields BodyFields::add(ParticleSet& s) {
    const FieldFlags state{true, true};
    const FieldFlags derived{false, true};
    return BodyFields{
        s.add<Vector>(bodyField::position, "m", state, "disc centre", Vector::Zero()),
        s.add<Vector>(bodyField::velocity, "m/s", state, "velocity of the centre", Vector::Zero()),
        s.add<double>(bodyField::angle, "rad", state, "rotation angle, anticlockwise", 0.0),
        s.add<double>(bodyField::angularVelocity, "rad/s", state, "angular velocity, anticlockwise",
                      0.0),
        s.add<double>(bodyField::diameter, "m", state, "disc diameter", 0.0),
        s.add<std::int64_t>(bodyField::bodyId, "-", state, "body label", 0),
        s.add<std::int32_t>(bodyField::material, "-", state, "index into bodies.density", 0),
        s.add<double>(bodyField::mass, "kg/m", derived, "mass per unit length", 0.0),
        s.add<double>(bodyField::inertia, "kg m", derived,
                      "moment of inertia per unit length about the centre", 0.0),
        s.add<Vector>(bodyField::force, "N/m", derived, "contact force (last DEM sub-step)",
                      Vector::Zero()),
        s.add<double>(bodyField::torque, "N", derived, "contact torque (last DEM sub-step)", 0.0),
    };
}

// ---------------------------------------------------------------------------------------------

ParameterSchema BodyMassModel::schema() {
    ParameterSchema s("bodies: material and mass convention");
    s.realList("density")
        .unit("kg/m^3")
        .defaultValue(ParamValue(std::vector<double>{2700.0}))
        .positive()
        .doc("density of each material (default: aluminium [Z09]); the body field 'material' "
             "indexes this list");
    s.word("massModel")
        .options({"disc", "particles"})
        .defaultValue("disc")
        .doc("mass per unit length: disc rho pi D^2/4, or particles rho N dl^2 (METHOD §10.5)");
    s.word("inertiaModel")
        .options({"disc", "particles"})
        .defaultValue("disc")
        .doc("inertia per unit length: disc m D^2/8, or particles rho dl^2 sum |q|^2 (eq. 35)");
    s.real("particleSpacing")
        .unit("m")
        .positive()
        .doc("lattice spacing dl of the 'particles' conventions (required with them)");
    return s;
}

BodyMassModel::BodyMassModel(const ParameterValues& p)
    : density_(p.reals("density")), particleMass_(p.word("massModel") == "particles"),
      particleInertia_(p.word("inertiaModel") == "particles"), spacing_(0.0) {
    if (density_.empty())
        throw p.error("density", "at least one material density is needed",
                      "write e.g. 'density: [2700]' (aluminium, kg/m^3)");
    if (particleMass_ || particleInertia_) {
        if (!p.has("particleSpacing"))
            throw p.error("particleSpacing",
                          "massModel or inertiaModel 'particles' needs the lattice spacing",
                          "add 'particleSpacing: 1.0e-3' (m), the FVP particle spacing dl");
        spacing_ = p.real("particleSpacing");
    }
}

LatticeDisc latticeDisc(double diameter, double spacing) {
    // Radius in lattice units; snap to an integer when it is one up to rounding, so that nodes
    // exactly on the circle are reliably excluded (strict inequality, METHOD §13.2).
    double r = 0.5 * diameter / spacing;
    if (std::abs(r - std::round(r)) < 1e-9 * std::max(1.0, r))
        r = std::round(r);
    const double r2 = r * r;
    const long n = static_cast<long>(std::ceil(r));
    LatticeDisc out;
    for (long i = -n; i <= n; ++i)
        for (long j = -n; j <= n; ++j) {
            const double q2 = static_cast<double>(i * i + j * j);
            if (q2 < r2) {
                ++out.count;
                out.sumRadiusSquared += q2;
            }
        }
    return out;
}

double BodyMassModel::mass(double d, double rho) const {
    if (particleMass_)
        return rho * static_cast<double>(latticeDisc(d, spacing_).count) * spacing_ * spacing_;
    return rho * std::numbers::pi * d * d / 4.0;
}

double BodyMassModel::inertia(double d, double rho) const {
    if (particleInertia_)
        return rho * spacing_ * spacing_ * latticeDisc(d, spacing_).sumRadiusSquared * spacing_ *
               spacing_;
    return mass(d, rho) * d * d / 8.0;
}

std::string BodyMassModel::describe() const {
    return fmt::format("mass {}, inertia {}{}", particleMass_ ? "rho N dl^2" : "rho pi D^2/4",
                       particleInertia_ ? "rho dl^2 sum|q|^2" : "m D^2/8",
                       (particleMass_ || particleInertia_) ? fmt::format(" (dl = {:g} m)", spacing_)
                                                           : std::string());
}

// ---------------------------------------------------------------------------------------------

namespace {

template <class T>
void copyField(const ParticleSet& from, const std::string& name, std::vector<T>& to) {
    const auto& src = from.get<T>(name);
    to.assign(src.begin(), src.end());
}

template <class T>
void copyIntField(const ParticleSet& from, const std::string& name, std::vector<T>& to,
                  const StateReader& state) {
    const auto& f = from.field(name);
    if (f.info.type == FieldType::Int64) {
        const auto& src = from.get<std::int64_t>(name);
        to.resize(src.size());
        for (std::size_t i = 0; i < src.size(); ++i)
            to[i] = static_cast<T>(src[i]);
    } else if (f.info.type == FieldType::Int32) {
        const auto& src = from.get<std::int32_t>(name);
        to.resize(src.size());
        for (std::size_t i = 0; i < src.size(); ++i)
            to[i] = static_cast<T>(src[i]);
    } else {
        throw IoError(fmt::format("body field '{}' is stored as {}, expected an integer field",
                                  name, toString(f.info.type)),
                      state.file().string(),
                      "write it as int64 (or int32), see libdem/solver/DemSolver.hpp");
    }
}

} // namespace

ParticleSet readBodies(const StateReader& state) {
    ParticleSet stored;
    if (!state.has(std::string(bodiesPrefix) + "@count"))
        throw IoError(fmt::format("the state file holds no body set '{}'", bodiesPrefix),
                      state.file().string(),
                      "write the initial bodies with StateWriter::putParticles(\"bodies\", ...) "
                      "(particleGen does); the layout is in libdem/solver/DemSolver.hpp");
    state.getParticles(bodiesPrefix, stored);

    auto require = [&](const char* name, FieldType type) {
        if (!stored.has(name))
            throw IoError(fmt::format("body field '{}' is missing from the state file", name),
                          state.file().string(),
                          "write position (vector, m) and diameter (real, m) for every body");
        if (stored.field(name).info.type != type)
            throw IoError(fmt::format("body field '{}' is stored as {}, expected {}", name,
                                      toString(stored.field(name).info.type), toString(type)),
                          state.file().string(), "see the layout in libdem/solver/DemSolver.hpp");
    };
    require(bodyField::position, FieldType::Vec);
    require(bodyField::diameter, FieldType::Real);
    for (const char* name : {bodyField::velocity})
        if (stored.has(name))
            require(name, FieldType::Vec);
    for (const char* name : {bodyField::angle, bodyField::angularVelocity})
        if (stored.has(name))
            require(name, FieldType::Real);

    ParticleSet bodies;
    BodyFields f = BodyFields::add(bodies);
    bodies.resize(stored.size());
    copyField(stored, bodyField::position, f.position);
    copyField(stored, bodyField::diameter, f.diameter);
    if (stored.has(bodyField::velocity))
        copyField(stored, bodyField::velocity, f.velocity);
    if (stored.has(bodyField::angle))
        copyField(stored, bodyField::angle, f.angle);
    if (stored.has(bodyField::angularVelocity))
        copyField(stored, bodyField::angularVelocity, f.angularVelocity);
    if (stored.has(bodyField::bodyId))
        copyIntField(stored, bodyField::bodyId, f.bodyId, state);
    else
        for (std::size_t i = 0; i < f.bodyId.size(); ++i)
            f.bodyId[i] = static_cast<std::int64_t>(i);
    if (stored.has(bodyField::material))
        copyIntField(stored, bodyField::material, f.material, state);

    // Extra stored fields (e.g. a layer index written by pre-processing) travel along.
    for (const auto& field : stored.fields()) {
        if (bodies.has(field->info.name))
            continue;
        std::visit(
            [&](const auto& data) {
                using T = typename std::decay_t<decltype(data)>::value_type;
                T initial{};
                if constexpr (std::is_same_v<T, Vector>)
                    initial = Vector::Zero();
                auto& dst = bodies.add<T>(field->info.name, field->info.unit, field->info.flags,
                                          field->info.doc, initial);
                dst.assign(data.begin(), data.end());
            },
            field->data);
    }
    return bodies;
}

} // namespace fvp::dem
