#include "libcore/motion/RemoveAt.hpp"

#include <fmt/format.h>

namespace fvp::motion {

ParameterSchema RemoveAt::schema() {
    ParameterSchema s("removeAt");
    s.real("time").unit("s").defaultValue(0.0).doc("time at which the wall is removed");
    return s;
}

RemoveAt::RemoveAt(const ModelChoice& choice) : time_(choice.coeffs->real("time")) {}

std::string RemoveAt::summary() const {
    return fmt::format("removeAt t = {:g} s", time_);
}

} // namespace fvp::motion
