#include "libcore/selection/Plugins.hpp"

#include "libcore/selection/Registry.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>

namespace fvp {

namespace fs = std::filesystem;

namespace {
std::vector<std::string>& loaded() {
    static std::vector<std::string> list;
    return list;
}

std::vector<std::string> candidates(const std::string& name, const fs::path& caseDir) {
    std::vector<std::string> c;
    const bool isPath = name.find('/') != std::string::npos;
    if (isPath) {
        fs::path p(name);
        if (p.is_relative() && !caseDir.empty())
            p = caseDir / p;
        c.push_back(p.string());
        return c;
    }
    std::vector<std::string> files{name};
    if (!name.ends_with(".so") && name.find(".so.") == std::string::npos) {
        files.push_back(name + ".so");
        if (!name.starts_with("lib"))
            files.push_back("lib" + name + ".so");
    }
    for (const auto& f : files)
        c.push_back(f); // dynamic-linker search path
    if (!caseDir.empty())
        for (const auto& f : files)
            c.push_back((caseDir / f).string());
    return c;
}
} // namespace

const std::vector<std::string>& loadedPlugins() {
    return loaded();
}

void loadPlugin(const std::string& name, const fs::path& caseDir, const InputLocation& where) {
    std::string firstError;
    void* handle = nullptr;
    std::string used;
    for (const auto& c : candidates(name, caseDir)) {
        // A relative name without '/' would be searched by the dynamic linker only; make case
        // files explicit paths.
        handle = dlopen(c.c_str(), RTLD_NOW | RTLD_GLOBAL);
        if (handle) {
            used = c;
            break;
        }
        if (firstError.empty())
            firstError = dlerror();
        else
            dlerror();
    }
    if (!handle)
        throw InputError(fmt::format("cannot load library '{}': {}", name, firstError), where,
                         "check the name in 'libs:'; give a path relative to the case, or put the "
                         "library's directory in LD_LIBRARY_PATH");

    // Identify the file (two names of one library must not register twice).
    char resolved[4096] = {0};
    std::string id = used;
    if (dlinfo(handle, RTLD_DI_ORIGIN, resolved) == 0)
        id = std::string(resolved) + "/" + fs::path(used).filename().string();
    if (std::find(loaded().begin(), loaded().end(), id) != loaded().end())
        return;

    dlerror();
    void* sym = dlsym(handle, OPENFVP_PLUGIN_SYMBOL);
    if (!sym) {
        dlclose(handle);
        throw InputError(fmt::format("library '{}' exports no registration function '{}'", name,
                                     OPENFVP_PLUGIN_SYMBOL),
                         where,
                         "define it in the plugin with OPENFVP_PLUGIN_REGISTER { ... } (see "
                         "libcore/selection/Plugins.hpp), or do not load this library");
    }
    loaded().push_back(id);
    RegistrationScope scope(fmt::format("plugin {}", used));
    auto registerFn = reinterpret_cast<void (*)()>(sym);
    try {
        registerFn();
    } catch (const InputError&) {
        throw;
    } catch (const Error& e) {
        // e.g. a name registered twice: point at the entry that loaded the library.
        throw InputError(e.message(), where, e.hint());
    }
}

void loadPlugins(const Dictionary& libs, const fs::path& caseDir) {
    if (libs.isNull())
        return;
    if (libs.isScalar()) {
        loadPlugin(libs.as<std::string>(), caseDir, libs.location());
        return;
    }
    if (!libs.isSequence())
        throw libs.error("'libs' must be a list of library names",
                         "write libs: [libmyModels.so] or libs: [] ");
    for (std::size_t i = 0; i < libs.size(); ++i) {
        const Dictionary e = libs.element(i);
        loadPlugin(e.as<std::string>(), caseDir, e.location());
    }
}

} // namespace fvp
