// Dictionary: YAML parsing, locations (file, key path, line:column), typed conversions and their
// error messages, includes (deep merge, lists, nested, <etc>/, refusal outside the roots, cycles).
#include "libcore/config/Dictionary.hpp"
#include "libcore/error/Error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace fvp;

namespace {

Dictionary parse(const std::string& text, const IncludeRoots& roots = {}) {
    return Dictionary::fromString(text, "test.yaml", roots);
}

/// Run `f`, expect an InputError and return it (fails the test when nothing or something else
/// is thrown).
std::optional<InputError> inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected an InputError, got: " << e.what();
        return std::nullopt;
    }
    ADD_FAILURE() << "expected an InputError, nothing was thrown";
    return std::nullopt;
}

#define EXPECT_CONTAINS(haystack, needle)                                                          \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                               \
        << "'" << (needle) << "' not found in:\n"                                                  \
        << (haystack)

/// A fresh case directory and a sibling "outside" directory, removed afterwards.
class DictionaryFiles : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::temp_directory_path() /
                ("openfvp_dict_" + std::string(info->name()) + "_" + std::to_string(::getpid()) +
                 "_" + std::to_string(counter++));
        fs::remove_all(root_);
        fs::create_directories(root_ / "case" / "system");
        fs::create_directories(root_ / "outside");
        fs::create_directories(root_ / "etc");
        const char* old = std::getenv("OPENFVP_ETC");
        if (old)
            oldEtc_ = old;
    }
    void TearDown() override {
        if (oldEtc_)
            ::setenv("OPENFVP_ETC", oldEtc_->c_str(), 1);
        else
            ::unsetenv("OPENFVP_ETC");
        std::error_code ec;
        fs::remove_all(root_, ec);
    }

    fs::path caseDir() const { return root_ / "case"; }
    fs::path outsideDir() const { return root_ / "outside"; }
    fs::path etcDir() const { return root_ / "etc"; }
    IncludeRoots roots() const { return IncludeRoots{caseDir(), {}}; }

    static void write(const fs::path& p, const std::string& text) {
        fs::create_directories(p.parent_path());
        std::ofstream out(p, std::ios::binary | std::ios::trunc);
        out << text;
    }
    /// Write `text` as case/system/<name> and parse it from file.
    Dictionary load(const std::string& name, const std::string& text) const {
        write(caseDir() / "system" / name, text);
        return Dictionary::fromFile(caseDir() / "system" / name, roots());
    }

private:
    fs::path root_;
    std::optional<std::string> oldEtc_;
};

} // namespace

// -- parsing and structure ------------------------------------------------------------------------

TEST(DictionaryParse, FromStringScalarsListsAndBlocks) {
    const Dictionary d = parse("a: 1.5\n"
                               "name: hello\n"
                               "list: [1, 2, 3]\n"
                               "block:\n"
                               "  x: 1\n"
                               "  y: two\n"
                               "empty:\n");
    EXPECT_TRUE(d.isMap());
    EXPECT_EQ(d.size(), 5u);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "name", "list", "block", "empty"}));
    EXPECT_TRUE(d.has("a"));
    EXPECT_FALSE(d.has("b"));
    EXPECT_TRUE(d.at("a").isScalar());
    EXPECT_TRUE(d.at("list").isSequence());
    EXPECT_EQ(d.at("list").size(), 3u);
    EXPECT_TRUE(d.at("block").isMap());
    EXPECT_EQ(d.at("block").size(), 2u);
    EXPECT_TRUE(d.at("empty").isNull());
    EXPECT_EQ(d.get<double>("a"), 1.5);
    EXPECT_EQ(d.get<std::string>("name"), "hello");
    EXPECT_EQ(d.at("block").get<std::string>("y"), "two");
    EXPECT_EQ(d.at("name").scalarText(), "hello");
    EXPECT_EQ(d.file(), "test.yaml");
    EXPECT_EQ(d.keyPath(), "");
}

