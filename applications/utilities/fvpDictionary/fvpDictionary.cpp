// fvpDictionary: reads and edits the entries of a case's YAML dictionaries by key path, like
// OpenFOAM's foamDictionary (scripts use it: etc/RunFunctions, the tutorials' Allrun).
//
//   fvpDictionary system/controlDict.yaml                       the whole dictionary
//   fvpDictionary system/controlDict.yaml endTime               one value (a block: its YAML)
//   fvpDictionary system/controlDict.yaml functions --keys      the keys of a block
//   fvpDictionary system/controlDict.yaml endTime --set 0.05    replace a value
//   fvpDictionary system/controlDict.yaml functions/vtk/enabled --add false
//   fvpDictionary system/controlDict.yaml functions/vtk --remove
//
// Key paths separate keys with '/'; list elements are numbered from 0 (libs/0). Reading sees
// the dictionary as the solvers do, includes merged (libcore/config/Dictionary.hpp); editing
// changes only the file given, in place: comments and layout stay, the result is parsed again
// and must differ only in that entry, and the file is replaced atomically (a temporary file
// renamed over it). An entry that comes from an included file is not edited there: --add
// overrides it in the file given.
#include "AppMain.hpp"

#include "libcore/config/Dictionary.hpp"
#include "libcore/config/DictionaryEdit.hpp"
#include "libcore/util/Strings.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

