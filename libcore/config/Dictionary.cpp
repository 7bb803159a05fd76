#include "libcore/config/Dictionary.hpp"

#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <dlfcn.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace fvp {

namespace fs = std::filesystem;

namespace {

constexpr const char* includeKey = "include";
constexpr int maxIncludeDepth = 8;

/// Look a key up without the insertion that non-const operator[] may do.
YAML::Node lookup(const YAML::Node& map, const std::string& key) {
    const YAML::Node& constMap = map;
    return constMap[key];
}

InputLocation markLocation(const YAML::Mark& mark, const std::string& file,
                           const std::string& keyPath) {
    InputLocation loc{file, keyPath, -1, -1};
    if (!mark.is_null()) {
        loc.line = mark.line + 1;
        loc.column = mark.column + 1;
    }
    return loc;
}

bool isInside(const fs::path& candidate, const fs::path& root) {
    if (root.empty())
        return false;
    std::error_code ec;
    const fs::path r = fs::weakly_canonical(root, ec);
    if (ec)
        return false;
    const fs::path rel = candidate.lexically_relative(r);
    return !rel.empty() && *rel.begin() != "..";
}

std::string displayName(const fs::path& file, const IncludeRoots& roots) {
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(file, ec);
    if (!ec) {
        if (isInside(canon, roots.caseDir))
            return canon.lexically_relative(fs::weakly_canonical(roots.caseDir)).string();
        if (isInside(canon, roots.etcDir))
            return "<etc>/" + canon.lexically_relative(fs::weakly_canonical(roots.etcDir)).string();
    }
    return file.string();
}

/// Far more entries than any case dictionary has. Only YAML aliases of aliases get there: each
/// `*name` stands for its anchor's whole block, so k nested levels of n aliases mean n^k
/// entries to visit in every walk over the dictionary — a few lines that never finish loading.
constexpr std::size_t maxDictionaryEntries = 1'000'000;

/// Deeper than any case dictionary nests. A YAML alias inside its own anchor's block
/// (`a: &a [*a]`) makes yaml-cpp's node graph a cycle: every walk would recurse until the stack
/// overflows (found by fuzzDictionary).
constexpr int maxDictionaryDepth = 200;

/// What a walk over the expanded entries found.
struct EntryCount {
    std::size_t entries = 0;
    bool tooDeep = false;
    bool stop() const { return entries > maxDictionaryEntries || tooDeep; }
};

/// Count the entries of `node` with its aliases expanded, stopping as soon as the count passes
/// maxDictionaryEntries or the nesting maxDictionaryDepth. Allocation-free, so that refusing a
/// huge expansion is quick.
void countEntries(const YAML::Node& node, EntryCount& count, int depth = 0) {
    ++count.entries;
    if (depth > maxDictionaryDepth)
        count.tooDeep = true;
    if (count.stop())
        return;
    if (node.IsMap()) {
        for (const auto& kv : node) {
            countEntries(kv.second, count, depth + 1);
            if (count.stop())
                return;
        }
    } else if (node.IsSequence()) {
        for (const auto& element : node) {
            countEntries(element, count, depth + 1);
            if (count.stop())
                return;
        }
    }
}

/// yaml-cpp keeps both entries of a repeated key and returns the first: refuse it instead, a
/// value appended to override an earlier one would otherwise be ignored silently.
void checkDuplicateKeys(const YAML::Node& node, const std::string& display,
                        const std::string& keyPath) {
    if (node.IsMap()) {
        std::map<std::string, YAML::Mark> seen;
        for (const auto& kv : node) {
            const std::string key = kv.first.Scalar();
            const std::string path = keyPath.empty() ? key : keyPath + "." + key;
            if (auto it = seen.find(key); it != seen.end())
                throw InputError(fmt::format("duplicate entry '{}' (first given at line {})", key,
                                             it->second.line + 1),
                                 markLocation(kv.first.Mark(), display, path),
                                 "keep one of the two entries");
            seen.emplace(key, kv.first.Mark());
            checkDuplicateKeys(kv.second, display, path);
        }
    } else if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i)
            checkDuplicateKeys(node[i], display, fmt::format("{}[{}]", keyPath, i));
    }
}

