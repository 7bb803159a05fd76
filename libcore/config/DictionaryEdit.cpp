#include "libcore/config/DictionaryEdit.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <optional>

namespace fvp {

namespace {

bool isIndex(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

bool isFlow(const YAML::Node& n) {
    return n.Style() == YAML::EmitterStyle::Flow;
}

/// A deep copy built from fresh nodes (yaml-cpp's assignment shares nodes).
YAML::Node copyTree(const YAML::Node& n) {
    if (n.IsMap()) {
        YAML::Node m(YAML::NodeType::Map);
        for (const auto& kv : n)
            m[kv.first.Scalar()] = copyTree(kv.second);
        return m;
    }
    if (n.IsSequence()) {
        YAML::Node s(YAML::NodeType::Sequence);
        for (const auto& e : n)
            s.push_back(copyTree(e));
        return s;
    }
    if (n.IsScalar())
        return YAML::Node(n.Scalar());
    return YAML::Node();
}

bool isEmpty(const YAML::Node& n) {
    return !n || n.IsNull() || ((n.IsMap() || n.IsSequence()) && n.size() == 0);
}

/// Same structure and scalar text (an empty map or list counts as null: removing the last
/// entry of a block leaves `key:`).
bool sameTree(const YAML::Node& a, const YAML::Node& b) {
    if (isEmpty(a) && isEmpty(b))
        return true;
    if (a.Type() != b.Type())
        return false;
    if (a.IsScalar())
        return a.Scalar() == b.Scalar();
    if (a.size() != b.size())
        return false;
    if (a.IsSequence()) {
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!sameTree(a[i], b[i]))
                return false;
        return true;
    }
    auto ia = a.begin();
    auto ib = b.begin();
    for (; ia != a.end(); ++ia, ++ib)
        if (ia->first.Scalar() != ib->first.Scalar() || !sameTree(ia->second, ib->second))
            return false;
    return true;
}

/// The new value of an entry, or nothing to remove it.
using Change = std::function<std::optional<YAML::Node>()>;

/// The tree with the entry at `path` replaced (or created, or removed) by `change`.
std::optional<YAML::Node> changed(const YAML::Node& n, const KeyPath& path, std::size_t depth,
                                  const Change& change) {
    if (depth == path.size())
        return change();
    const std::string& key = path[depth];
    if (n.IsSequence()) {
        YAML::Node s(YAML::NodeType::Sequence);
        const std::size_t index = std::stoul(key);
        for (std::size_t i = 0; i < n.size(); ++i) {
            if (i != index) {
                s.push_back(copyTree(n[i]));
                continue;
            }
            if (auto v = changed(n[i], path, depth + 1, change))
                s.push_back(*v);
        }
        return s;
    }
    YAML::Node m(YAML::NodeType::Map);
    bool found = false;
    if (n.IsMap())
        for (const auto& kv : n) {
            if (kv.first.Scalar() != key) {
                m[kv.first.Scalar()] = copyTree(kv.second);
                continue;
            }
            found = true;
            if (auto v = changed(kv.second, path, depth + 1, change))
                m[key] = *v;
        }
    if (!found) {
        // Only add() reaches an absent key: the rest of the path is created.
        YAML::Node v = change().value_or(YAML::Node());
        for (std::size_t k = path.size(); k-- > depth + 1;) {
            YAML::Node wrap(YAML::NodeType::Map);
            wrap[path[k]] = v;
            v.reset(wrap);
        }
        m[key] = v;
    }
    return m;
}

YAML::Node parseValue(const std::string& valueYaml, const std::string& what) {
    try {
        YAML::Node v = YAML::Load(valueYaml);
        return copyTree(v);
    } catch (const YAML::ParserException& e) {
        throw InputError(fmt::format("the value '{}' is not valid YAML: {}", valueYaml, e.msg),
                         InputLocation{"command line", what, -1, -1},
                         "quote it for the shell, e.g. --set '[0, -9.81]' or --set '\"a b\"'");
    }
}

/// The value as it goes into the file: one line (a multi-line value is written in flow style).
std::string valueText(const std::string& valueYaml, const YAML::Node& value) {
    std::string t = valueYaml;
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back())))
        t.pop_back();
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front())))
        t.erase(t.begin());
    if (t.find('\n') == std::string::npos && !t.empty())
        return t;
    YAML::Emitter e;
    e << YAML::Flow << value;
    return e.c_str();
}

