// DictionaryText: edits one entry of a YAML dictionary file in place — replace a value, add an
// entry, remove one — keeping every other byte of the file (comments, blank lines, indentation,
// quoting, flow or block style). The entry is found through the source positions (marks) of
// yaml-cpp; the edited text is parsed again and must give the intended tree exactly (the old
// tree with just that change), otherwise nothing is changed and an InputError says so. This is
// what fvpDictionary --set/--add/--remove uses; users' dictionaries are commented.
//
// Key paths are lists of components: map keys, or element indices (decimal numbers) of lists.
// Values are YAML text: a scalar (0.05, fvpFlow, "a b"), or a flow list or map ([0, -9.81],
// { type: vtkWrite }).
//
// Includes are not followed here: the text is one file. fvpDictionary decides with the merged
// Dictionary whether an entry lives in this file or comes from an included one.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace fvp {

using KeyPath = std::vector<std::string>;

/// "functions/centroid/writeInterval" -> {"functions", "centroid", "writeInterval"}; empty
/// components (a leading, trailing or doubled '/') are dropped.
KeyPath splitKeyPath(const std::string& path);
/// The components joined with '/'.
std::string joinKeyPath(const KeyPath& path, std::size_t count = static_cast<std::size_t>(-1));

class DictionaryText {
public:
    /// `display` is the file name shown in errors. Throws InputError for a YAML syntax error.
    DictionaryText(std::string text, std::string display);

    const std::string& text() const { return text_; }
    /// The parsed tree of the current text.
    const YAML::Node& tree() const { return tree_; }

    /// True when the entry exists in this text.
    bool has(const KeyPath& path) const;

    /// Replace the value of an existing entry.
    void set(const KeyPath& path, const std::string& valueYaml);
    /// Add an entry whose parent exists in this text and that does not exist yet. Missing
    /// intermediate maps are created: add({a, b, c}, "1") with only `a` present adds
    /// `b: { c: 1 }` to a.
    void add(const KeyPath& path, const std::string& valueYaml);
    /// Remove an existing entry (a map entry or a list element).
    void remove(const KeyPath& path);

private:
    struct Step; // one level of a resolved key path
    std::vector<Step> resolve(const KeyPath& path) const;
    /// Where the block entry steps[depth] ends: the newline of its last line with content
    /// (the next entry of its block, or of an enclosing one, begins after it).
    std::size_t entryEnd(const std::vector<Step>& steps, std::size_t depth) const;
    void replaceRange(std::size_t begin, std::size_t end, const std::string& with,
                      const YAML::Node& expected, const std::string& what);

    std::string text_;
    std::string display_;
    YAML::Node tree_;
};

} // namespace fvp