/// The checks every parsed file passes: a bounded size, then no duplicate keys.
void checkParsed(const YAML::Node& node, const std::string& display) {
    EntryCount count;
    countEntries(node, count);
    if (count.tooDeep)
        throw InputError(
            fmt::format("the dictionary nests deeper than {} levels", maxDictionaryDepth),
            markLocation(node.Mark(), display, {}),
            "a YAML alias (*name) used inside the block of its own anchor (&name) refers to "
            "itself without end: remove it or write the entries out");
    if (count.entries > maxDictionaryEntries)
        throw InputError(
            fmt::format("the dictionary expands to more than {} entries", maxDictionaryEntries),
            markLocation(node.Mark(), display, {}),
            "aliases (*name) of blocks that contain aliases multiply: write the "
            "entries out, or share a block through 'include:'");
    checkDuplicateKeys(node, display, {});
}

YAML::Node parseFile(const fs::path& file, const std::string& display, const InputLocation& from) {
    std::error_code ec;
    if (!fs::exists(file, ec))
        throw InputError(fmt::format("file '{}' does not exist", file.string()), from,
                         "check the file name, or create the file (copy it from a tutorial)");
    if (fs::is_directory(file, ec))
        throw InputError(fmt::format("'{}' is a directory, not a dictionary file", file.string()),
                         from, "give the path of a .yaml file");
    try {
        YAML::Node node = YAML::LoadFile(file.string());
        checkParsed(node, display);
        return node;
    } catch (const YAML::ParserException& e) {
        throw InputError(fmt::format("YAML syntax error: {}", e.msg),
                         markLocation(e.mark, display, {}),
                         "fix the YAML syntax at that line (indentation, ':' after keys, "
                         "matching brackets and quotes)");
    } catch (const YAML::BadFile&) {
        throw InputError(fmt::format("cannot read file '{}'", file.string()), from,
                         "check that the file exists and is readable");
    }
}

} // namespace

fs::path etcDirectory() {
    if (const char* env = std::getenv("OPENFVP_ETC"); env && *env)
        return fs::path(env);
    // An installed libcore finds <prefix>/share/openfvp/etc next to its own lib directory,
    // wherever the prefix was moved to.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&etcDirectory), &info) && info.dli_fname) {
        std::error_code ec;
        const fs::path lib = fs::weakly_canonical(fs::path(info.dli_fname), ec);
        const fs::path installed = lib.parent_path().parent_path() / "share" / "openfvp" / "etc";
        if (!ec && fs::is_directory(installed, ec))
            return installed;
    }
#ifdef OPENFVP_SOURCE_ETC_DIR
    if (fs::is_directory(OPENFVP_SOURCE_ETC_DIR))
        return fs::path(OPENFVP_SOURCE_ETC_DIR);
#endif
#ifdef OPENFVP_INSTALL_ETC_DIR
    return fs::path(OPENFVP_INSTALL_ETC_DIR);
#else
    return {};
#endif
}

// ---------------------------------------------------------------------------------------------

Dictionary::Dictionary(std::vector<Layer> layers, std::string keyPath,
                       std::shared_ptr<const IncludeRoots> roots, InputLocation anchor)
    : layers_(std::move(layers)), keyPath_(std::move(keyPath)), anchor_(std::move(anchor)),
      roots_(std::move(roots)) {}

