// The catalogue of libfvp: every model this library registers is listed here.
#include "libfvp/registerFvpModels.hpp"

#include "libcore/selection/Registry.hpp"

namespace fvp {

void registerFvpModels() {
    static bool done = false;
    if (done)
        return;
    done = true;
    RegistrationScope scope("libfvp");
    // The FVP physics arrives with its own issue; nothing is registered yet.
}

} // namespace fvp