TEST(DictionaryParse, GetOrAndOptional) {
    const Dictionary d = parse("a: 2\nblock: {x: 1}\n");
    EXPECT_EQ(d.getOr<double>("a", 7.0), 2.0);
    EXPECT_EQ(d.getOr<double>("missing", 7.0), 7.0);
    const Dictionary absent = d.optional("nothing");
    EXPECT_TRUE(absent.isMap());
    EXPECT_TRUE(absent.isNull());
    EXPECT_EQ(absent.size(), 0u);
    EXPECT_EQ(absent.keyPath(), "nothing");
    EXPECT_EQ(absent.file(), "test.yaml");
    EXPECT_EQ(d.optional("block").get<Label>("x"), 1);
    // A missing entry of an absent optional block names the full key path.
    auto e = inputErrorOf([&] { (void)absent.at("x"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().keyPath, "nothing.x");
    EXPECT_EQ(e->location().file, "test.yaml");
}

TEST(DictionaryParse, EmptyTextIsAnEmptyMap) {
    for (const char* text : {"", "# only a comment\n", "\n\n"}) {
        const Dictionary d = parse(text);
        EXPECT_TRUE(d.isMap()) << text;
        EXPECT_EQ(d.size(), 0u) << text;
        EXPECT_TRUE(d.keys().empty()) << text;
    }
}

TEST(DictionaryParse, DefaultConstructedIsEmptyMap) {
    const Dictionary d;
    EXPECT_TRUE(d.isMap());
    EXPECT_FALSE(d.has("x"));
    EXPECT_EQ(d.size(), 0u);
    EXPECT_EQ(d.merged().size(), 0u);
}

TEST(DictionaryParse, SyntaxErrorReportsLineAndColumn) {
    auto e = inputErrorOf([] { (void)parse("a: 1\nb: [1, 2\nc: 3\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "YAML syntax error");
    EXPECT_EQ(e->location().file, "test.yaml");
    EXPECT_EQ(e->location().line, 3);
    EXPECT_EQ(e->location().column, 2);
    EXPECT_CONTAINS(e->what(), "test.yaml:3:2");

    auto e2 = inputErrorOf([] { (void)parse("a: 1\n  b: 2\n"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->location().line, 2);
    EXPECT_EQ(e2->location().column, 4);
}

TEST(DictionaryParse, MergedEchoesTheInput) {
    const Dictionary d = parse("a: 1\nb: {c: [1, 2]}\n");
    const YAML::Node m = d.merged();
    EXPECT_EQ(m["a"].as<int>(), 1);
    EXPECT_EQ(m["b"]["c"][1].as<int>(), 2);
}

TEST(DictionaryParse, DuplicateKeyIsAnError) {
    auto e = inputErrorOf([] { (void)parse("a: 1\nb: 2\na: 3\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "'a'");
    EXPECT_EQ(e->location().file, "test.yaml");
    EXPECT_EQ(e->location().line, 3);
    EXPECT_EQ(e->location().keyPath, "a");
    auto nested = inputErrorOf([] { (void)parse("b:\n  c: 1\n  c: 2\n"); });
    ASSERT_TRUE(nested);
    EXPECT_EQ(nested->location().keyPath, "b.c");
    EXPECT_EQ(nested->location().line, 3);
    // The same key in different blocks is fine.
    EXPECT_NO_THROW((void)parse("a: {x: 1}\nb: {x: 2}\n"));
}

TEST(DictionaryParse, AliasesStillWork) {
    const Dictionary d = parse("a: &v [1, 2]\nb: *v\nc: &m {x: 3}\nd: *m\n");
    EXPECT_EQ(d.get<std::vector<double>>("b"), (std::vector<double>{1, 2}));
    EXPECT_EQ(d.at("d").get<Label>("x"), 3);
}

// Nine lines of aliases of aliases stand for 10^9 entries: the duplicate-key walk over them never
// finished (fuzzDictionary timed out on tests/fuzz/regressions/fuzzDictionary/
// timeout-aliasesOfAliases.yaml). Now refused after a million entries.
TEST(DictionaryParse, AliasesThatMultiplyAreRefused) {
    std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int level = 1; level < 9; ++level) {
        const std::string ref = "*l" + std::to_string(level - 1);
        text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k)
            text += (k ? ", " : "") + ref;
        text += "]\n";
    }
    auto e = inputErrorOf([&] { (void)parse(text); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "expands to more than 1000000 entries");
    EXPECT_EQ(e->location().file, "test.yaml");
    EXPECT_CONTAINS(e->hint(), "aliases");
}

TEST(DictionaryParse, AnAliasInsideItsOwnAnchorIsRefused) {
    // fuzzDictionary: `*l1` inside the block of `&l1` makes the node graph a cycle, and the
    // walk over the entries overflowed the stack.
    for (const char* text :
         {"a: &a [x, *a]\n", "a: &a {b: *a}\n", "l0: &l0 [x, x]\nl1: &l1 [*l0, *l0, *l1, *l0]\n"}) {
        auto e = inputErrorOf([&] { (void)parse(text); });
        ASSERT_TRUE(e) << text;
        EXPECT_CONTAINS(e->message(), "nests deeper than 200 levels");
        EXPECT_EQ(e->location().file, "test.yaml");
        EXPECT_CONTAINS(e->hint(), "refers to itself");
    }
}

// -- locations ------------------------------------------------------------------------------------

TEST(DictionaryLocation, KeysHaveOneBasedLineAndColumn) {
    const Dictionary d = parse("a: 1\n"
                               "b:\n"
                               "  c: 2\n"
                               "  d:\n"
                               "    e: 3\n");
    InputLocation la = d.locationOf("a");
    EXPECT_EQ(la.line, 1);
    EXPECT_EQ(la.column, 1);
    EXPECT_EQ(la.keyPath, "a");
    EXPECT_EQ(la.file, "test.yaml");
    InputLocation lc = d.at("b").locationOf("c");
    EXPECT_EQ(lc.line, 3);
    EXPECT_EQ(lc.column, 3);
    EXPECT_EQ(lc.keyPath, "b.c");
    const Dictionary e = d.at("b").at("d").at("e");
    EXPECT_EQ(e.keyPath(), "b.d.e");
    EXPECT_EQ(e.location().line, 5);
    EXPECT_EQ(e.location().column, 8);                      // the value
    EXPECT_EQ(d.at("b").at("d").locationOf("e").column, 5); // the key
    EXPECT_EQ(d.childPath("z"), "z");
    EXPECT_EQ(d.at("b").childPath("z"), "b.z");
}

TEST(DictionaryLocation, ErrorAtNamesFileLineColumnAndKeyPath) {
    const Dictionary d = parse("top:\n  mid:\n    leaf: 3\n");
    const InputError e = d.at("top").at("mid").errorAt("leaf", "bad leaf", "fix it");
    EXPECT_EQ(e.message(), "bad leaf");
    EXPECT_EQ(e.hint(), "fix it");
    EXPECT_EQ(e.where(), "test.yaml:3:5 (key 'top.mid.leaf')");
    EXPECT_EQ(std::string(e.what()), "test.yaml:3:5 (key 'top.mid.leaf'): bad leaf");
    EXPECT_EQ(e.exitCode(), 2);
}

TEST(DictionaryLocation, SequenceElementsHaveIndexedPaths) {
    const Dictionary d = parse("a:\n"
                               "  - 10\n"
                               "  - 20\n"
                               "  - {b: x, c: [5, 6]}\n");
    const Dictionary a2 = d.at("a").element(2);
    EXPECT_EQ(a2.keyPath(), "a[2]");
    EXPECT_EQ(a2.at("b").keyPath(), "a[2].b");
    EXPECT_EQ(a2.at("c").element(1).keyPath(), "a[2].c[1]");
    EXPECT_EQ(d.at("a").element(1).location().line, 3);
    EXPECT_EQ(d.at("a").element(1).location().column, 5);
    auto e = inputErrorOf([&] { (void)a2.get<double>("b"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().keyPath, "a[2].b");
    EXPECT_EQ(e->location().line, 4);
    auto out = inputErrorOf([&] { (void)d.at("a").element(3); });
    ASSERT_TRUE(out);
    EXPECT_CONTAINS(out->message(), "at least 4 elements");
    auto notList = inputErrorOf([&] { (void)a2.element(0); });
    ASSERT_TRUE(notList);
}

TEST(DictionaryLocation, MissingEntryNamesKeyAndSuggests) {
    const Dictionary d = parse("block:\n  stiffness: 1\n  damping: 2\n");
    auto e = inputErrorOf([&] { (void)d.at("block").at("stifness"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "missing required entry 'stifness'");
    EXPECT_EQ(e->location().keyPath, "block.stifness");
    EXPECT_EQ(e->location().line, 2); // the block's position
    EXPECT_CONTAINS(e->hint(), "add 'stifness: ...'");
    EXPECT_CONTAINS(e->hint(), "Did you mean 'stiffness'?");
    auto e2 = inputErrorOf([&] { (void)d.at("completelyDifferent"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->hint().find("Did you mean"), std::string::npos);
}

TEST(DictionaryLocation, AtOnNonMapExplains) {
    const Dictionary d = parse("s: 3\nl: [1]\n");
    auto e = inputErrorOf([&] { (void)d.at("s").at("x"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "found a single value");
    EXPECT_EQ(e->location().keyPath, "s");
    auto e2 = inputErrorOf([&] { (void)d.at("l").at("x"); });
    ASSERT_TRUE(e2);
    EXPECT_CONTAINS(e2->message(), "found a list");
}

// -- conversions ----------------------------------------------------------------------------------

TEST(DictionaryConvert, Reals) {
    const Dictionary d = parse("a: 1.5\nb: -2e-3\nc: 7\nd: +4.25\ne: .inf\nf: -.inf\n"
                               "g: '3.5'\nh: 1E6\n");
    EXPECT_EQ(d.get<double>("a"), 1.5);
    EXPECT_EQ(d.get<double>("b"), -2e-3);
    EXPECT_EQ(d.get<double>("c"), 7.0);
    EXPECT_EQ(d.get<double>("d"), 4.25);
    EXPECT_EQ(d.get<double>("e"), std::numeric_limits<double>::infinity());
    EXPECT_EQ(d.get<double>("f"), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(d.get<double>("g"), 3.5);
    EXPECT_EQ(d.get<double>("h"), 1e6);
}

TEST(DictionaryConvert, RealErrors) {
    const Dictionary d = parse("a: abc\nb: 1.5x\nc: .nan\nd: [1]\ne: {x: 1}\nf:\ng: ''\nh: 1,5\n");
    struct Case {
        const char* key;
        const char* found;
    };
    for (const Case& c : {Case{"a", "'abc'"}, Case{"b", "'1.5x'"}, Case{"c", "'.nan'"},
                          Case{"d", "a list"}, Case{"e", "a block of entries"},
                          Case{"f", "nothing"}, Case{"g", "''"}, Case{"h", "'1,5'"}}) {
        auto e = inputErrorOf([&] { (void)d.get<double>(c.key); });
        ASSERT_TRUE(e) << c.key;
        EXPECT_EQ(e->message(), std::string("expected a real number, found ") + c.found);
        EXPECT_EQ(e->location().keyPath, c.key);
        EXPECT_EQ(e->location().file, "test.yaml");
        EXPECT_CONTAINS(e->hint(), std::string("for '") + c.key + "'");
    }
    // The error points at the value.
    auto e = inputErrorOf([&] { (void)d.get<double>("a"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().line, 1);
    EXPECT_EQ(e->location().column, 4);
    auto nan = inputErrorOf([] { (void)parse("x: nan\n").get<double>("x"); });
    ASSERT_TRUE(nan);
}

TEST(DictionaryConvert, DoubleSignIsRejected) {
    const Dictionary d = parse("x: +-5\n");
    auto e = inputErrorOf([&] { (void)d.get<double>("x"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected a real number, found '+-5'");
    auto e2 = inputErrorOf([&] { (void)d.get<Label>("x"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->message(), "expected an integer, found '+-5'");
}

TEST(DictionaryConvert, Integers) {
    const Dictionary d =
        parse("a: 42\nb: -7\nc: 1e6\nd: 2.5e3\ne: +12\nf: 1.0\ng: 9223372036854775807\n"
              "h: -1e6\n");
    EXPECT_EQ(d.get<Label>("a"), 42);
    EXPECT_EQ(d.get<Label>("b"), -7);
    EXPECT_EQ(d.get<Label>("c"), 1000000);
    EXPECT_EQ(d.get<Label>("d"), 2500);
    EXPECT_EQ(d.get<Label>("e"), 12);
    EXPECT_EQ(d.get<Label>("f"), 1);
    EXPECT_EQ(d.get<Label>("g"), std::numeric_limits<Label>::max());
    EXPECT_EQ(d.get<Label>("h"), -1000000);
    EXPECT_EQ(d.get<int>("c"), 1000000);
    EXPECT_EQ(d.get<int>("b"), -7);
}

TEST(DictionaryConvert, IntegerErrors) {
    const Dictionary d = parse("a: 2.5\nb: 1e-3\nc: x\nd: 1e20\ne: 9223372036854775808\n"
                               "f: [1]\ng: .inf\n");
    for (const char* k : {"a", "b", "c", "d", "e", "g"}) {
        auto e = inputErrorOf([&] { (void)d.get<Label>(k); });
        ASSERT_TRUE(e) << k;
        EXPECT_EQ(e->message(), "expected an integer, found '" + d.at(k).scalarText() + "'");
        EXPECT_EQ(e->location().keyPath, k);
    }
    auto e = inputErrorOf([&] { (void)d.get<Label>("f"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected an integer, found a list");
    const Dictionary big = parse("n: 3000000000\nm: -3000000000\n");
    EXPECT_EQ(big.get<Label>("n"), 3000000000);
    for (const char* k : {"n", "m"}) {
        auto eb = inputErrorOf([&] { (void)big.get<int>(k); });
        ASSERT_TRUE(eb) << k;
        EXPECT_CONTAINS(eb->message(), "expected an integer of moderate size, found '");
    }
}

TEST(DictionaryConvert, BoolWords) {
    const Dictionary d = parse("a: true\nb: yes\nc: on\nd: True\ne: YES\nf: On\n"
                               "g: false\nh: no\ni: off\nj: FALSE\nk: No\nl: OFF\n");
    for (const char* k : {"a", "b", "c", "d", "e", "f"})
        EXPECT_TRUE(d.get<bool>(k)) << k;
    for (const char* k : {"g", "h", "i", "j", "k", "l"})
        EXPECT_FALSE(d.get<bool>(k)) << k;
    const Dictionary bad = parse("a: maybe\nb: 1\nc: [true]\nd:\n");
    struct Case {
        const char* key;
        const char* found;
    };
    for (const Case& c :
         {Case{"a", "'maybe'"}, Case{"b", "'1'"}, Case{"c", "a list"}, Case{"d", "nothing"}}) {
        auto e = inputErrorOf([&] { (void)bad.get<bool>(c.key); });
        ASSERT_TRUE(e) << c.key;
        EXPECT_EQ(e->message(), std::string("expected true or false, found ") + c.found);
    }
}

TEST(DictionaryConvert, Words) {
    const Dictionary d = parse("a: word\nb: 'two words'\nc: 12\nd: [x]\ne: {x: 1}\n");
    EXPECT_EQ(d.get<std::string>("a"), "word");
    EXPECT_EQ(d.get<std::string>("b"), "two words");
    EXPECT_EQ(d.get<std::string>("c"), "12");
    auto e = inputErrorOf([&] { (void)d.get<std::string>("d"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected a word, found a list");
    auto e2 = inputErrorOf([&] { (void)d.get<std::string>("e"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->message(), "expected a word, found a block of entries");
    auto e3 = inputErrorOf([&] { (void)d.at("d").scalarText(); });
    ASSERT_TRUE(e3);
    EXPECT_EQ(e3->message(), "expected a single value, found a list");
}

TEST(DictionaryConvert, Vectors) {
    static_assert(dim == 2, "the expected messages below are those of the 2D build");
    const Dictionary d = parse("g: [0, -9.81]\nthree: [1, 2, 3]\none: [1]\ns: 5\nbad: [1, x]\n"
                               "m: {x: 1}\n");
    const Vector g = d.get<Vector>("g");
    EXPECT_EQ(g.x(), 0.0);
    EXPECT_EQ(g.y(), -9.81);
    for (const char* k : {"three", "one", "m"}) {
        auto e = inputErrorOf([&] { (void)d.get<Vector>(k); });
        ASSERT_TRUE(e) << k;
        EXPECT_CONTAINS(e->message(), "expected a vector of 2 components, e.g. [0, -9.81], found");
        EXPECT_EQ(e->location().keyPath, k);
    }
    auto e = inputErrorOf([&] { (void)d.get<Vector>("s"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected a vector of 2 components, e.g. [0, -9.81], found '5'");
    auto eb = inputErrorOf([&] { (void)d.get<Vector>("bad"); });
    ASSERT_TRUE(eb);
    EXPECT_EQ(eb->message(), "expected a real number, found 'x'");
    EXPECT_EQ(eb->location().keyPath, "bad[1]");
}

TEST(DictionaryConvert, RealLists) {
    const Dictionary d = parse("a: [1, 2.5, -3e2]\nb: []\nc: 4\nd: [1, [2]]\ne: {x: 1}\n");
    EXPECT_EQ(d.get<std::vector<double>>("a"), (std::vector<double>{1, 2.5, -300}));
    EXPECT_TRUE(d.get<std::vector<double>>("b").empty());
    auto e = inputErrorOf([&] { (void)d.get<std::vector<double>>("c"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected a list of real numbers, e.g. [1, 2.5], found '4'");
    auto e2 = inputErrorOf([&] { (void)d.get<std::vector<double>>("d"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->message(), "expected a real number, found a list");
    EXPECT_EQ(e2->location().keyPath, "d[1]");
    auto e3 = inputErrorOf([&] { (void)d.get<std::vector<double>>("e"); });
    ASSERT_TRUE(e3);
    EXPECT_CONTAINS(e3->message(), "found a block of entries");
}

TEST(DictionaryConvert, WordLists) {
    const Dictionary d = parse("a: [x, y]\nb: single\nc: {k: v}\nd: [x, [y]]\n");
    EXPECT_EQ(d.get<std::vector<std::string>>("a"), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(d.get<std::vector<std::string>>("b"), (std::vector<std::string>{"single"}));
    auto e = inputErrorOf([&] { (void)d.get<std::vector<std::string>>("c"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->message(), "expected a list of words, e.g. [a, b], found a block of entries");
    auto e2 = inputErrorOf([&] { (void)d.get<std::vector<std::string>>("d"); });
    ASSERT_TRUE(e2);
    EXPECT_EQ(e2->location().keyPath, "d[1]");
}

TEST(DictionaryConvert, IncludeIsNotAnEntry) {
    const Dictionary d = parse("a: 1\n");
    EXPECT_FALSE(d.has("include"));
    auto e = inputErrorOf([&] { (void)d.at("include"); });
    ASSERT_TRUE(e);
}

// -- files and includes ---------------------------------------------------------------------------

TEST_F(DictionaryFiles, FromFileDisplaysPathRelativeToCase) {
    const Dictionary d = load("controlDict.yaml", "a: 1\nb:\n  c: x\n");
    EXPECT_EQ(d.file(), "system/controlDict.yaml");
    EXPECT_EQ(d.get<double>("a"), 1.0);
    auto e = inputErrorOf([&] { (void)d.at("b").get<double>("c"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().file, "system/controlDict.yaml");
    EXPECT_EQ(e->location().line, 3);
    EXPECT_EQ(e->location().column, 6);
    EXPECT_CONTAINS(e->what(), "system/controlDict.yaml:3:6 (key 'b.c')");
}

TEST_F(DictionaryFiles, EmptyFileIsEmptyMap) {
    const Dictionary d = load("empty.yaml", "");
    EXPECT_TRUE(d.isMap());
    EXPECT_EQ(d.size(), 0u);
    const Dictionary c = load("comments.yaml", "# nothing here\n");
    EXPECT_TRUE(c.isMap());
    EXPECT_EQ(c.size(), 0u);
}

TEST_F(DictionaryFiles, MissingFileAndDirectory) {
    auto e = inputErrorOf(
        [&] { (void)Dictionary::fromFile(caseDir() / "system" / "nope.yaml", roots()); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "does not exist");
    EXPECT_CONTAINS(e->message(), "nope.yaml");
    auto e2 = inputErrorOf([&] { (void)Dictionary::fromFile(caseDir() / "system", roots()); });
    ASSERT_TRUE(e2);
    EXPECT_CONTAINS(e2->message(), "is a directory");
}

TEST_F(DictionaryFiles, SyntaxErrorInFileReportsLineAndColumn) {
    auto e = inputErrorOf([&] { (void)load("broken.yaml", "a: 1\nb: {c: 1\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "YAML syntax error");
    EXPECT_EQ(e->location().file, "system/broken.yaml");
    EXPECT_EQ(e->location().line, 3);
    EXPECT_GT(e->location().column, 0);
}

TEST_F(DictionaryFiles, IncludeDeepMerge) {
    write(caseDir() / "system" / "base.yaml", "solver:\n"
                                              "  a: 1\n"
                                              "  b:\n"
                                              "    c: 2\n"
                                              "    d: 3\n"
                                              "list: [1, 2, 3]\n"
                                              "s: base\n"
                                              "onlyBase: 7\n"
                                              "mapVsScalar: {x: 1}\n"
                                              "scalarVsMap: 5\n");
    const Dictionary d = load("main.yaml", "include: base.yaml\n"
                                           "solver:\n"
                                           "  b:\n"
                                           "    c: 5\n"
                                           "  e: 6\n"
                                           "list: [9]\n"
                                           "s: local\n"
                                           "mapVsScalar: 2\n"
                                           "scalarVsMap: {y: 1}\n");
    EXPECT_EQ(d.get<Label>("onlyBase"), 7);
    EXPECT_EQ(d.get<std::string>("s"), "local");
    EXPECT_EQ(d.get<std::vector<double>>("list"), (std::vector<double>{9}));
    const Dictionary solver = d.at("solver");
    EXPECT_EQ(solver.get<Label>("a"), 1);
    EXPECT_EQ(solver.get<Label>("e"), 6);
    EXPECT_EQ(solver.at("b").get<Label>("c"), 5);
    EXPECT_EQ(solver.at("b").get<Label>("d"), 3);
    EXPECT_EQ(solver.at("b").size(), 2u);
    EXPECT_EQ(solver.size(), 3u);
    EXPECT_EQ(d.get<Label>("mapVsScalar"), 2);
    EXPECT_TRUE(d.at("scalarVsMap").isMap());
    EXPECT_EQ(d.at("scalarVsMap").keys(), (std::vector<std::string>{"y"}));
    // Included entries come first, "include" itself is not an entry.
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"solver", "list", "s", "onlyBase", "mapVsScalar",
                                                  "scalarVsMap"}));
    const YAML::Node m = d.merged();
    EXPECT_EQ(m["solver"]["b"]["d"].as<int>(), 3);
    EXPECT_EQ(m["solver"]["b"]["c"].as<int>(), 5);
    EXPECT_FALSE(m["include"]);
}

TEST_F(DictionaryFiles, IncludeListLaterOverridesEarlier) {
    write(caseDir() / "system" / "one.yaml", "x: 1\ny: 1\nz: 1\nblock: {p: 1, q: 1}\n");
    write(caseDir() / "system" / "two.yaml", "y: 2\nz: 2\nblock: {q: 2}\n");
    const Dictionary d = load("main.yaml", "include: [one.yaml, two.yaml]\nz: 3\n");
    EXPECT_EQ(d.get<Label>("x"), 1);
    EXPECT_EQ(d.get<Label>("y"), 2);
    EXPECT_EQ(d.get<Label>("z"), 3);
    EXPECT_EQ(d.at("block").get<Label>("p"), 1);
    EXPECT_EQ(d.at("block").get<Label>("q"), 2);
}

TEST_F(DictionaryFiles, IncludeChainAndSubdirectoryRelativeToIncludingFile) {
    write(caseDir() / "system" / "presets" / "a.yaml", "include: b.yaml\nfromA: 1\nboth: a\n");
    write(caseDir() / "system" / "presets" / "b.yaml", "fromB: 2\nboth: b\n");
    const Dictionary d = load("main.yaml", "include: presets/a.yaml\n");
    EXPECT_EQ(d.get<Label>("fromA"), 1);
    EXPECT_EQ(d.get<Label>("fromB"), 2);
    EXPECT_EQ(d.get<std::string>("both"), "a");
    EXPECT_EQ(d.at("fromB").file(), "system/presets/b.yaml");
}

TEST_F(DictionaryFiles, NestedIncludeInsideSubBlock) {
    write(caseDir() / "system" / "coeffs.yaml", "k: 10\nc: 0.5\ndeep: {u: 1, v: 2}\n");
    const Dictionary d = load("main.yaml", "model:\n"
                                           "  type: spring\n"
                                           "  spring:\n"
                                           "    include: coeffs.yaml\n"
                                           "    c: 0.7\n"
                                           "    deep: {v: 3}\n");
    const Dictionary spring = d.at("model").at("spring");
    EXPECT_EQ(spring.get<double>("k"), 10.0);
    EXPECT_EQ(spring.get<double>("c"), 0.7);
    EXPECT_EQ(spring.at("deep").get<Label>("u"), 1);
    EXPECT_EQ(spring.at("deep").get<Label>("v"), 3);
    EXPECT_FALSE(spring.has("include"));
    EXPECT_EQ(spring.keys(), (std::vector<std::string>{"k", "c", "deep"}));
    EXPECT_EQ(spring.at("k").keyPath(), "model.spring.k");
    EXPECT_EQ(spring.at("k").file(), "system/coeffs.yaml");
    EXPECT_EQ(d.at("model").get<std::string>("type"), "spring");
}

TEST_F(DictionaryFiles, NestedIncludeInIncludedFileIsRelativeToThatFile) {
    write(caseDir() / "system" / "presets" / "outer.yaml",
          "block:\n  include: inner.yaml\n  a: 1\n");
    write(caseDir() / "system" / "presets" / "inner.yaml", "a: 0\nb: 2\n");
    const Dictionary d = load("main.yaml", "include: presets/outer.yaml\nblock: {c: 3}\n");
    const Dictionary block = d.at("block");
    EXPECT_EQ(block.get<Label>("a"), 1);
    EXPECT_EQ(block.get<Label>("b"), 2);
    EXPECT_EQ(block.get<Label>("c"), 3);
    EXPECT_EQ(block.at("b").file(), "system/presets/inner.yaml");
    EXPECT_EQ(block.at("c").file(), "system/main.yaml");
}

TEST_F(DictionaryFiles, NestedIncludeInsideSequenceElement) {
    write(caseDir() / "system" / "elem.yaml", "k: 4\n");
    const Dictionary d = load("main.yaml", "items:\n  - {include: elem.yaml, j: 1}\n");
    const Dictionary e0 = d.at("items").element(0);
    EXPECT_EQ(e0.get<Label>("k"), 4);
    EXPECT_EQ(e0.get<Label>("j"), 1);
    EXPECT_EQ(e0.at("k").keyPath(), "items[0].k");
}

TEST_F(DictionaryFiles, ErrorLocationOfIncludedKeyNamesIncludedFile) {
    write(caseDir() / "system" / "base.yaml", "# preset\nalpha: notANumber\nblock:\n  beta: 1\n");
    const Dictionary d = load("main.yaml", "include: base.yaml\nblock:\n  gamma: 2\n");
    auto e = inputErrorOf([&] { (void)d.get<double>("alpha"); });
    ASSERT_TRUE(e);
    EXPECT_EQ(e->location().file, "system/base.yaml");
    EXPECT_EQ(e->location().line, 2);
    EXPECT_EQ(e->location().column, 8);
    EXPECT_EQ(e->location().keyPath, "alpha");
    const InputLocation lb = d.at("block").locationOf("beta");
    EXPECT_EQ(lb.file, "system/base.yaml");
    EXPECT_EQ(lb.line, 4);
    EXPECT_EQ(lb.column, 3);
    EXPECT_EQ(lb.keyPath, "block.beta");
    const InputLocation lg = d.at("block").locationOf("gamma");
    EXPECT_EQ(lg.file, "system/main.yaml");
    EXPECT_EQ(lg.line, 3);
    const InputError err = d.errorAt("alpha", "bad");
    EXPECT_CONTAINS(err.what(), "system/base.yaml:2:1 (key 'alpha')");
}

TEST_F(DictionaryFiles, EtcInclude) {
    write(etcDir() / "presets" / "water.yaml", "rho: 1000\nmu: 1e-3\n");
    ::setenv("OPENFVP_ETC", etcDir().c_str(), 1);
    EXPECT_EQ(etcDirectory(), etcDir());
    const IncludeRoots r{caseDir(), etcDirectory()};
    write(caseDir() / "constant" / "fluid.yaml", "include: <etc>/presets/water.yaml\nmu: 2e-3\n");
    const Dictionary d = Dictionary::fromFile(caseDir() / "constant" / "fluid.yaml", r);
    EXPECT_EQ(d.get<double>("rho"), 1000.0);
    EXPECT_EQ(d.get<double>("mu"), 2e-3);
    EXPECT_EQ(d.at("rho").file(), "<etc>/presets/water.yaml");
    EXPECT_EQ(d.file(), "constant/fluid.yaml");
    // From a string too.
    const Dictionary s = Dictionary::fromString("include: <etc>/presets/water.yaml\n", "cli", r);
    EXPECT_EQ(s.get<double>("mu"), 1e-3);
}

TEST_F(DictionaryFiles, EtcIncludeWithoutEtcDirectory) {
    auto e = inputErrorOf([&] { (void)load("main.yaml", "include: <etc>/x.yaml\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "no OpenFVP etc directory");
    EXPECT_CONTAINS(e->hint(), "OPENFVP_ETC");
}

TEST_F(DictionaryFiles, EtcIncludeCannotEscapeEtc) {
    write(outsideDir() / "secret.yaml", "a: 1\n");
    const IncludeRoots r{caseDir(), etcDir()};
    write(caseDir() / "system" / "main.yaml", "include: <etc>/../outside/secret.yaml\n");
    auto e =
        inputErrorOf([&] { (void)Dictionary::fromFile(caseDir() / "system" / "main.yaml", r); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "outside the case directory");
}

TEST_F(DictionaryFiles, IncludeOutsideCaseRefusedRelative) {
    write(outsideDir() / "other.yaml", "a: 1\n");
    auto e =
        inputErrorOf([&] { (void)load("main.yaml", "b: 2\ninclude: ../../outside/other.yaml\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "include '../../outside/other.yaml' resolves to");
    EXPECT_CONTAINS(e->message(), "outside the case directory and the OpenFVP etc directory");
    EXPECT_EQ(e->location().file, "system/main.yaml");
    EXPECT_EQ(e->location().keyPath, "include");
    EXPECT_EQ(e->location().line, 2);
    EXPECT_EQ(e->location().column, 10);
    EXPECT_CONTAINS(e->hint(), "<etc>/");
}

TEST_F(DictionaryFiles, IncludeOutsideCaseRefusedAbsolute) {
    write(outsideDir() / "other.yaml", "a: 1\n");
    const std::string abs = (outsideDir() / "other.yaml").string();
    auto e = inputErrorOf([&] { (void)load("main.yaml", "include: " + abs + "\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "outside the case directory");
    // An absolute path inside the case is fine.
    write(caseDir() / "system" / "in.yaml", "a: 3\n");
    const Dictionary d =
        load("main2.yaml", "include: " + (caseDir() / "system" / "in.yaml").string() + "\n");
    EXPECT_EQ(d.get<Label>("a"), 3);
}

TEST_F(DictionaryFiles, IncludeOutsideCaseRefusedThroughSymlink) {
    write(outsideDir() / "other.yaml", "a: 1\n");
    std::error_code ec;
    fs::create_symlink(outsideDir() / "other.yaml", caseDir() / "system" / "link.yaml", ec);
    if (ec)
        GTEST_SKIP() << "cannot create symlinks here";
    auto e = inputErrorOf([&] { (void)load("main.yaml", "include: link.yaml\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "outside the case directory");
}

TEST_F(DictionaryFiles, IncludeFromStringWithoutCaseIsRefused) {
    write(outsideDir() / "other.yaml", "a: 1\n");
    auto e = inputErrorOf([&] {
        (void)Dictionary::fromString("include: " + (outsideDir() / "other.yaml").string() + "\n",
                                     "cli");
    });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "outside the case directory");
}

TEST_F(DictionaryFiles, IncludeFromStringResolvesAgainstCase) {
    write(caseDir() / "system" / "x.yaml", "a: 5\n");
    const Dictionary d = Dictionary::fromString("include: system/x.yaml\nb: 1\n", "cli", roots());
    EXPECT_EQ(d.get<Label>("a"), 5);
    EXPECT_EQ(d.at("a").file(), "system/x.yaml");
    EXPECT_EQ(d.at("b").file(), "cli");
}

TEST_F(DictionaryFiles, IncludeCycleDetected) {
    write(caseDir() / "system" / "a.yaml", "include: b.yaml\nx: 1\n");
    write(caseDir() / "system" / "b.yaml", "include: a.yaml\ny: 1\n");
    auto e = inputErrorOf([&] { (void)load("main.yaml", "include: a.yaml\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "include cycle");
    EXPECT_CONTAINS(e->location().file, "system/");
    EXPECT_EQ(e->location().keyPath, "include");
    auto self = inputErrorOf([&] { (void)load("self.yaml", "include: self.yaml\n"); });
    ASSERT_TRUE(self);
    EXPECT_CONTAINS(self->message(), "include cycle");
}

TEST_F(DictionaryFiles, IncludeCycleInSubBlockDetected) {
    write(caseDir() / "system" / "c.yaml", "include: c.yaml\n");
    const Dictionary d = load("main.yaml", "block:\n  include: c.yaml\n");
    auto e = inputErrorOf([&] { (void)d.at("block"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "include cycle");
    EXPECT_EQ(e->location().keyPath, "block.include");
}

TEST_F(DictionaryFiles, MissingIncludeFile) {
    auto e = inputErrorOf([&] { (void)load("main.yaml", "a: 1\ninclude: missing.yaml\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "does not exist");
    EXPECT_CONTAINS(e->message(), "missing.yaml");
    EXPECT_EQ(e->location().file, "system/main.yaml");
    EXPECT_EQ(e->location().keyPath, "include");
    EXPECT_EQ(e->location().line, 2);
}

TEST_F(DictionaryFiles, BadIncludeEntries) {
    auto e = inputErrorOf([&] { (void)load("m1.yaml", "include: {a: 1}\n"); });
    ASSERT_TRUE(e);
    EXPECT_CONTAINS(e->message(), "must be a file name or a list of file names");
    auto e2 = inputErrorOf([&] { (void)load("m2.yaml", "include: [a.yaml, [b.yaml]]\n"); });
    ASSERT_TRUE(e2);
    EXPECT_CONTAINS(e2->message(), "'include' entries must be file names");
    write(caseDir() / "system" / "list.yaml", "- 1\n- 2\n");
    auto e3 = inputErrorOf([&] { (void)load("m3.yaml", "include: list.yaml\n"); });
    ASSERT_TRUE(e3);
    EXPECT_CONTAINS(e3->message(), "is not a mapping of keys");
    write(caseDir() / "system" / "broken.yaml", "a: [1\n");
    auto e4 = inputErrorOf([&] { (void)load("m4.yaml", "include: broken.yaml\n"); });
    ASSERT_TRUE(e4);
    EXPECT_CONTAINS(e4->message(), "YAML syntax error");
    EXPECT_EQ(e4->location().file, "system/broken.yaml");
    EXPECT_EQ(e4->location().line, 2);
}

TEST_F(DictionaryFiles, IncludeOfEmptyFileIsEmptyMap) {
    write(caseDir() / "system" / "empty.yaml", "# nothing yet\n");
    const Dictionary d = load("main.yaml", "include: empty.yaml\na: 1\n");
    EXPECT_EQ(d.get<Label>("a"), 1);
    EXPECT_EQ(d.size(), 1u);
}
