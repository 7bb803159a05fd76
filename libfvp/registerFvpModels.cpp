// The catalogue of libfvp: every model this library registers is listed here.
#include "libfvp/registerFvpModels.hpp"

#include "libcore/selection/Registry.hpp"
#include "libfvp/kernel/FvpAsin.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/kernel/Mps.hpp"

namespace fvp {

void registerFvpModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libfvp");

    // Kernels (family fvpKernel, METHOD §2, §11.1). A 3D build adds fvpSolidAngle here.
    auto& kernelFactory = KernelFactory::instance();
    kernelFactory.add<kernels::FvpAsin>("fvpAsin");
    kernelFactory.add<kernels::Mps>("mps");
}

} // namespace fvp
