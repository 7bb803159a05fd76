// OpenFOAM-style time directories: <case>/<time>/ holding the state file and the fields of one
// written time. A time directory is written under a hidden name and renamed into place, so a
// directory that carries a time name is always complete.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fvp {

/// Name of the time directory of time t, exactly as OpenFOAM's Time::timeName with its default
/// "general" format: std::ostream, precision p, neither fixed nor scientific, classic locale.
/// 0 -> "0", 0.1 -> "0.1", 1e-05 -> "1e-05", 1234567 -> "1.23457e+06".
std::string timeName(double t, int precision = 6);

struct TimeDir {
    std::string name;           ///< directory name, e.g. "0.1"
    double value = 0;           ///< the name parsed as a number
    std::filesystem::path path; ///< caseDir / name
};

/// Time directories of a case, sorted by value (ties by name): sub-directories whose whole
/// name parses as a finite number (std::from_chars) and that contain `stateFileName`. Names
/// starting with '.' (directories being written or removed) are ignored. IoError when caseDir
/// cannot be listed.
std::vector<TimeDir> listTimeDirectories(const std::filesystem::path& caseDir,
                                         const std::string& stateFileName = "state.fvp");

/// The time directories a utility works on (fvpToVTK, fvpPostProcess), as OpenFOAM's time
/// selection: all of them (empty spec), the newest only (latest), a range "0.1:0.5" (inclusive;
/// an open end as in ":0.5" or "0.1:") or a list "0,0.2,1" (names or values). InputError at
/// "command line --time" for a spec that is not a time, a listed time without a directory, a
/// range that holds none. An empty `all` selects nothing (the caller says what is missing).
std::vector<TimeDir> selectTimeDirectories(const std::vector<TimeDir>& all, const std::string& spec,
                                           bool latest);

/// Write caseDir/name atomically. `fill` writes the content into the temporary directory
/// caseDir/.name.writing/ (a stale one is removed first); then every regular file in it, every
/// sub-directory and the directory itself are fsynced and it is renamed to caseDir/name. An
/// existing caseDir/name is exchanged atomically (renameat2 RENAME_EXCHANGE; where the file
/// system lacks it: renamed away to caseDir/.name.old, then the new one renamed in) and the old
/// content removed. If `fill` throws, the temporary directory is removed and caseDir/name is
/// untouched. `name` must be a plain file name that does not start with '.'.
void writeTimeDirectoryAtomically(
    const std::filesystem::path& caseDir, const std::string& name,
    const std::function<void(const std::filesystem::path& tmpDir)>& fill);

/// OpenFOAM's purgeWrite: keep the newest `keep` time directories (as listed by
/// listTimeDirectories) that are not in `protectNames`, remove the older ones. Directories in
/// protectNames (e.g. the start time) are never removed and do not count towards `keep`.
/// keep == 0 keeps everything (purgeWrite 0 = off). A directory is renamed to a hidden name
/// before it is deleted, so an interrupted purge never leaves a half-deleted time directory.
void purgeTimeDirectories(const std::filesystem::path& caseDir, std::size_t keep,
                          const std::vector<std::string>& protectNames = {},
                          const std::string& stateFileName = "state.fvp");

/// Remove the hidden leftovers of interrupted writes and purges in caseDir: directories named
/// ".<time>.writing", ".<time>.old" or ".<time>.purging" whose <time> parses as a number (a kill
/// at the wrong moment leaves them; they are never listed as times). A missing caseDir is not
/// an error.
void removeTimeDirectoryLeftovers(const std::filesystem::path& caseDir);

} // namespace fvp
