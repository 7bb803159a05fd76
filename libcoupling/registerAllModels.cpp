// The catalogue of libcoupling, and the one call that registers every built-in model.
#include "libcoupling/registerAllModels.hpp"

#include "libcore/registerCoreModels.hpp"
#include "libcore/selection/Registry.hpp"
#include "libdem/registerDemModels.hpp"
#include "libfvp/registerFvpModels.hpp"

namespace fvp {

void registerCouplingModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libcoupling");
    // The PMS coupling arrives with its own issue; nothing is registered yet.
}

void registerAllModels() {
    registerCoreModels();
    registerFvpModels();
    registerDemModels();
    registerCouplingModels();
}

} // namespace fvp
