#include "libdem/preprocessing/CylinderLayers.hpp"

#include <cmath>
#include <numbers>

namespace fvp::dem {

ParameterSchema CylinderLayers::schema() {
    ParameterSchema s("cylinderLayers");
    s.integer("layers").required().min(1).doc("number of rows");
    s.integer("firstRow")
        .defaultValue(6)
        .min(1)
        .doc("discs in the bottom row (rows alternate n, n-1)");
    s.real("diameter").unit("m").defaultValue(0.01).positive().doc("disc diameter D");
    s.integer("material")
        .defaultValue(0)
        .nonNegative()
        .doc("material index (bodies.density in constant/demProperties.yaml)");
    s.vector("origin")
        .unit("m")
        .defaultValue(Vector(0.0, 0.0))
        .doc("corner of the wall and the floor the stack leans on");
    s.real("clearance")
        .unit("m")
        .defaultValue(0.0)
        .nonNegative()
        .doc("gap between neighbouring discs and to the walls");
    return s;
}

CylinderLayers::CylinderLayers(const ModelChoice& choice, const SceneGenerator::Context&)
    : SceneGenerator(choice), layers_(choice.coeffs->integer("layers")),
      firstRow_(choice.coeffs->integer("firstRow")), diameter_(choice.coeffs->real("diameter")),
      material_(static_cast<std::int32_t>(choice.coeffs->integer("material"))),
      clearance_(choice.coeffs->real("clearance")), origin_(choice.coeffs->vector("origin")) {
    if (firstRow_ < 2 && layers_ > 1)
        throw error("firstRow", "a stack of several layers needs at least 2 discs in the first row",
                    "set firstRow >= 2 or layers: 1");
}

void CylinderLayers::generate(Scene& scene) const {
    const double pitch = diameter_ + clearance_;
    const double rowPitch = pitch * std::sin(std::numbers::pi / 3.0);
    for (long k = 0; k < layers_; ++k) {
        const long odd = k % 2;
        const long n = firstRow_ - odd;
        const double y =
            origin_.y() + clearance_ + 0.5 * diameter_ + static_cast<double>(k) * rowPitch;
        for (long i = 0; i < n; ++i) {
            BodySpec b;
            b.position =
                Vector(origin_.x() + clearance_ + 0.5 * diameter_ +
                           0.5 * pitch * static_cast<double>(odd) + pitch * static_cast<double>(i),
                       y);
            b.diameter = diameter_;
            b.material = material_;
            b.source = name();
            scene.bodies.push_back(b);
        }
    }
}

} // namespace fvp::dem
