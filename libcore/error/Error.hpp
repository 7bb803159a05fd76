// Typed exceptions. Library code throws; only main() turns an exception into a message and an
// exit code (see driver/Main.hpp).
//
// Every error is one paragraph: what is wrong, where (file:line:column and key path, or the
// particle/body, step and time), and how to fix it.
#pragma once

#include <stdexcept>
#include <string>

namespace fvp {

/// Base of all OpenFVP errors.
class Error : public std::runtime_error {
public:
    Error(std::string what, std::string where = {}, std::string hint = {});

    const std::string& message() const { return message_; }
    const std::string& where() const { return where_; }
    const std::string& hint() const { return hint_; }

    /// "what" + "where" + "how to fix" (+ the note, if any) as printed by the mains.
    std::string paragraph() const;

    /// A consequence the reader should know, printed after the fix (e.g. where the driver saved
    /// the last good state of a run that failed).
    const std::string& note() const { return note_; }
    void setNote(std::string note) { note_ = std::move(note); }

    /// Short category printed first ("Input error", "Numerical error", ...).
    virtual const char* category() const { return "Error"; }

    /// Process exit code used by mains for this kind of error.
    virtual int exitCode() const { return 1; }

private:
    std::string message_;
    std::string where_;
    std::string hint_;
    std::string note_;
};

/// Source location inside a dictionary file.
struct InputLocation {
    std::string file;    ///< path of the dictionary file as given to the reader
    std::string keyPath; ///< dotted key path, e.g. "contact.normal.hertz.youngsModulus"
    int line = -1;       ///< 1-based, -1 when unknown
    int column = -1;     ///< 1-based, -1 when unknown

    std::string str() const;
};

/// Something the user wrote (or did not write) is wrong.
class InputError : public Error {
public:
    InputError(std::string what, InputLocation location, std::string hint = {});
    const InputLocation& location() const { return location_; }
    const char* category() const override { return "Input error"; }
    int exitCode() const override { return 2; }

private:
    InputLocation location_;
};

/// The numerics failed: NaN, divergence, a particle leaving the domain, a solver that did not
/// converge.
class NumericalError : public Error {
public:
    NumericalError(std::string what, std::string entity, long step, double time,
                   std::string hint = {});
    const char* category() const override { return "Numerical error"; }
    int exitCode() const override { return 3; }

    const std::string& entity() const { return entity_; } ///< the particle, body or solver
    long step() const { return step_; }
    double time() const { return time_; } ///< s

private:
    std::string entity_;
    long step_;
    double time_;
};

/// A file could not be read or written, or is corrupt.
class IoError : public Error {
public:
    using Error::Error;
    const char* category() const override { return "I/O error"; }
    int exitCode() const override { return 4; }
};

/// A broken invariant inside OpenFVP (a bug, not a user error).
class InternalError : public Error {
public:
    using Error::Error;
    const char* category() const override { return "Internal error"; }
    int exitCode() const override { return 70; }
};

} // namespace fvp

/// Always-on check for conditions a user can cause. `...` constructs the exception to throw.
#define FVP_CHECK(cond, ...)                                                                       \
    do {                                                                                           \
        if (!(cond)) [[unlikely]]                                                                  \
            throw __VA_ARGS__;                                                                     \
    } while (false)

/// Debug-only invariant check (a bug if it fires).
#ifndef NDEBUG
#define FVP_ASSERT(cond)                                                                           \
    do {                                                                                           \
        if (!(cond)) [[unlikely]]                                                                  \
            throw ::fvp::InternalError(std::string("assertion failed: ") + #cond,                  \
                                       std::string(__FILE__) + ":" + std::to_string(__LINE__),     \
                                       "please report this as a bug");                             \
    } while (false)
#else
#define FVP_ASSERT(cond)                                                                           \
    do {                                                                                           \
    } while (false)
#endif
