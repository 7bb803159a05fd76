// Named wall-clock timers for the profile printed at the end of every run.
//
// A name is looked up as a std::string_view (a string literal, a std::string): finding an
// existing timer allocates nothing, so timedScope(timers, "assembly") may sit inside the time
// step (docs/performance.md, "Allocations in the step"). Only the first use of a name stores it.
#pragma once

#include <chrono>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fvp {

class Timers {
public:
    using Clock = std::chrono::steady_clock;

    /// Accumulates the time between construction and destruction under `name`.
    class Scope {
    public:
        Scope(Timers& timers, std::size_t slot)
            : timers_(timers), slot_(slot), start_(Clock::now()) {}
        ~Scope() { timers_.add(slot_, Clock::now() - start_); }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        Timers& timers_;
        std::size_t slot_;
        Clock::time_point start_;
    };

    /// Index of a named timer (created on first use; order of first use is the print order).
    std::size_t slot(std::string_view name);
    Scope scope(std::string_view name) { return Scope(*this, slot(name)); }
    Scope scope(std::size_t slot) { return Scope(*this, slot); }

    void add(std::size_t slot, Clock::duration d);
    double seconds(std::string_view name) const;
    double calls(std::string_view name) const;
    const std::vector<std::string>& names() const { return names_; }

    /// Table: name, seconds, % of `totalSeconds`, calls; plus "other" for the remainder.
    void report(std::ostream& os, double totalSeconds) const;

private:
    std::vector<std::string> names_;
    std::vector<double> seconds_;
    std::vector<long> calls_;
};

/// A scope on `timers` under `name`, or none when there are no timers (libraries that may run
/// without the driver): `auto scope = timedScope(timers_, "assembly");`
inline std::optional<Timers::Scope> timedScope(Timers* timers, const char* name) {
    if (!timers)
        return std::nullopt;
    return std::optional<Timers::Scope>(std::in_place, *timers, timers->slot(name));
}

} // namespace fvp
