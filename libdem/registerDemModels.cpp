// The catalogue of libdem: every model this library registers is listed here.
#include "libdem/registerDemModels.hpp"

#include "libcore/selection/Registry.hpp"

namespace fvp {

void registerDemModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libdem");
    // The DEM physics arrives with its own issue; nothing is registered yet.
}

} // namespace fvp