std::string keyText(const std::string& key) {
    YAML::Emitter e;
    e << key;
    return e.c_str();
}

} // namespace

KeyPath splitKeyPath(const std::string& path) {
    KeyPath out;
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t slash = path.find('/', start);
        const std::string part = path.substr(start, slash - start);
        if (!part.empty())
            out.push_back(part);
        if (slash == std::string::npos)
            break;
        start = slash + 1;
    }
    return out;
}

std::string joinKeyPath(const KeyPath& path, std::size_t count) {
    std::string s;
    for (std::size_t i = 0; i < path.size() && i < count; ++i)
        s += (i ? "/" : "") + path[i];
    return s;
}

// -- the text -------------------------------------------------------------------------------------

struct DictionaryText::Step {
    YAML::Node parent;
    std::size_t index = 0; ///< position of the entry in its parent
    bool hasKey = false;   ///< a map entry (else a list element)
    YAML::Node key;        ///< map entries only
    YAML::Node value;
    bool inFlow = false; ///< the entry is inside a flow collection
};

namespace {

/// Lexical scanning of the YAML text at the positions yaml-cpp reports.
class Scanner {
public:
    explicit Scanner(const std::string& t) : t_(t) {}

    std::size_t lineStart(std::size_t pos) const {
        if (pos == 0)
            return 0;
        const std::size_t nl = t_.rfind('\n', pos - 1);
        return nl == std::string::npos ? 0 : nl + 1;
    }

    /// End of the scalar starting at pos (quoted or plain; in a flow collection a plain scalar
    /// also ends at , ] }).
    std::size_t scalarEnd(std::size_t pos, bool inFlow) const {
        if (pos >= t_.size())
            return pos;
        const char q = t_[pos];
        if (q == '"') {
            for (std::size_t i = pos + 1; i < t_.size(); ++i) {
                if (t_[i] == '\\')
                    ++i;
                else if (t_[i] == '"')
                    return i + 1;
            }
            return t_.size();
        }
        if (q == '\'') {
            for (std::size_t i = pos + 1; i < t_.size(); ++i)
                if (t_[i] == '\'') {
                    if (i + 1 < t_.size() && t_[i + 1] == '\'')
                        ++i;
                    else
                        return i + 1;
                }
            return t_.size();
        }
        std::size_t i = pos;
        for (; i < t_.size(); ++i) {
            const char c = t_[i];
            if (c == '\n' || (c == '#' && i > pos && (t_[i - 1] == ' ' || t_[i - 1] == '\t')))
                break;
            if (inFlow && (c == ',' || c == ']' || c == '}'))
                break;
            if (c == ':' &&
                (i + 1 == t_.size() || std::isspace(static_cast<unsigned char>(t_[i + 1]))))
                break; // the end of a key
        }
        while (i > pos && (t_[i - 1] == ' ' || t_[i - 1] == '\t'))
            --i;
        return i;
    }

    /// End (one past the closing bracket) of the flow collection opening at pos.
    std::size_t flowEnd(std::size_t pos) const {
        int depth = 0;
        for (std::size_t i = pos; i < t_.size(); ++i) {
            const char c = t_[i];
            if (c == '"' || c == '\'') {
                i = scalarEnd(i, true) - 1;
            } else if (c == '#' && i > pos && std::isspace(static_cast<unsigned char>(t_[i - 1]))) {
                const std::size_t nl = t_.find('\n', i);
                if (nl == std::string::npos)
                    return t_.size();
                i = nl;
            } else if (c == '[' || c == '{') {
                ++depth;
            } else if (c == ']' || c == '}') {
                if (--depth == 0)
                    return i + 1;
            }
        }
        return t_.size();
    }

    /// Position just after the ':' that follows the key starting at keyPos.
    std::size_t afterColon(std::size_t keyPos, bool inFlow) const {
        std::size_t i = scalarEnd(keyPos, inFlow);
        while (i < t_.size() && t_[i] != ':')
            ++i;
        return std::min(i + 1, t_.size());
    }

