// Factory<Base, Args...>: run-time selection of models by name. One template for every family.
//
// A family's base class provides
//     static std::string familyName();         // e.g. "demNormalContact"
//     static std::string familyDescription();  // one line for fvpInfo
// A model provides
//     static ParameterSchema schema();          // its declared parameters (config/Parameters.hpp)
//     static std::string description();         // one line for fvpInfo
//     Model(const ModelChoice& choice, Args... args);   // or any creator passed to add()
//
// Each library registers its models in one visible function (libdem/registerDemModels.cpp, ...):
//     Factory<NormalContact>::instance().add<HertzContact>("hertz");
#pragma once

#include "libcore/selection/Registry.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fvp {

template <class Base, class... Args> class Factory {
public:
    using Creator = std::function<std::unique_ptr<Base>(const ModelChoice&, Args...)>;

    struct Entry {
        Creator create;
        std::string description;
        std::shared_ptr<const ParameterSchema> schema;
        std::string origin;
    };

    static Factory& instance() {
        return FamilyRegistry::instance().factory<Factory>(Base::familyName(),
                                                           Base::familyDescription());
    }

    /// Register a creator. A name registered twice is an error naming both libraries.
    void add(const std::string& name, Creator create, std::string description,
             ParameterSchema schema) {
        const std::string& origin = RegistrationScope::current();
        if (auto it = entries_.find(name); it != entries_.end())
            throw Error(fmt::format("{} model '{}' is registered twice: by {} and by {}",
                                    Base::familyName(), name, it->second.origin, origin),
                        "model registration",
                        "rename the model in one of the libraries, or load only one of them");
        entries_.emplace(name,
                         Entry{std::move(create), std::move(description),
                               std::make_shared<const ParameterSchema>(std::move(schema)), origin});
    }

    /// Register Derived with its static schema() and description() and its
    /// (const ModelChoice&, Args...) constructor.
    template <class Derived> void add(const std::string& name) {
        add(
            name,
            [](const ModelChoice& choice, Args... args) -> std::unique_ptr<Base> {
                return std::make_unique<Derived>(choice, std::forward<Args>(args)...);
            },
            Derived::description(), Derived::schema());
    }

    bool has(const std::string& name) const { return entries_.count(name) > 0; }

    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& [k, v] : entries_)
            n.push_back(k);
        return n; // std::map keeps them sorted
    }

    const Entry& entry(const std::string& name) const {
        auto it = entries_.find(name);
        if (it == entries_.end())
            throw Error(fmt::format("unknown {} model '{}'.{}", Base::familyName(), name,
                                    didYouMean(name, names())),
                        {},
                        fmt::format("valid names: {}",
                                    names().empty() ? std::string("(none)") : join(names())));
        return it->second;
    }

    /// Build the model chosen in a dictionary (validated by ParameterSchema::read).
    std::unique_ptr<Base> create(const ModelChoice& choice, Args... args) const {
        auto it = entries_.find(choice.type);
        if (it == entries_.end())
            throw choice.dict.error(fmt::format("unknown {} model '{}'.{}", Base::familyName(),
                                                choice.type, didYouMean(choice.type, names())),
                                    fmt::format("valid names: {}", join(names())));
        return it->second.create(choice, std::forward<Args>(args)...);
    }

    std::vector<ModelInfo> infos() const {
        std::vector<ModelInfo> out;
        for (const auto& [k, v] : entries_)
            out.push_back(ModelInfo{k, v.description, v.origin, v.schema});
        return out;
    }

private:
    std::map<std::string, Entry> entries_;
};

} // namespace fvp
