// Function objects on saved time directories, as OpenFOAM's `postProcess -func`: the solver
// module of system/controlDict.yaml reads each selected time's state and the function objects
// execute once per time (whatever their write control), writing what the run would write at
// that time.
//
// Which objects run
//   every entry of `functions:` in system/controlDict.yaml (disabled ones and those that need
//   what the state files do not hold are skipped, each with its reason), or only `function`:
//   the entry of that name; else every entry of that type; else a new object of that type
//   named after it, with its default coefficients. `coefficients` (YAML map text) replaces the
//   coefficients of the chosen object(s). An object named this way that cannot run on saved
//   times (FunctionObject::savedTimesLimitation) is an InputError.
//
// Where the output goes (the rule that keeps a run's own output)
//   postProcessing/<name>/<firstTime>/, firstTime the name of the first selected time — the
//   directory a run started at that time writes. If it exists (e.g. the run's own output when
//   the first selected time is the run's start) nothing is written and the InputError lists it,
//   unless `overwrite`, which removes it first. Select a later first time with --time to keep
//   the run's output beside the post-processed one.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fvp {

struct PostProcessOptions {
    std::filesystem::path caseDir = ".";
    std::string application = "fvpPostProcess"; ///< banner and messages
    std::string timeSpec;                       ///< --time: "0.1:0.5" or "0,0.2" ("": all)
    bool latestTime = false;                    ///< --latestTime
    std::string function;                       ///< --func: entry name or type ("": all)
    std::string coefficients;                   ///< --coeffs: YAML map for `function`
    bool overwrite = false;                     ///< replace existing output directories
};

struct PostProcessResult {
    std::vector<std::string> executed;             ///< instance names of the objects that ran
    std::vector<std::string> skipped;              ///< "name (type): reason" of those left out
    std::vector<std::filesystem::path> outputDirs; ///< postProcessing/<name>/<firstTime>/
    std::size_t times = 0;                         ///< time directories processed
};

/// Run the function objects on the saved times of a case. Throws fvp::Error on bad input
/// (exit code 2: no time directories, unknown function, output exists, ...).
PostProcessResult postProcessCase(const PostProcessOptions& options, std::ostream& log);

} // namespace fvp
