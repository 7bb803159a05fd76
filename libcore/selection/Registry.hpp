// The catalogue of model families (solver modules, function objects, contact laws, kernels,
// linear solvers, ...). Each family is one Factory<Base, Args...>; this registry owns them all,
// in libcore, so that every shared library and plugin sees the same tables.
#pragma once

#include "libcore/config/Parameters.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace fvp {

/// What fvpInfo shows for one registered model.
struct ModelInfo {
    std::string name;
    std::string description;
    std::string origin; ///< library that registered it (libcore, libfvp, a plugin path)
    std::shared_ptr<const ParameterSchema> schema;
};

class FamilyRegistry {
public:
    struct Family {
        std::string name;
        std::string description;
        std::function<std::vector<ModelInfo>()> list; ///< sorted by name
        std::shared_ptr<void> factory;                ///< the Factory<...> object
        const std::type_info* factoryType = nullptr;
    };

    static FamilyRegistry& instance();

    /// Get or create the factory object of a family.
    template <class F> F& factory(const std::string& family, const std::string& description);

    std::vector<std::string> familyNames() const; ///< sorted
    bool hasFamily(const std::string& name) const { return families_.count(name) > 0; }
    /// Unknown family: InputError-free fvp::Error with the sorted list of families.
    const Family& family(const std::string& name) const;

private:
    FamilyRegistry();
    std::map<std::string, Family> families_;
};

/// The library whose models are being registered now ("libcore", "libdem", a plugin path); used
/// to name both sides of a duplicate registration.
class RegistrationScope {
public:
    explicit RegistrationScope(std::string origin);
    ~RegistrationScope();
    RegistrationScope(const RegistrationScope&) = delete;
    RegistrationScope& operator=(const RegistrationScope&) = delete;

    static const std::string& current();

private:
    std::string previous_;
};

// ---------------------------------------------------------------------------------------------

template <class F>
F& FamilyRegistry::factory(const std::string& familyName, const std::string& description) {
    auto it = families_.find(familyName);
    if (it == families_.end()) {
        auto f = std::make_shared<F>();
        Family fam;
        fam.name = familyName;
        fam.description = description;
        fam.factory = f;
        fam.factoryType = &typeid(F);
        F* raw = f.get();
        fam.list = [raw] { return raw->infos(); };
        it = families_.emplace(familyName, std::move(fam)).first;
    }
    if (*it->second.factoryType != typeid(F))
        throw InternalError("model family '" + familyName +
                            "' is registered twice with different base classes");
    return *static_cast<F*>(it->second.factory.get());
}

} // namespace fvp
