// Shared pieces of the libFuzzer targets (docs/testing.md, "Fuzzing").
//
// The contract the targets check: malformed input ends in an fvp::Error that a main turns into
// a message and an exit code. Any other exception (a raw yaml-cpp or std exception), an
// InternalError (a broken invariant), a sanitizer report, a hang or a crash is a finding.
#pragma once

#include "libcore/error/Error.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <typeinfo>

namespace fvp::fuzz {

/// Print what escaped and abort, so that libFuzzer records the input as a crash.
[[noreturn]] inline void finding(const char* what, const std::string& detail) {
    std::fprintf(stderr, "\n== OpenFVP fuzz finding: %s\n%s\n", what, detail.c_str());
    std::abort();
}

/// Run `read`; an fvp::Error (other than InternalError) is the expected outcome for bad input.
template <class F> void expectCleanError(F&& read) {
    try {
        read();
    } catch (const InternalError& e) {
        finding("InternalError (a broken invariant) on bad input", e.paragraph());
    } catch (const Error& e) {
        // Formatting the message is part of reporting the error: it must not fail either.
        (void)e.paragraph();
    } catch (const std::exception& e) {
        finding("a non-OpenFVP exception escaped", std::string(typeid(e).name()) + ": " + e.what());
    } catch (...) {
        finding("an unknown exception escaped", "(not derived from std::exception)");
    }
}

/// A scratch directory of this process, removed at exit.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag) {
        std::string pattern =
            (std::filesystem::temp_directory_path() / ("openfvp-fuzz-" + tag + "-XXXXXX")).string();
        if (!::mkdtemp(pattern.data()))
            finding("cannot create a scratch directory", pattern);
        path_ = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

} // namespace fvp::fuzz