void Dictionary::expandIncludes(const Layer& layer, const IncludeRoots& roots,
                                const std::string& keyPath, int depth, std::vector<Layer>& out) {
    out.push_back(layer);
    if (!layer.node.IsMap() || !lookup(layer.node, includeKey))
        return;
    const YAML::Node inc = lookup(layer.node, includeKey);
    const std::string incPath = keyPath.empty() ? includeKey : keyPath + "." + includeKey;
    const InputLocation incLoc = markLocation(inc.Mark(), layer.source->display, incPath);
    if (depth >= maxIncludeDepth)
        throw InputError("includes nested too deeply (an include cycle?)", incLoc,
                         fmt::format("at most {} levels of include are allowed", maxIncludeDepth));

    std::vector<std::string> names;
    if (inc.IsScalar())
        names.push_back(inc.Scalar());
    else if (inc.IsSequence()) {
        for (const auto& e : inc) {
            if (!e.IsScalar())
                throw InputError("'include' entries must be file names", incLoc,
                                 "write include: file.yaml or include: [a.yaml, b.yaml]");
            names.push_back(e.Scalar());
        }
    } else
        throw InputError("'include' must be a file name or a list of file names", incLoc,
                         "write include: file.yaml or include: [a.yaml, b.yaml]");

    // Later includes override earlier ones; all of them are overridden by the including map.
    for (auto it = names.rbegin(); it != names.rend(); ++it) {
        const std::string& name = *it;
        fs::path target;
        constexpr std::string_view etcPrefix = "<etc>/";
        if (name.starts_with(etcPrefix)) {
            if (roots.etcDir.empty())
                throw InputError(fmt::format("cannot resolve '{}': no OpenFVP etc directory", name),
                                 incLoc, "set OPENFVP_ETC to the etc directory of OpenFVP");
            target = roots.etcDir / name.substr(etcPrefix.size());
        } else if (fs::path(name).is_absolute()) {
            target = name;
        } else {
            const fs::path base =
                layer.source->path.empty() ? roots.caseDir : layer.source->path.parent_path();
            target = base / name;
        }
        std::error_code ec;
        const fs::path canon = fs::weakly_canonical(target, ec);
        if (ec || !(isInside(canon, roots.caseDir) || isInside(canon, roots.etcDir)))
            throw InputError(
                fmt::format("include '{}' resolves to '{}', outside the case directory and the "
                            "OpenFVP etc directory",
                            name, ec ? target.string() : canon.string()),
                incLoc,
                "copy the file into the case (e.g. system/) and include it from there, or use "
                "'<etc>/...' for a preset shipped with OpenFVP");
        auto source = std::make_shared<Source>(Source{displayName(canon, roots), canon});
        YAML::Node node = parseFile(canon, source->display, incLoc);
        if (node.IsNull())
            node = YAML::Node(YAML::NodeType::Map); // an empty preset adds nothing
        if (!node.IsMap())
            throw InputError(fmt::format("included file '{}' is not a mapping of keys", name),
                             incLoc, "an included file must contain 'key: value' entries");
        expandIncludes(Layer{node, source}, roots, keyPath, depth + 1, out);
    }
}

Dictionary Dictionary::fromFile(const fs::path& file, const IncludeRoots& roots) {
    auto sharedRoots = std::make_shared<IncludeRoots>(roots);
    const std::string display = displayName(file, roots);
    auto source = std::make_shared<Source>(Source{display, fs::absolute(file)});
    YAML::Node node = parseFile(file, display, InputLocation{display, {}, -1, -1});
    if (node.IsNull())
        node = YAML::Node(YAML::NodeType::Map);
    std::vector<Layer> layers;
    expandIncludes(Layer{node, source}, roots, {}, 0, layers);
    return Dictionary(std::move(layers), {}, sharedRoots, InputLocation{display, {}, 1, 1});
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& name,
                                  const IncludeRoots& roots) {
    auto sharedRoots = std::make_shared<IncludeRoots>(roots);
    auto source = std::make_shared<Source>(Source{name, {}});
    YAML::Node node;
    try {
        node = YAML::Load(text);
        checkParsed(node, name);
    } catch (const YAML::ParserException& e) {
        throw InputError(fmt::format("YAML syntax error: {}", e.msg),
                         markLocation(e.mark, name, {}), "fix the YAML syntax at that line");
    }
    if (node.IsNull())
        node = YAML::Node(YAML::NodeType::Map);
    std::vector<Layer> layers;
    expandIncludes(Layer{node, source}, roots, {}, 0, layers);
    return Dictionary(std::move(layers), {}, sharedRoots, InputLocation{name, {}, 1, 1});
}

// -- structure ----------------------------------------------------------------------------------

bool Dictionary::isMap() const {
    return layers_.empty() || layers_.front().node.IsMap();
}
bool Dictionary::isScalar() const {
    return !layers_.empty() && layers_.front().node.IsScalar();
}
bool Dictionary::isSequence() const {
    return !layers_.empty() && layers_.front().node.IsSequence();
}
bool Dictionary::isNull() const {
    return layers_.empty() || layers_.front().node.IsNull();
}