    std::size_t skipBlanks(std::size_t pos) const {
        while (pos < t_.size() && (t_[pos] == ' ' || t_[pos] == '\t'))
            ++pos;
        return pos;
    }

    /// A line holding nothing or only a comment.
    bool isEmptyLine(std::size_t begin, std::size_t end) const {
        const std::size_t i = skipBlanks(begin);
        return i >= end || t_[i] == '#' || t_[i] == '\n' || t_[i] == '\r';
    }

    /// Back up from the start of a line over empty and comment lines: the position of the
    /// newline that ends the last line with content before `lineBegin`.
    std::size_t lastContentEnd(std::size_t lineBegin) const {
        std::size_t pos = lineBegin;
        while (pos > 0) {
            const std::size_t prev = lineStart(pos - 1);
            if (!isEmptyLine(prev, pos - 1))
                break;
            pos = prev;
        }
        return pos == 0 ? 0 : pos - 1;
    }

private:
    const std::string& t_;
};

std::size_t markOf(const YAML::Node& n) {
    return static_cast<std::size_t>(std::max(0, n.Mark().pos));
}

} // namespace

DictionaryText::DictionaryText(std::string text, std::string display)
    : text_(std::move(text)), display_(std::move(display)) {
    if (!text_.empty() && text_.back() != '\n')
        text_ += '\n';
    try {
        tree_ = YAML::Load(text_);
    } catch (const YAML::ParserException& e) {
        throw InputError(fmt::format("YAML syntax error: {}", e.msg),
                         InputLocation{display_, {}, e.mark.line + 1, e.mark.column + 1},
                         "fix the YAML syntax at that line first");
    }
}

std::vector<DictionaryText::Step> DictionaryText::resolve(const KeyPath& path) const {
    std::vector<Step> steps;
    YAML::Node node = tree_;
    bool inFlow = false;
    for (const std::string& key : path) {
        inFlow = inFlow || isFlow(node);
        Step s;
        s.parent = node;
        s.inFlow = inFlow;
        bool found = false;
        if (node.IsMap()) {
            std::size_t i = 0;
            for (const auto& kv : node) {
                if (kv.first.Scalar() == key) {
                    s.index = i;
                    s.hasKey = true;
                    s.key = kv.first;
                    s.value = kv.second;
                    found = true;
                    break;
                }
                ++i;
            }
        } else if (node.IsSequence() && isIndex(key) && std::stoul(key) < node.size()) {
            s.index = std::stoul(key);
            s.value = node[s.index];
            found = true;
        }
        if (!found)
            break;
        steps.push_back(s);
        node.reset(s.value); // rebind: operator= would overwrite the tree
    }
    return steps;
}

bool DictionaryText::has(const KeyPath& path) const {
    return resolve(path).size() == path.size();
}

std::size_t DictionaryText::entryEnd(const std::vector<Step>& steps, std::size_t depth) const {
    const Scanner scan(text_);
    for (;;) {
        const Step& st = steps[depth];
        if (st.index + 1 < st.parent.size()) {
            std::size_t next = 0;
            if (st.parent.IsMap()) {
                auto it = st.parent.begin();
                std::advance(it, static_cast<long>(st.index + 1));
                next = markOf(it->first);
            } else {
                next = markOf(st.parent[st.index + 1]);
            }
            return scan.lastContentEnd(scan.lineStart(next));
        }
        if (depth == 0)
            return scan.lastContentEnd(text_.size());
        --depth; // the last entry of its block ends with the block
    }
}

void DictionaryText::replaceRange(std::size_t begin, std::size_t end, const std::string& with,
                                  const YAML::Node& expected, const std::string& what) {
    std::string edited = text_;
    edited.replace(begin, end - begin, with);
    YAML::Node reparsed;
    bool ok = true;
    try {
        reparsed = YAML::Load(edited);
    } catch (const YAML::Exception&) {
        ok = false;
    }
    if (!ok || !sameTree(expected, reparsed))
        throw InputError(
            fmt::format("{} cannot be made in place: the edited file would {}", what,
                        ok ? "change other entries as well" : "not be valid YAML"),
            InputLocation{display_, {}, -1, -1},
            "edit the file by hand (the value may need quoting, e.g. --set '\"a: b\"'), or "
            "write the value on one line in flow style ([a, b], { k: v })");
    text_ = std::move(edited);
    tree_ = YAML::Load(text_);
}

