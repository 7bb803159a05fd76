// A case directory: system/, constant/, 0/ and the time directories.
#pragma once

#include "libcore/config/Dictionary.hpp"

#include <filesystem>
#include <string>

namespace fvp {

class Case {
public:
    /// `dir` must exist and contain system/controlDict.yaml (checked by the driver).
    explicit Case(std::filesystem::path dir);

    const std::filesystem::path& dir() const { return dir_; }
    std::string name() const { return dir_.filename().string(); }
    const IncludeRoots& roots() const { return roots_; }

    /// Path of a case file, e.g. "constant/demProperties.yaml".
    std::filesystem::path path(const std::string& relative) const { return dir_ / relative; }
    bool hasFile(const std::string& relative) const;

    /// Read a case dictionary; a missing file is an InputError that says what it should hold.
    Dictionary dictionary(const std::string& relative, const std::string& purpose = {}) const;

    /// postProcessing/<name>/<startTimeName>/
    std::filesystem::path postProcessingDir(const std::string& name,
                                            const std::string& startTimeName) const;

private:
    std::filesystem::path dir_;
    IncludeRoots roots_;
};

} // namespace fvp
