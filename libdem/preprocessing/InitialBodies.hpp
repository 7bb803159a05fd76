// The initial body state written by particleGen, in the layout DemSolver reads.
#pragma once

#include "libcore/preprocessing/Scene.hpp"

namespace fvp {
class StateWriter;
}

namespace fvp::dem {

/// Put the bodies into the state (prefix "bodies"; see libdem's solver header for the fields).
void writeInitialBodies(const std::vector<BodySpec>& bodies, StateWriter& state);

} // namespace fvp::dem