void DictionaryText::set(const KeyPath& path, const std::string& valueYaml) {
    const auto steps = resolve(path);
    FVP_CHECK(!path.empty() && steps.size() == path.size(),
              InternalError("DictionaryText::set: the entry does not exist"));
    const YAML::Node value = parseValue(valueYaml, "--set");
    const std::string newText = valueText(valueYaml, value);
    const Scanner scan(text_);
    const Step& s = steps.back();

    std::size_t begin = 0, end = 0;
    std::string with = newText;
    const std::size_t valueStart =
        s.hasKey ? scan.skipBlanks(scan.afterColon(markOf(s.key), s.inFlow)) : markOf(s.value);
    const char first = valueStart < text_.size() ? text_[valueStart] : '\n';
    const bool emptyValue = s.value.IsNull() && (first == '\n' || first == '#' || first == ',' ||
                                                 first == '}' || first == '\r');
    if (emptyValue) {
        begin = end = scan.afterColon(markOf(s.key), s.inFlow);
        with = " " + newText;
    } else if ((s.value.IsMap() || s.value.IsSequence()) && isFlow(s.value)) {
        begin = markOf(s.value);
        end = scan.flowEnd(begin);
    } else if (s.value.IsMap() || s.value.IsSequence() || first == '|' || first == '>') {
        // A block: replaced from the key's colon (or the element's start) to its last line.
        if (s.hasKey) {
            begin = scan.afterColon(markOf(s.key), s.inFlow);
            with = " " + newText;
        } else {
            begin = markOf(s.value);
        }
        end = entryEnd(steps, steps.size() - 1);
    } else {
        begin = valueStart;
        end = scan.scalarEnd(begin, s.inFlow);
    }
    const YAML::Node expected =
        *changed(tree_, path, 0, [&] { return std::optional<YAML::Node>(copyTree(value)); });
    replaceRange(begin, end, with, expected, fmt::format("setting '{}'", joinKeyPath(path)));
}

void DictionaryText::add(const KeyPath& path, const std::string& valueYaml) {
    const auto steps = resolve(path);
    FVP_CHECK(!path.empty() && steps.size() < path.size(),
              InternalError("DictionaryText::add: the entry exists already"));
    const YAML::Node value = parseValue(valueYaml, "--add");
    const std::size_t k = steps.size(); // components found
    // The value of the new key path[k]: the rest of the path as nested flow maps.
    std::string entryValue = valueText(valueYaml, value);
    for (std::size_t i = path.size() - 1; i > k; --i)
        entryValue = fmt::format("{{ {}: {} }}", keyText(path[i]), entryValue);
    const std::string entry = fmt::format("{}: {}", keyText(path[k]), entryValue);
    const YAML::Node target = k == 0 ? tree_ : steps[k - 1].value;
    const Scanner scan(text_);
    const std::string where = k == 0 ? display_ : "'" + joinKeyPath(path, k) + "'";
    if (target.IsDefined() && !target.IsNull() && !target.IsMap())
        throw InputError(fmt::format("cannot add '{}' to {}: it is {}, not a block of entries",
                                     path[k], where,
                                     target.IsSequence() ? "a list" : "a single value"),
                         InputLocation{display_, joinKeyPath(path, k), target.Mark().line + 1,
                                       target.Mark().column + 1},
                         "give a key path into a block of 'key: value' entries");

    std::size_t at = 0;
    std::string insert;
    if (target.IsMap() && isFlow(target)) {
        const std::size_t close = scan.flowEnd(markOf(target)) - 1;
        std::size_t p = close;
        while (p > 0 && std::isspace(static_cast<unsigned char>(text_[p - 1])))
            --p;
        at = p;
        insert = (target.size() > 0 ? ", " : "") + entry;
    } else if (target.IsMap() && target.size() > 0) {
        const auto firstKey = target.begin()->first;
        const std::string indent(static_cast<std::size_t>(firstKey.Mark().column), ' ');
        if (k == 0) {
            at = text_.size();
            insert = indent + entry + "\n";
        } else {
            // After the block's last line: where the entry holding it ends.
            const std::size_t end = entryEnd(steps, k - 1);
            at = end;
            insert = "\n" + indent + entry;
        }
    } else if (k == 0) {
        // An empty file (or one with comments only).
        at = text_.size();
        insert = entry + "\n";
    } else {
        // `key:` with no value, or an empty flow map `{}` handled above.
        const Step& st = steps[k - 1];
        if (!st.hasKey)
            throw InputError(
                fmt::format("cannot add '{}' to the empty list element {}", path[k], where),
                InputLocation{display_, joinKeyPath(path, k), -1, -1},
                "set the element with --set '{ key: value }'");
        at = scan.afterColon(markOf(st.key), st.inFlow);
        if (st.inFlow)
            insert = " { " + entry + " }";
        else
            insert =
                "\n" + std::string(static_cast<std::size_t>(st.key.Mark().column) + 2, ' ') + entry;
    }
    const YAML::Node expected =
        *changed(tree_, path, 0, [&] { return std::optional<YAML::Node>(copyTree(value)); });
    replaceRange(at, at, insert, expected, fmt::format("adding '{}'", joinKeyPath(path)));
}

