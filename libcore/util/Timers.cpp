#include "libcore/util/Timers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

namespace fvp {

std::size_t Timers::slot(std::string_view name) {
    auto it = std::find(names_.begin(), names_.end(), name);
    if (it != names_.end())
        return static_cast<std::size_t>(it - names_.begin());
    names_.emplace_back(name);
    seconds_.push_back(0.0);
    calls_.push_back(0);
    return names_.size() - 1;
}

void Timers::add(std::size_t slot, Clock::duration d) {
    seconds_[slot] += std::chrono::duration<double>(d).count();
    ++calls_[slot];
}

double Timers::seconds(std::string_view name) const {
    auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? 0.0 : seconds_[static_cast<std::size_t>(it - names_.begin())];
}

double Timers::calls(std::string_view name) const {
    auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end()
               ? 0.0
               : static_cast<double>(calls_[static_cast<std::size_t>(it - names_.begin())]);
}

void Timers::report(std::ostream& os, double totalSeconds) const {
    os << fmt::format("{:<24} {:>12} {:>8} {:>10}\n", "timer", "seconds", "%", "calls");
    double sum = 0;
    for (std::size_t i = 0; i < names_.size(); ++i) {
        sum += seconds_[i];
        os << fmt::format("{:<24} {:>12.4f} {:>7.1f}% {:>10}\n", names_[i], seconds_[i],
                          totalSeconds > 0 ? 100.0 * seconds_[i] / totalSeconds : 0.0, calls_[i]);
    }
    const double other = std::max(0.0, totalSeconds - sum);
    os << fmt::format("{:<24} {:>12.4f} {:>7.1f}%\n", "other", other,
                      totalSeconds > 0 ? 100.0 * other / totalSeconds : 0.0);
    os << fmt::format("{:<24} {:>12.4f}\n", "total", totalSeconds);
}

} // namespace fvp
