#include "libcore/selection/CaseDictionaries.hpp"

#include "libcore/selection/Registry.hpp"

#include <algorithm>

namespace fvp {

CaseDictionaries& CaseDictionaries::instance() {
    static CaseDictionaries catalogue;
    return catalogue;
}

void CaseDictionaries::add(const std::string& file, const std::string& description,
                           std::function<ParameterSchema()> schema) {
    for (const auto& e : entries_)
        if (e.file == file)
            return;
    entries_.push_back({file, description, RegistrationScope::current(), std::move(schema)});
}

std::vector<CaseDictionaryInfo> CaseDictionaries::all() const {
    std::vector<CaseDictionaryInfo> sorted = entries_;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.file < b.file; });
    return sorted;
}

} // namespace fvp