const Dictionary::Layer* Dictionary::layerWith(const std::string& key) const {
    if (key == includeKey)
        return nullptr;
    for (const auto& l : layers_) {
        if (!l.node.IsMap())
            break;
        if (lookup(l.node, key))
            return &l;
    }
    return nullptr;
}

bool Dictionary::has(const std::string& key) const {
    return layerWith(key) != nullptr;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (auto it = layers_.rbegin(); it != layers_.rend(); ++it) {
        if (!it->node.IsMap())
            continue;
        for (const auto& kv : it->node) {
            const std::string k = kv.first.Scalar();
            if (k != includeKey && seen.insert(k).second)
                out.push_back(k);
        }
    }
    return out;
}

std::size_t Dictionary::size() const {
    if (isSequence())
        return layers_.front().node.size();
    return keys().size();
}

std::string Dictionary::childPath(const std::string& key) const {
    return keyPath_.empty() ? key : keyPath_ + "." + key;
}

Dictionary Dictionary::at(const std::string& key) const {
    if (!isMap())
        throw error(fmt::format("expected a block of 'key: value' entries containing '{}', found "
                                "a {}",
                                key, isSequence() ? "list" : "single value"),
                    "write the entries indented below the key");
    std::vector<Layer> child;
    for (const auto& l : layers_) {
        if (!l.node.IsMap())
            break;
        const YAML::Node v = lookup(l.node, key);
        if (!v)
            continue;
        // A map merges with the maps of lower-priority layers; anything else replaces them.
        if (!child.empty() && !v.IsMap())
            break;
        expandIncludes(Layer{v, l.source}, *roots_, childPath(key), 0, child);
        if (!v.IsMap())
            break;
    }
    if (child.empty() || key == includeKey) {
        std::vector<std::string> known = keys();
        throw errorAt(
            key, fmt::format("missing required entry '{}'", key),
            fmt::format(
                "add '{}: ...' to this block.{}", key,
                didYouMean(key, known).empty()
                    ? std::string{}
                    : std::string(" (An entry").append(didYouMean(key, known)).append(")")));
    }
    return Dictionary(std::move(child), childPath(key), roots_, locationOf(key));
}

Dictionary Dictionary::optional(const std::string& key) const {
    if (has(key))
        return at(key);
    InputLocation loc = location();
    loc.keyPath = childPath(key);
    return Dictionary({}, childPath(key), roots_, loc);
}

Dictionary Dictionary::element(std::size_t i) const {
    if (!isSequence() || i >= layers_.front().node.size())
        throw error(fmt::format("expected a list with at least {} elements", i + 1));
    const Layer& l = layers_.front();
    std::vector<Layer> child;
    const std::string path = fmt::format("{}[{}]", keyPath_, i);
    const YAML::Node& seq = l.node;
    expandIncludes(Layer{seq[i], l.source}, *roots_, path, 0, child);
    return Dictionary(std::move(child), path, roots_, location());
}

// -- location -------------------------------------------------------------------------------------

std::string Dictionary::file() const {
    return layers_.empty() ? anchor_.file : layers_.front().source->display;
}

InputLocation Dictionary::location() const {
    if (layers_.empty()) {
        InputLocation loc = anchor_;
        loc.keyPath = keyPath_;
        return loc;
    }
    return markLocation(layers_.front().node.Mark(), layers_.front().source->display, keyPath_);
}

InputLocation Dictionary::locationOf(const std::string& key) const {
    const Layer* l = layerWith(key);
    if (!l) {
        // An absent key is located at its block; at the top of a file, at the file itself.
        InputLocation loc = location();
        loc.keyPath = childPath(key);
        if (keyPath_.empty())
            loc.line = loc.column = -1;
        return loc;
    }
    // Point at the key itself, not at its value.
    for (const auto& kv : l->node)
        if (kv.first.Scalar() == key)
            return markLocation(kv.first.Mark(), l->source->display, childPath(key));
    return markLocation(lookup(l->node, key).Mark(), l->source->display, childPath(key));
}

InputError Dictionary::error(const std::string& what, const std::string& hint) const {
    return InputError(what, location(), hint);
}

