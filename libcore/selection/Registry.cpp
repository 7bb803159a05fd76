#include "libcore/selection/Registry.hpp"

#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

namespace fvp {

namespace {
std::string& currentOrigin() {
    static std::string origin = "libcore";
    return origin;
}
} // namespace

FamilyRegistry::FamilyRegistry() {
    // The parameter layer validates `type:` entries against this registry.
    setModelSchemaLookup(ModelSchemaLookup{[this](const std::string& name) {
                                               std::vector<std::string> names;
                                               if (hasFamily(name))
                                                   for (const auto& m : family(name).list())
                                                       names.push_back(m.name);
                                               return names;
                                           },
                                           [this](const std::string& fam, const std::string& type) {
                                               for (const auto& m : family(fam).list())
                                                   if (m.name == type)
                                                       return m.schema;
                                               throw InternalError(fmt::format(
                                                   "no schema for {} model '{}'", fam, type));
                                           }});
}

FamilyRegistry& FamilyRegistry::instance() {
    static FamilyRegistry registry;
    return registry;
}

std::vector<std::string> FamilyRegistry::familyNames() const {
    std::vector<std::string> names;
    for (const auto& [k, v] : families_)
        names.push_back(k);
    return names;
}

const FamilyRegistry::Family& FamilyRegistry::family(const std::string& name) const {
    auto it = families_.find(name);
    if (it == families_.end())
        throw Error(
            fmt::format("unknown model family '{}'.{}", name, didYouMean(name, familyNames())), {},
            fmt::format("families: {}", join(familyNames())));
    return it->second;
}

RegistrationScope::RegistrationScope(std::string origin) : previous_(currentOrigin()) {
    currentOrigin() = std::move(origin);
}

RegistrationScope::~RegistrationScope() {
    currentOrigin() = previous_;
}

const std::string& RegistrationScope::current() {
    return currentOrigin();
}

} // namespace fvp
