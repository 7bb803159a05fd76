// The initial FVP particle state written by particleGen, in the layout the FVP solver reads
// (the field list of libfvp/solver/FvpProvider.hpp).
//
// State-file entries (libcore/io/StateFile.hpp), written only when the scene has particles:
//   particles                  particle set (putParticles, prefix "particles"), fields in order
//       position   vector  m     cell centre on the lattice of spacing dl
//       velocity   vector  m/s   initial velocity (fluidBlock: its `velocity`, boundaries 0)
//       pressure   real    Pa    0
//       type       int32   -     ParticleType code (libfvp/particles/ParticleType.hpp)
//       group      int32   -     index into particles.groups for boundary particles, else -1
//       bodyId     int64   -     owning body of solid particles, -1 otherwise
//   particles.spacing          Real    m  the particle spacing dl (particleGenDict `spacing`)
//   particles.groups           String     names of the boundary groups, joined by '\n', in
//                                         index order (e.g. "tank.floor\ntank.left\n..."),
//                                         empty when there are none
//   particles.domain.min/max   Reals   m  particleGenDict's domain: fluid leaving it stops
//                                         the run, boundary particles leaving it are removed
//   particles.lattice          String     "square" or "triangular" (particleGenDict
//                                         `lattice`): the solver refuses a kernel whose n0 is
//                                         that of the other lattice
// Particles are stored in the order the generators made them.
#pragma once

#include "libcore/particles/ParticleSet.hpp"
#include "libcore/preprocessing/Scene.hpp"

namespace fvp {
class StateWriter;

namespace initialParticles {
inline constexpr const char* prefix = "particles";
inline constexpr const char* spacingKey = "particles.spacing";
inline constexpr const char* groupsKey = "particles.groups";
inline constexpr const char* domainMinKey = "particles.domain.min";
inline constexpr const char* domainMaxKey = "particles.domain.max";
inline constexpr const char* latticeKey = "particles.lattice";
} // namespace initialParticles

/// The particle set of the scene's particles with the fields listed above.
ParticleSet initialParticleSet(const Scene& scene);

/// Put the scene's particles, the spacing and the group names into the state (see above).
void writeInitialParticles(const Scene& scene, StateWriter& state);

} // namespace fvp
