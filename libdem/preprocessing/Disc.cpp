#include "libdem/preprocessing/Disc.hpp"

namespace fvp::dem {

ParameterSchema Disc::schema() {
    ParameterSchema s("disc");
    s.vector("centre").unit("m").required().doc("centre of the disc");
    s.real("diameter").unit("m").required().positive().doc("diameter D");
    s.integer("material")
        .defaultValue(0)
        .nonNegative()
        .doc("material index (bodies.density in constant/demProperties.yaml)");
    s.vector("velocity").unit("m/s").defaultValue(Vector(0.0, 0.0)).doc("initial velocity");
    s.real("angle").unit("rad").defaultValue(0.0).doc("initial angle (anticlockwise)");
    s.real("angularVelocity").unit("rad/s").defaultValue(0.0).doc("initial angular velocity");
    return s;
}

Disc::Disc(const ModelChoice& choice, const SceneGenerator::Context&) : SceneGenerator(choice) {
    const ParameterValues& c = *choice.coeffs;
    body_.position = c.vector("centre");
    body_.diameter = c.real("diameter");
    body_.material = static_cast<std::int32_t>(c.integer("material"));
    body_.velocity = c.vector("velocity");
    body_.angle = c.real("angle");
    body_.angularVelocity = c.real("angularVelocity");
    body_.source = name();
}

void Disc::generate(Scene& scene) const {
    scene.bodies.push_back(body_);
}

} // namespace fvp::dem
