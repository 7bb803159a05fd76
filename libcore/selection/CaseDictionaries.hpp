// The case dictionaries that a library reads besides its models' own blocks (for example the
// fluid's system/fvpSchemes.yaml and system/fvpSolution.yaml), each with the schema it is read
// with, so that fvpInfo and the generated reference (docs/reference.md) list every dictionary
// from the same declarations the solvers use.
//
// Usage (in a library's registration function):
//   CaseDictionaries::instance().add("system/fvpSchemes.yaml", "the discretisation",
//                                    &FvpSettings::schemesSchema);
#pragma once

#include "libcore/config/Parameters.hpp"

#include <functional>
#include <string>
#include <vector>

namespace fvp {

struct CaseDictionaryInfo {
    std::string file;        ///< path relative to the case, e.g. system/fvpSchemes.yaml
    std::string description; ///< one line
    std::string origin;      ///< the library that registered it
    std::function<ParameterSchema()> schema;
};

class CaseDictionaries {
public:
    static CaseDictionaries& instance();

    /// Register a dictionary; registering the same file again is ignored (libraries may be
    /// registered more than once).
    void add(const std::string& file, const std::string& description,
             std::function<ParameterSchema()> schema);

    /// Every registered dictionary, sorted by file.
    std::vector<CaseDictionaryInfo> all() const;

private:
    CaseDictionaries() = default;
    std::vector<CaseDictionaryInfo> entries_;
};

} // namespace fvp
