// Particle types of the FVP fluid and which sums each type enters: the one place that says so.
//
// Description (METHOD §0, [lit: Koshizuka & Oka 1996; MPS-Basic; PolyMPS])
// clang-format off
//
//   | type     | moves                       | n_i | PPE unknown | grad p, div u, PPE | viscous (noslip / freeslip) |
//   |----------|-----------------------------|-----|-------------|--------------------|-----------------------------|
//   | fluid    | momentum equation           | yes | yes*        | yes                | yes / yes                   |
//   | solid    | as fluid, then rigid (PMS)  | yes | yes*        | yes                | yes / yes                   |
//   | wall     | prescribed                  | yes | yes*        | yes                | yes / no                    |
//   | dummy    | prescribed                  | yes | no          | no                 | yes / no                    |
//   | plate    | prescribed (v = (0, 2 m/s)) | yes | yes*        | yes                | yes / no                    |
//   | inactive | -                           | no  | no          | no                 | no / no                     |
//
// clang-format on
//   * unless flagged free surface (Dirichlet p = 0, METHOD §4.1). freeslip (METHOD §3.5,
//   wall_slip) drops the boundary types wall, dummy and plate from the viscous sum.
//
//   Operators apply the rule to both particles of a pair: a pair (i, j) contributes to a sum
//   only when both types enter it, so every pair coefficient stays symmetric, and a particle
//   whose type does not enter a sum gets 0 from that operator. Type codes that are not a
//   ParticleType enter no sum.
//
//   The type is stored in the Int32 particle field `type` (fvp::field::type) as the enumerator
//   value below; the values are part of the state-file format and never change.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fvp {

enum class ParticleType : std::int32_t {
    Fluid = 0,
    Solid = 1,
    Wall = 2,
    Dummy = 3,
    Plate = 4,
    Inactive = 5,
};

inline constexpr int numParticleTypes = 6;

/// The particle sums of the FVP operators whose membership depends on the particle type.
enum class Sum : std::uint8_t {
    NumberDensity,   ///< n_i and Dn_i/Dt (METHOD §2.2): every active type, dummy included
    Pressure,        ///< grad p, div u and the PPE (METHOD §3.1-3.4, §4.1): dummy excluded
    ViscousNoSlip,   ///< viscous term, wall_slip = noslip (METHOD §3.5)
    ViscousFreeSlip, ///< viscous term, wall_slip = freeslip: wall, dummy and plate dropped
};

/// One row of the table above.
struct ParticleTypeTraits {
    const char* name;      ///< word used in dictionaries and output
    bool numberDensity;    ///< Sum::NumberDensity
    bool pressure;         ///< Sum::Pressure
    bool viscousNoSlip;    ///< Sum::ViscousNoSlip
    bool viscousFreeSlip;  ///< Sum::ViscousFreeSlip
    bool ppeUnknown;       ///< an unknown of the PPE unless flagged free surface
    bool prescribedMotion; ///< velocity prescribed (Dirichlet data in the viscous solve)
};

// clang-format off
inline constexpr std::array<ParticleTypeTraits, numParticleTypes> particleTypeTable{{
    //  name        n_i    press  visc   free   unknown prescribed
    {"fluid",      true,  true,  true,  true,  true,   false},
    {"solid",      true,  true,  true,  true,  true,   false},
    {"wall",       true,  true,  true,  false, true,   true},
    {"dummy",      true,  false, true,  false, false,  true},
    {"plate",      true,  true,  true,  false, true,   true},
    {"inactive",   false, false, false, false, false,  false},
}};
// clang-format on

/// Traits of a valid type.
constexpr const ParticleTypeTraits& traits(ParticleType t) {
    return particleTypeTable[static_cast<std::size_t>(t)];
}

/// Bit c set when type code c enters the sum `s` (built from the table, for the loops).
constexpr std::uint32_t sumMask(Sum s) {
    std::uint32_t mask = 0;
    for (std::size_t c = 0; c < particleTypeTable.size(); ++c) {
        const ParticleTypeTraits& t = particleTypeTable[c];
        const bool in = s == Sum::NumberDensity   ? t.numberDensity
                        : s == Sum::Pressure      ? t.pressure
                        : s == Sum::ViscousNoSlip ? t.viscousNoSlip
                                                  : t.viscousFreeSlip;
        mask |= in ? (1u << c) : 0u;
    }
    return mask;
}

/// True when type code `code` is in `mask` (unknown codes are in no mask).
constexpr bool inMask(std::uint32_t mask, std::int32_t code) {
    return static_cast<std::uint32_t>(code) < static_cast<std::uint32_t>(numParticleTypes) &&
           ((mask >> static_cast<std::uint32_t>(code)) & 1u) != 0;
}

/// True when a particle of type code `code` enters the sum `s` (unknown codes enter none).
constexpr bool enters(Sum s, std::int32_t code) {
    return inMask(sumMask(s), code);
}

constexpr bool enters(Sum s, ParticleType t) {
    return enters(s, static_cast<std::int32_t>(t));
}

/// The dictionary word of a type ("fluid", "dummy", ...).
const char* toString(ParticleType t);

/// The type named `word`; throws fvp::Error listing the valid words otherwise.
ParticleType parseParticleType(const std::string& word);

/// All type words, in enumerator order.
std::vector<std::string> particleTypeNames();

} // namespace fvp
