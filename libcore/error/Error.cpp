#include "libcore/error/Error.hpp"

#include <fmt/format.h>

namespace fvp {

namespace {
std::string joinWhat(const std::string& what, const std::string& where) {
    if (where.empty())
        return what;
    std::string s;
    s.reserve(where.size() + what.size() + 2);
    s.append(where).append(": ").append(what);
    return s;
}
} // namespace

Error::Error(std::string what, std::string where, std::string hint)
    : std::runtime_error(joinWhat(what, where)), message_(std::move(what)),
      where_(std::move(where)), hint_(std::move(hint)) {}

std::string Error::paragraph() const {
    std::string text = fmt::format("{}: {}", category(), message_);
    if (!where_.empty())
        text += fmt::format("\n  where: {}", where_);
    if (!hint_.empty())
        text += fmt::format("\n  fix:   {}", hint_);
    if (!note_.empty())
        text += fmt::format("\n  note:  {}", note_);
    return text;
}

std::string InputLocation::str() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        s += fmt::format(":{}", line);
        if (column > 0)
            s += fmt::format(":{}", column);
    }
    if (!keyPath.empty())
        s += fmt::format(" (key '{}')", keyPath);
    return s;
}

InputError::InputError(std::string what, InputLocation location, std::string hint)
    : Error(std::move(what), location.str(), std::move(hint)), location_(std::move(location)) {}

NumericalError::NumericalError(std::string what, std::string entity, long step, double time,
                               std::string hint)
    : Error(
          std::move(what),
          fmt::format("{}{}step {}, time {:.9g} s", entity, entity.empty() ? "" : ", ", step, time),
          std::move(hint)),
      entity_(std::move(entity)), step_(step), time_(time) {}

} // namespace fvp