bool isIndex(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

/// The case a dictionary belongs to (includes may not leave it): the parent of system/ or
/// constant/, else the file's directory.
fs::path caseOf(const fs::path& file) {
    const fs::path dir = fs::absolute(file).lexically_normal().parent_path();
    const std::string name = dir.filename().string();
    return name == "system" || name == "constant" ? dir.parent_path() : dir;
}

/// The merged entry at `path`, or the deepest entry that exists (and how many components were
/// found).
std::pair<fvp::Dictionary, std::size_t> lookup(const fvp::Dictionary& root,
                                               const fvp::KeyPath& path) {
    fvp::Dictionary d = root;
    for (std::size_t k = 0; k < path.size(); ++k) {
        const std::string& key = path[k];
        if (d.isMap() && d.has(key))
            d = d.at(key);
        else if (d.isSequence() && isIndex(key) && std::stoul(key) < d.size())
            d = d.element(std::stoul(key));
        else
            return {d, k};
    }
    return {d, path.size()};
}

/// What exists where a key path stops: its keys, or the range of its indices.
std::vector<std::string> entriesOf(const fvp::Dictionary& d) {
    if (d.isSequence()) {
        std::vector<std::string> out;
        for (std::size_t i = 0; i < d.size(); ++i)
            out.push_back(std::to_string(i));
        return out;
    }
    return d.isMap() ? d.keys() : std::vector<std::string>{};
}

fvp::InputError missingEntry(const fvp::Dictionary& root, const fvp::KeyPath& path,
                             const std::string& file) {
    const auto [parent, found] = lookup(root, path);
    const std::string missing = path[found];
    const std::vector<std::string> existing = entriesOf(parent);
    const std::string block =
        found == 0 ? file : fmt::format("'{}'", fvp::joinKeyPath(path, found));
    std::string what = fmt::format("no entry '{}' in {}", fvp::joinKeyPath(path), file);
    if (found > 0)
        what += fmt::format(" ('{}' has no '{}')", fvp::joinKeyPath(path, found), missing);
    what += ".";
    if (parent.isMap())
        what += fvp::didYouMean(missing, existing);
    std::string hint;
    if (parent.isScalar())
        hint = fmt::format("{} is a single value ('{}'), it has no entries", block,
                           parent.scalarText());
    else if (existing.empty())
        hint = fmt::format("{} is empty; add the entry with --add <value>", block);
    else if (parent.isSequence())
        hint = fmt::format("{} is a list of {} elements: give an index 0..{}", block,
                           existing.size(), existing.size() - 1);
    else
        hint = fmt::format("entries of {}: {} (add a new one with --add <value>)", block,
                           fvp::join(existing));
    return fvp::InputError(what, parent.location(), hint);
}

void printEntry(const fvp::Dictionary& d) {
    if (d.isNull())
        return;
    if (d.isScalar()) {
        std::cout << d.scalarText() << "\n";
        return;
    }
    YAML::Emitter e;
    e << d.merged();
    std::cout << e.c_str() << "\n";
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw fvp::IoError(fmt::format("cannot read '{}'", file.string()), file.string(),
                           "check that the file exists and is readable");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Replace `file` by `text` atomically: a temporary file in the same directory (same file
/// system), flushed to disk, with the file's permissions, renamed over it.
void writeAtomically(const fs::path& file, const std::string& text) {
    const fs::path target = fs::absolute(file);
    std::string tmpl =
        (target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = mkstemp(tmpl.data());
    if (fd < 0)
        throw fvp::IoError(
            fmt::format("cannot create a temporary file next to '{}'", file.string()),
            target.parent_path().string(), "check the directory's permissions");
    struct stat st {};
    bool ok = ::stat(target.c_str(), &st) == 0 && ::fchmod(fd, st.st_mode & 07777) == 0;
    std::size_t done = 0;
    while (ok && done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        ok = n > 0;
        done += ok ? static_cast<std::size_t>(n) : 0;
    }
    ok = ok && ::fsync(fd) == 0;
    ok = (::close(fd) == 0) && ok;
    if (!ok || std::rename(tmpl.c_str(), target.c_str()) != 0) {
        ::unlink(tmpl.c_str());
        throw fvp::IoError(fmt::format("cannot write '{}'", file.string()), file.string(),
                           "check the permissions and the free space");
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Print, list, set, add or remove entries of an OpenFVP YAML dictionary by key "
                 "path (keys separated by '/', list elements numbered from 0)",
                 "fvpDictionary"};
    std::string file, keyPath, setValue, addValue, caseDir;
    bool keys = false, remove = false;
    app.add_option("file", file, "the dictionary, e.g. system/controlDict.yaml")->required();
    app.add_option("keyPath", keyPath,
                   "the entry, e.g. endTime or functions/centroid/writeInterval (default: the "
                   "whole dictionary)");
    auto* keysFlag = app.add_flag("--keys", keys,
                                  "list the keys of the block (or the indices "
                                  "of the list)");
    auto* setOpt = app.add_option("--set", setValue,
                                  "replace the value of an existing entry (YAML: 0.05, word, "
                                  "[0, -9.81], '{ type: x }')");
    auto* addOpt = app.add_option("--add", addValue,
                                  "add an entry that does not exist yet in the file (missing "
                                  "blocks on the way are created)");
    auto* removeFlag = app.add_flag("--remove", remove, "remove the entry");
    app.add_option("--case", caseDir,
                   "case directory, the limit of includes (default: the parent of system/ or "
                   "constant/, else the file's directory)");
    for (auto* a : {keysFlag, setOpt, addOpt, removeFlag})
        for (auto* b : {keysFlag, setOpt, addOpt, removeFlag})
            if (a != b)
                a->excludes(b);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }

    return fvp::guardedMain("fvpDictionary", [&] {
        const fs::path path(file);
        const fvp::IncludeRoots roots{caseDir.empty() ? caseOf(path) : fs::absolute(caseDir),
                                      fvp::etcDirectory()};
        const fvp::Dictionary root = fvp::Dictionary::fromFile(path, roots);
        const std::string display = root.file();
        const fvp::KeyPath key = fvp::splitKeyPath(keyPath);
        const bool edit = setOpt->count() > 0 || addOpt->count() > 0 || remove;
        if (edit && key.empty())
            throw fvp::InputError("an edit needs the key path of the entry",
                                  fvp::InputLocation{"command line", "keyPath", -1, -1},
                                  "write e.g. fvpDictionary system/controlDict.yaml endTime "
                                  "--set 0.05");
        const auto [entry, found] = lookup(root, key);

        if (!edit) {
            if (found < key.size())
                throw missingEntry(root, key, display);
            if (keys) {
                if (entry.isScalar())
                    throw entry.error(fmt::format("'{}' is a single value ('{}'), it has no keys",
                                                  fvp::joinKeyPath(key), entry.scalarText()),
                                      "print it without --keys");
                for (const auto& k : entriesOf(entry))
                    std::cout << k << "\n";
            } else {
                printEntry(entry);
            }
            return 0;
        }

        fvp::DictionaryText text(readText(path), display);
        const bool inFile = text.has(key);
        if (addOpt->count() > 0) {
            if (inFile)
                throw entry.error(
                    fmt::format("'{}' exists already in {}", fvp::joinKeyPath(key), display),
                    "change it with --set <value>");
            text.add(key, addValue);
        } else {
            if (!inFile && found < key.size())
                throw missingEntry(root, key, display);
            if (!inFile)
                throw entry.error(
                    fmt::format("'{}' is not written in {}: it comes from the included file {}",
                                fvp::joinKeyPath(key), display, entry.file()),
                    remove ? fmt::format("remove it from {}, or override it here with --add",
                                         entry.file())
                           : fmt::format("override it in {} with --add <value>, or edit {}",
                                         display, entry.file()));
            if (remove)
                text.remove(key);
            else
                text.set(key, setValue);
        }
        // The solvers' reader must accept the result too (duplicate keys, includes).
        fvp::Dictionary::fromString(text.text(), display, roots);
        writeAtomically(path, text.text());
        return 0;
    });
}
