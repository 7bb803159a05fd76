#include "libfvp/kernel/Mps.hpp"

namespace fvp::kernels {

ParameterSchema Mps::schema() {
    return commonSchema("MPS kernel r_e/r - 1");
}

std::string Mps::description() {
    return "standard MPS kernel of Koshizuka & Oka 1996, w = r_e/r - 1, saturated at r < R";
}

Mps::Mps(const ModelChoice& choice, double dl) : Kernel(choice, dl) {
    computeLatticeConstants();
}

double Mps::profile(double rbar) const {
    return cutoff() / rbar - 1.0;
}

double Mps::profileDerivative(double rbar) const {
    return -cutoff() / (rbar * rbar);
}

} // namespace fvp::kernels
