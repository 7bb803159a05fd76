#include "libfvp/kernel/FvpAsin.hpp"

#include <algorithm>
#include <cmath>

namespace fvp::kernels {

ParameterSchema FvpAsin::schema() {
    return commonSchema("FVP kernel asin(R/r) - asin(R/r_e)");
}

std::string FvpAsin::description() {
    return "FVP kernel of Zhang et al. 2009 eq. 11, w = asin(R/r) - asin(R/r_e), saturated "
           "at r < R";
}

FvpAsin::FvpAsin(const ModelChoice& choice, double dl)
    : Kernel(choice, dl), asinAtCutoff_(std::asin(radius() / cutoff())) {
    computeLatticeConstants();
}

double FvpAsin::profile(double rbar) const {
    // rbar >= R, so the argument is <= 1; the min() only absorbs rounding in R / R.
    return std::asin(std::min(1.0, radius() / rbar)) - asinAtCutoff_;
}

double FvpAsin::profileDerivative(double rbar) const {
    const double q = radius() / rbar;
    return -radius() / (rbar * rbar * std::sqrt(1.0 - q * q));
}

} // namespace fvp::kernels
