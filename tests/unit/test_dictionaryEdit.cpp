// DictionaryText (fvpDictionary --set/--add/--remove): edits keep every other byte of the file
// (comments, layout, flow/block style), and an edit that would change other entries is refused.
#include "libcore/config/DictionaryEdit.hpp"
#include "libcore/error/Error.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace fvp;

namespace {

const std::string sample = R"(# Run control
solver: fvpFlow           # the module
endTime: 1.0              # s

functions:
  vtk:
    type: vtkWrite        # output
    writeInterval: 0.01
  # the centroid
  centroid: { type: bodyCentroid, writeInterval: 2 }
gravity: [0, -9.81]
list:
  - a
  - b: 1
    c: 2
empty:
last: "quoted"   # trailing
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
}

std::string setTo(const std::string& path, const std::string& value) {
    DictionaryText t(sample, "controlDict.yaml");
    t.set(splitKeyPath(path), value);
    return t.text();
}
std::string added(const std::string& path, const std::string& value) {
    DictionaryText t(sample, "controlDict.yaml");
    t.add(splitKeyPath(path), value);
    return t.text();
}
std::string removed(const std::string& path) {
    DictionaryText t(sample, "controlDict.yaml");
    t.remove(splitKeyPath(path));
    return t.text();
}

} // namespace

TEST(DictionaryEdit, KeyPaths) {
    EXPECT_EQ(splitKeyPath("functions/centroid/writeInterval"),
              (KeyPath{"functions", "centroid", "writeInterval"}));
    EXPECT_EQ(splitKeyPath("/a//b/"), (KeyPath{"a", "b"}));
    EXPECT_EQ(joinKeyPath({"a", "b", "c"}, 2), "a/b");
    DictionaryText t(sample, "x");
    EXPECT_TRUE(t.has({"functions", "centroid", "writeInterval"}));
    EXPECT_TRUE(t.has({"list", "1", "c"}));
    EXPECT_FALSE(t.has({"list", "2"}));
    EXPECT_FALSE(t.has({"functions", "probe"}));
}

TEST(DictionaryEdit, SetKeepsCommentsAndLayout) {
    EXPECT_EQ(setTo("endTime", "0.05"), replaced(sample, "endTime: 1.0 ", "endTime: 0.05 "));
    EXPECT_EQ(setTo("solver", "fvpDemFlow"), replaced(sample, "fvpFlow", "fvpDemFlow"));
    EXPECT_EQ(setTo("functions/centroid/writeInterval", "5"),
              replaced(sample, "writeInterval: 2 }", "writeInterval: 5 }"));
    EXPECT_EQ(setTo("gravity/1", "-1"), replaced(sample, "[0, -9.81]", "[0, -1]"));
    EXPECT_EQ(setTo("gravity", "[1, 2]"), replaced(sample, "[0, -9.81]", "[1, 2]"));
    EXPECT_EQ(setTo("list/1/c", "3"), replaced(sample, "c: 2", "c: 3"));
    EXPECT_EQ(setTo("empty", "3"), replaced(sample, "empty:", "empty: 3"));
    EXPECT_EQ(setTo("last", "'a b'"), replaced(sample, "\"quoted\"", "'a b'"));
    // A block replaced by a flow value: the block's lines go, the next entry's comment stays.
    EXPECT_EQ(setTo("functions/vtk", "{ type: x }"),
              replaced(sample, "vtk:\n    type: vtkWrite        # output\n    writeInterval: 0.01",
                       "vtk: { type: x }"));
}

TEST(DictionaryEdit, Add) {
    EXPECT_EQ(
        added("functions/vtk/enabled", "false"),
        replaced(sample, "writeInterval: 0.01\n", "writeInterval: 0.01\n    enabled: false\n"));
    EXPECT_EQ(added("functions/centroid/enabled", "false"),
              replaced(sample, "writeInterval: 2 }", "writeInterval: 2, enabled: false }"));
    EXPECT_EQ(added("newKey", "1"), sample + "newKey: 1\n");
    EXPECT_EQ(added("functions/probe/type", "pressureProbes"),
              replaced(sample, "writeInterval: 2 }\n",
                       "writeInterval: 2 }\n  probe: { type: pressureProbes }\n"));
    EXPECT_EQ(added("empty/x", "1"), replaced(sample, "empty:\n", "empty:\n  x: 1\n"));
    EXPECT_EQ(added("list/1/d", "4"), replaced(sample, "c: 2\n", "c: 2\n    d: 4\n"));
    DictionaryText t(sample, "x");
    EXPECT_THROW(t.add({"endTime", "x"}, "1"), InputError); // a single value has no entries
    DictionaryText empty("# only a comment\n", "x");
    empty.add({"a"}, "1");
    EXPECT_EQ(empty.text(), "# only a comment\na: 1\n");
}

TEST(DictionaryEdit, Remove) {
    EXPECT_EQ(removed("endTime"), replaced(sample, "endTime: 1.0              # s\n", ""));
    EXPECT_EQ(removed("functions/vtk/type"),
              replaced(sample, "    type: vtkWrite        # output\n", ""));
    EXPECT_EQ(removed("functions/vtk"),
              replaced(sample,
                       "  vtk:\n    type: vtkWrite        # output\n    writeInterval: 0.01\n",
                       ""));
    EXPECT_EQ(removed("functions/centroid/type"), replaced(sample, "type: bodyCentroid, ", ""));
    EXPECT_EQ(removed("functions/centroid/writeInterval"),
              replaced(sample, ", writeInterval: 2", ""));
    EXPECT_EQ(removed("gravity/0"), replaced(sample, "[0, -9.81]", "[-9.81]"));
    EXPECT_EQ(removed("list/0"), replaced(sample, "  - a\n", ""));
    EXPECT_EQ(removed("list/1/b"), replaced(sample, "b: 1\n    c: 2", "c: 2"));
    EXPECT_EQ(removed("last"), replaced(sample, "last: \"quoted\"   # trailing\n", ""));
    DictionaryText t("a:\n  b: 1\nc: 2\n", "x");
    t.remove({"a", "b"});
    EXPECT_EQ(t.text(), "a: {}\nc: 2\n");
}

TEST(DictionaryEdit, RefusesEditsThatChangeOtherEntries) {
    DictionaryText t(sample, "x");
    // Unquoted, ", b" would start a new list element in the flow list.
    EXPECT_THROW(t.set({"gravity", "0"}, "a, b"), InputError);
    EXPECT_THROW(t.set({"endTime"}, "[1, 2"), InputError); // not YAML
    EXPECT_EQ(t.text(), sample);
    EXPECT_THROW(DictionaryText("a: [1, 2\n", "x"), InputError);
}
