// User plugins: shared libraries named in `libs:` of system/controlDict.yaml.
//
// A plugin exports exactly one registration function with C linkage:
//
//     #include "libcore/selection/Plugins.hpp"
//     OPENFVP_PLUGIN_REGISTER {
//         fvp::Factory<fvp::dem::NormalContact>::instance().add<MyContact>("myContact");
//     }
//
// The loader calls it once, inside a RegistrationScope naming the plugin, so that duplicate
// names are reported with both libraries.
#pragma once

#include "libcore/config/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

/// Name of the symbol every plugin exports.
#define OPENFVP_PLUGIN_SYMBOL "openfvpRegisterPlugin"
/// Definition header of a plugin's registration function.
#define OPENFVP_PLUGIN_REGISTER                                                                    \
    extern "C" __attribute__((visibility("default"))) void openfvpRegisterPlugin()

namespace fvp {

/// Load one plugin. `name` is a path (absolute, or relative to `caseDir`) or a bare library name
/// ("libmyModels.so" or "myModels"), looked up by the dynamic linker and then in `caseDir`.
/// Loading the same file twice does nothing the second time.
void loadPlugin(const std::string& name, const std::filesystem::path& caseDir,
                const InputLocation& where);

/// Load every entry of a `libs:` list (a Dictionary sequence, or an absent entry).
void loadPlugins(const Dictionary& libs, const std::filesystem::path& caseDir);

/// Paths of the plugins loaded so far.
const std::vector<std::string>& loadedPlugins();

} // namespace fvp