void DictionaryText::remove(const KeyPath& path) {
    const auto steps = resolve(path);
    FVP_CHECK(!path.empty() && steps.size() == path.size(),
              InternalError("DictionaryText::remove: the entry does not exist"));
    const Scanner scan(text_);
    const Step& s = steps.back();
    const std::size_t entryBegin = s.hasKey ? markOf(s.key) : markOf(s.value);
    std::size_t begin = 0, end = 0;
    if (s.inFlow) {
        // From the entry to the next one (or from the previous comma to the entry's end).
        const bool last = s.index + 1 >= s.parent.size();
        std::size_t valueEnd = 0;
        const YAML::Node& v = s.value;
        if ((v.IsMap() || v.IsSequence()) && isFlow(v))
            valueEnd = scan.flowEnd(markOf(v));
        else if (v.IsNull())
            valueEnd = s.hasKey ? scan.afterColon(markOf(s.key), true) : entryBegin;
        else
            valueEnd = scan.scalarEnd(markOf(v), true);
        if (!last) {
            begin = entryBegin;
            if (s.parent.IsMap()) {
                auto it = s.parent.begin();
                std::advance(it, static_cast<long>(s.index + 1));
                end = markOf(it->first);
            } else {
                end = markOf(s.parent[s.index + 1]);
            }
        } else {
            end = valueEnd;
            begin = entryBegin;
            std::size_t p = entryBegin;
            while (p > 0 && std::isspace(static_cast<unsigned char>(text_[p - 1])))
                --p;
            if (p > 0 && text_[p - 1] == ',')
                begin = p - 1;
        }
    } else {
        // Whole lines: from the entry's line to its last line.
        const std::size_t lineEnd = entryEnd(steps, steps.size() - 1);
        begin = scan.lineStart(entryBegin);
        end = std::min(lineEnd + 1, text_.size());
        if (s.hasKey && scan.skipBlanks(begin) < entryBegin) {
            // The first key of a list element (`- key: v`): the "- " stays, the element's next
            // key moves up to it.
            begin = entryBegin;
            end = lineEnd;
            if (s.index + 1 < s.parent.size() && s.parent.IsMap()) {
                auto it = s.parent.begin();
                std::advance(it, static_cast<long>(s.index + 1));
                end = markOf(it->first);
            }
        } else if (s.parent.size() == 1 && steps.size() > 1 && steps[steps.size() - 2].hasKey) {
            // The only entry of a block: the block becomes an empty one.
            const Step& holder = steps[steps.size() - 2];
            begin = scan.afterColon(markOf(holder.key), holder.inFlow);
            end = std::min(lineEnd, text_.size());
            const YAML::Node expected =
                *changed(tree_, path, 0, [] { return std::optional<YAML::Node>(); });
            replaceRange(begin, end, s.parent.IsMap() ? " {}" : " []", expected,
                         fmt::format("removing '{}'", joinKeyPath(path)));
            return;
        }
    }
    const YAML::Node expected =
        *changed(tree_, path, 0, [] { return std::optional<YAML::Node>(); });
    replaceRange(begin, end, "", expected, fmt::format("removing '{}'", joinKeyPath(path)));
}

} // namespace fvp
