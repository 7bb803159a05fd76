// Dictionary: a read-only view of a YAML mapping that remembers where every entry came from
// (file, key path, line:column), so that every input error can say exactly where it is.
//
// Includes. A mapping may contain `include: <file>` or `include: [<file>, ...]`. Entries of the
// included files are defaults that the including mapping overrides (maps merge deeply, anything
// else is replaced). `<etc>/name.yaml` is looked up in the OpenFVP etc directory; any other path
// is relative to the including file. An include must stay inside the case directory or the etc
// directory; anything else is refused.
#pragma once

#include "libcore/error/Error.hpp"
#include "libcore/util/Types.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace fvp {

/// Where include files may come from.
struct IncludeRoots {
    std::filesystem::path caseDir; ///< the case directory (includes may not leave it) or empty
    std::filesystem::path etcDir;  ///< OpenFVP's etc directory (see etcDirectory())
};

/// OpenFVP's etc directory: $OPENFVP_ETC, else the source tree's etc/, else the installed one.
std::filesystem::path etcDirectory();

class Dictionary {
public:
    /// The file a node came from.
    struct Source {
        std::string display;        ///< name shown in errors (relative to the case when inside)
        std::filesystem::path path; ///< real path, empty for text; base of relative includes
    };

    /// One YAML node and the file it came from.
    struct Layer {
        YAML::Node node;
        std::shared_ptr<const Source> source;
    };

    /// An empty mapping (no entries) at a key path, for optional blocks that are absent.
    Dictionary() = default;

    /// Parse a file. `displayName` is what errors show (default: the path relative to the case).
    static Dictionary fromFile(const std::filesystem::path& file, const IncludeRoots& roots);

    /// Parse text (tests, command-line overrides). Includes resolve against `roots`.
    static Dictionary fromString(const std::string& text, const std::string& name,
                                 const IncludeRoots& roots = {});

    // -- structure ------------------------------------------------------------------------------
    bool isMap() const; ///< a mapping (an absent optional block counts as an empty map)
    bool isScalar() const;
    bool isSequence() const;
    bool isNull() const;
    bool has(const std::string& key) const;
    std::vector<std::string> keys() const; ///< in file order, included entries first
    std::size_t size() const;              ///< number of entries (map) or elements (sequence)

    /// The entry `key` of this mapping; missing is an InputError naming the key and this block.
    Dictionary at(const std::string& key) const;
    /// The entry `key`, or an empty Dictionary at that key path when absent.
    Dictionary optional(const std::string& key) const;
    /// Element `i` of a sequence.
    Dictionary element(std::size_t i) const;

    // -- values ---------------------------------------------------------------------------------
    template <class T> T as() const;
    template <class T> T get(const std::string& key) const { return at(key).as<T>(); }
    template <class T> T getOr(const std::string& key, T fallback) const {
        return has(key) ? at(key).as<T>() : fallback;
    }

    /// Scalar text as written.
    std::string scalarText() const;

    // -- location and errors -------------------------------------------------------------------
    const std::string& keyPath() const { return keyPath_; }
    std::string childPath(const std::string& key) const;
    std::string file() const;
    InputLocation location() const;
    InputLocation locationOf(const std::string& key) const;
    /// An InputError located at this node.
    InputError error(const std::string& what, const std::string& hint = {}) const;
    /// An InputError located at entry `key` (at this block if the key is absent).
    InputError errorAt(const std::string& key, const std::string& what,
                       const std::string& hint = {}) const;

    /// The merged YAML (includes applied), e.g. to echo the effective input.
    YAML::Node merged() const;

    const IncludeRoots& roots() const { return *roots_; }

private:
    Dictionary(std::vector<Layer> layers, std::string keyPath,
               std::shared_ptr<const IncludeRoots> roots, InputLocation anchor);
    static void expandIncludes(const Layer& layer, const IncludeRoots& roots,
                               const std::string& keyPath, int depth, std::vector<Layer>& out);
    const Layer* topLayer() const { return layers_.empty() ? nullptr : &layers_.front(); }
    const Layer* layerWith(const std::string& key) const;
    [[noreturn]] void conversionError(const char* expected) const;

    std::vector<Layer> layers_; ///< highest priority first
    std::string keyPath_;
    InputLocation anchor_; ///< where an absent block would be (its parent), used in errors
    std::shared_ptr<const IncludeRoots> roots_ = std::make_shared<IncludeRoots>();
};

template <> double Dictionary::as<double>() const;
template <> Label Dictionary::as<Label>() const;
template <> int Dictionary::as<int>() const;
template <> bool Dictionary::as<bool>() const;
template <> std::string Dictionary::as<std::string>() const;
template <> Vector Dictionary::as<Vector>() const;
template <> std::vector<double> Dictionary::as<std::vector<double>>() const;
template <> std::vector<std::string> Dictionary::as<std::vector<std::string>>() const;

} // namespace fvp
