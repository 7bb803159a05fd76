#include "libcore/motion/Translate.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace fvp::motion {

ParameterSchema Translate::schema() {
    ParameterSchema s("translate");
    s.vector("velocity").unit("m/s").required().doc("velocity of the wall while it moves");
    s.real("startTime").unit("s").defaultValue(0.0).doc("time the motion starts");
    s.real("endTime").unit("s").doc("time the motion stops (default: never)");
    return s;
}

Translate::Translate(const ModelChoice& choice)
    : velocity_(choice.coeffs->vector("velocity")), start_(choice.coeffs->real("startTime")),
      end_(choice.coeffs->has("endTime") ? choice.coeffs->real("endTime") : great) {
    if (!(end_ > start_))
        throw choice.coeffs->error(
            "endTime", fmt::format("endTime {} is not after startTime {}", end_, start_),
            "make endTime > startTime, or leave it out");
}

Vector Translate::displacement(double t) const {
    const double moved = std::clamp(t - start_, 0.0, end_ - start_);
    return moved * velocity_;
}

Vector Translate::velocity(double t) const {
    return (t >= start_ && t < end_) ? velocity_ : Vector(Vector::Zero());
}

double Translate::nextEvent(double t) const {
    if (t < start_)
        return start_;
    if (t < end_)
        return end_;
    return great;
}

std::string Translate::summary() const {
    return fmt::format("translate with ({:g}, {:g}) m/s from t = {:g} s{}", velocity_.x(),
                       velocity_.y(), start_,
                       end_ < great ? fmt::format(" to {:g} s", end_) : std::string());
}

} // namespace fvp::motion
