// checkCase: validate a case without running it. The same start-up as a run (driver/Driver.hpp)
// — controlDict, plugins, the solver module and the dictionaries it reads, the start time's
// state, the function objects — but every stage goes on after an error, dictionaries report all
// their faulty entries (InputErrorCollector, config/Parameters.hpp), and the solver module adds
// the geometric and consistency checks a run would meet only later, or never
// (SolverModule::checkSetup: overlapping particles or bodies, particles outside the domain,
// bodies in walls, inconsistent time steps). Nothing is written into the case.
#pragma once

#include "libcore/error/Error.hpp"

#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

/// The problems found in a case, in the order found.
class CaseProblems {
public:
    struct Problem {
        std::string category; ///< "Input error", ...
        std::string message;
        std::string where;
        std::string hint;
        std::optional<InputLocation> location; ///< input errors
    };

    /// Record a problem. An input error located at (or inside) an entry that already has one
    /// is a consequence of that one and is dropped.
    void add(const Error& e);
    /// One of a series of similar problems (e.g. "overlapping particles"): the first
    /// `maxListed` are kept, the others only counted.
    void addToSeries(const std::string& series, const Error& e);

    const std::vector<Problem>& problems() const { return problems_; }
    /// Problems of a series beyond the ones listed, by series.
    const std::map<std::string, std::size_t>& unlisted() const { return unlisted_; }
    std::size_t count() const;
    bool empty() const { return count() == 0; }

    static constexpr std::size_t maxListed = 10;

private:
    std::vector<Problem> problems_;
    std::map<std::string, std::size_t> listed_, unlisted_;
};

/// Check the case in `caseDir`; `log` gets what was checked, the problems go in the result.
CaseProblems checkCase(const std::filesystem::path& caseDir, std::ostream& log);

} // namespace fvp
