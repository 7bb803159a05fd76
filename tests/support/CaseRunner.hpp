// Test support: throw-away case directories and running OpenFVP applications as processes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fvp::test {

/// A fresh directory under the system temp dir, removed when the object dies (unless
/// OPENFVP_KEEP_TEST_CASES is set).
class TempCase {
public:
    explicit TempCase(const std::string& name);
    ~TempCase();
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    /// Write a file relative to the case (parent directories created).
    void write(const std::string& relative, const std::string& text) const;
    std::string read(const std::string& relative) const;
    /// Copy a whole directory tree into the case.
    void copyFrom(const std::filesystem::path& source) const;

private:
    std::filesystem::path dir_;
};

struct ProcessResult {
    int exitCode = -1;  ///< exit status, or 128 + signal when killed
    std::string output; ///< stdout and stderr interleaved
};

/// Run `program args...` in `workDir`, wait, capture output.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::filesystem::path& workDir, double timeoutSeconds = 300);

/// Start a process without waiting; returns its pid. Output goes to `logFile`.
int startProcess(const std::string& program, const std::vector<std::string>& args,
                 const std::filesystem::path& workDir, const std::filesystem::path& logFile);
/// Wait for a started process; returns exit code or 128 + signal.
int waitProcess(int pid);

/// Path of a built application (bin directory from the build).
std::string application(const std::string& name);

/// Bytes of a file.
std::string fileBytes(const std::filesystem::path& file);

} // namespace fvp::test
