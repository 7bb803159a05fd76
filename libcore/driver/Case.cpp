#include "libcore/driver/Case.hpp"

#include <fmt/format.h>

namespace fvp {

namespace fs = std::filesystem;

Case::Case(fs::path dir) : dir_(fs::absolute(std::move(dir)).lexically_normal()) {
    if (dir_.filename().empty())
        dir_ = dir_.parent_path();
    roots_ = IncludeRoots{dir_, etcDirectory()};
}

bool Case::hasFile(const std::string& relative) const {
    std::error_code ec;
    return fs::is_regular_file(dir_ / relative, ec);
}

Dictionary Case::dictionary(const std::string& relative, const std::string& purpose) const {
    if (!hasFile(relative))
        throw InputError(fmt::format("missing dictionary '{}'{}", relative,
                                     purpose.empty() ? std::string{} : " (" + purpose + ")"),
                         InputLocation{relative, {}, -1, -1},
                         fmt::format("create {} in the case directory {} (copy it from a "
                                     "tutorial)",
                                     relative, dir_.string()));
    return Dictionary::fromFile(dir_ / relative, roots_);
}

fs::path Case::postProcessingDir(const std::string& name, const std::string& startTimeName) const {
    return dir_ / "postProcessing" / name / startTimeName;
}

} // namespace fvp