InputError Dictionary::errorAt(const std::string& key, const std::string& what,
                               const std::string& hint) const {
    return InputError(what, locationOf(key), hint);
}

YAML::Node Dictionary::merged() const {
    if (layers_.empty())
        return YAML::Node(YAML::NodeType::Map);
    if (!isMap())
        return YAML::Clone(layers_.front().node);
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& k : keys())
        out[k] = at(k).merged();
    return out;
}

// -- values ---------------------------------------------------------------------------------------

std::string Dictionary::scalarText() const {
    if (!isScalar())
        conversionError("a single value");
    return layers_.front().node.Scalar();
}

void Dictionary::conversionError(const char* expected) const {
    std::string found;
    if (layers_.empty() || isNull())
        found = "nothing";
    else if (isScalar())
        found = "'" + layers_.front().node.Scalar() + "'";
    else if (isSequence())
        found = "a list";
    else
        found = "a block of entries";
    throw error(fmt::format("expected {}, found {}", expected, found),
                fmt::format("write {} for '{}'", expected, keyPath_));
}

namespace {
bool parseDouble(const std::string& text, double& value) {
    std::string t = text;
    if (t == ".inf" || t == "inf" || t == "+.inf")
        t = "inf";
    else if (t == "-.inf")
        t = "-inf";
    const char* first = t.data();
    const char* last = t.data() + t.size();
    if (first != last && *first == '+') {
        ++first;
        if (first != last && (*first == '-' || *first == '+'))
            return false;
    }
    auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last && !t.empty();
}
} // namespace

template <> double Dictionary::as<double>() const {
    double v = 0;
    if (!isScalar() || !parseDouble(layers_.front().node.Scalar(), v) || std::isnan(v))
        conversionError("a real number");
    return v;
}

template <> Label Dictionary::as<Label>() const {
    if (!isScalar())
        conversionError("an integer");
    const std::string& t = layers_.front().node.Scalar();
    Label v = 0;
    const char* first = t.data();
    const char* last = t.data() + t.size();
    if (first != last && *first == '+') {
        ++first;
        if (first != last && (*first == '-' || *first == '+'))
            conversionError("an integer");
    }
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc() && ptr == last && !t.empty())
        return v;
    // Accept integral values written like 1e6.
    double d = 0;
    if (parseDouble(t, d) && std::isfinite(d) && std::floor(d) == d && std::abs(d) < 9.0e18)
        return static_cast<Label>(d);
    conversionError("an integer");
}

template <> int Dictionary::as<int>() const {
    const Label v = as<Label>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        conversionError("an integer of moderate size");
    return static_cast<int>(v);
}

template <> bool Dictionary::as<bool>() const {
    if (isScalar()) {
        std::string t = layers_.front().node.Scalar();
        for (auto& c : t)
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (t == "true" || t == "yes" || t == "on")
            return true;
        if (t == "false" || t == "no" || t == "off")
            return false;
    }
    conversionError("true or false");
}

template <> std::string Dictionary::as<std::string>() const {
    if (!isScalar())
        conversionError("a word");
    return layers_.front().node.Scalar();
}

template <> std::vector<double> Dictionary::as<std::vector<double>>() const {
    if (!isSequence())
        conversionError("a list of real numbers, e.g. [1, 2.5]");
    std::vector<double> out;
    for (std::size_t i = 0; i < size(); ++i)
        out.push_back(element(i).as<double>());
    return out;
}

template <> std::vector<std::string> Dictionary::as<std::vector<std::string>>() const {
    if (isScalar())
        return {layers_.front().node.Scalar()};
    if (!isSequence())
        conversionError("a list of words, e.g. [a, b]");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < size(); ++i)
        out.push_back(element(i).as<std::string>());
    return out;
}

template <> Vector Dictionary::as<Vector>() const {
    if (!isSequence() || size() != static_cast<std::size_t>(dim))
        conversionError(dim == 2 ? "a vector of 2 components, e.g. [0, -9.81]"
                                 : "a vector of 3 components, e.g. [0, 0, -9.81]");
    Vector v;
    for (int d = 0; d < dim; ++d)
        v[d] = element(static_cast<std::size_t>(d)).as<double>();
    return v;
}

} // namespace fvp
