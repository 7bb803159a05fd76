#include "libfvp/particles/ParticleType.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

namespace fvp {

const char* toString(ParticleType t) {
    return traits(t).name;
}

std::vector<std::string> particleTypeNames() {
    std::vector<std::string> names;
    for (const auto& t : particleTypeTable)
        names.emplace_back(t.name);
    return names;
}

ParticleType parseParticleType(const std::string& word) {
    for (int c = 0; c < numParticleTypes; ++c)
        if (word == particleTypeTable[static_cast<std::size_t>(c)].name)
            return static_cast<ParticleType>(c);
    throw Error(
        fmt::format("unknown particle type '{}'.{}", word, didYouMean(word, particleTypeNames())),
        {}, fmt::format("valid types: {}", join(particleTypeNames())));
}

} // namespace fvp
