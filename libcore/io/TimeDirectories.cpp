#include "libcore/io/TimeDirectories.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/util/Types.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <locale>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/syscall.h>
#endif

#ifndef RENAME_EXCHANGE
#define RENAME_EXCHANGE (1 << 1)
#endif

namespace fvp {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void throwFs(const std::string& what, const fs::path& where, const std::error_code& ec,
                          const std::string& hint = "check that the case directory is writable") {
    throw IoError(fmt::format("{}: {}", what, ec.message()), where.string(), hint);
}

[[noreturn]] void throwErrno(const std::string& what, const fs::path& where, int err) {
    throwFs(what, where, std::error_code(err, std::generic_category()));
}

void removeAll(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec)
        throwFs("cannot remove directory", p, ec);
}

void removeAllQuietly(const fs::path& p) noexcept {
    std::error_code ec;
    fs::remove_all(p, ec);
}

bool existsNoFollow(const fs::path& p) {
    std::error_code ec;
    return fs::exists(fs::symlink_status(p, ec));
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
    if (::rename(from.c_str(), to.c_str()) != 0)
        throwErrno(fmt::format("cannot rename '{}' to '{}'", from.string(), to.string()), to,
                   errno);
}

/// Atomically exchange two existing paths. False when the system or file system cannot.
bool exchange(const fs::path& a, const fs::path& b) {
#if defined(__linux__) && defined(SYS_renameat2)
    if (::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0)
        return true;
    const int err = errno;
    if (err == ENOSYS || err == EINVAL || err == ENOTSUP || err == EOPNOTSUPP)
        return false;
    throwErrno(fmt::format("cannot exchange '{}' and '{}'", a.string(), b.string()), b, err);
#else
    (void)a;
    (void)b;
    return false;
#endif
}

/// fsync every regular file and directory below dir, then dir itself.
void syncTree(const fs::path& dir) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::file_status st = it->symlink_status(ec);
        if (ec)
            break;
        if (fs::is_regular_file(st))
            syncFile(it->path());
        else if (fs::is_directory(st))
            syncDirectory(it->path());
    }
    if (ec)
        throwFs("cannot list directory to flush it", dir, ec);
    syncDirectory(dir);
}

void checkName(const std::string& name) {
    FVP_CHECK(!name.empty() && name.front() != '.' && name.find('/') == std::string::npos &&
                  name.find('\0') == std::string::npos,
              InternalError(fmt::format("invalid time directory name '{}'", name),
                            "writeTimeDirectoryAtomically",
                            "use a plain name (see timeName) that does not start with '.'"));
}

} // namespace

std::string timeName(double t, int precision) {
    std::ostringstream os;
    os.imbue(std::locale::classic());
    os.unsetf(std::ios_base::floatfield);
    os.precision(precision);
    os << t;
    return os.str();
}

namespace {

const InputLocation timeOption{"command line", "--time", -1, -1};

double parseTimeSpec(const std::string& s) {
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size())
        throw InputError(fmt::format("'{}' is not a time", s), timeOption,
                         "write --time 0.1:0.5 (a range) or --time 0,0.2 (a list)");
    return v;
}

std::string timeNames(const std::vector<TimeDir>& all) {
    std::string names;
    for (const auto& t : all)
        names += (names.empty() ? "" : ", ") + t.name;
    return names;
}

} // namespace

std::vector<TimeDir> selectTimeDirectories(const std::vector<TimeDir>& all, const std::string& spec,
                                           bool latest) {
    if (all.empty())
        return all;
    if (latest)
        return {all.back()};
    if (spec.empty())
        return all;
    std::vector<TimeDir> out;
    if (auto colon = spec.find(':'); colon != std::string::npos) {
        const double lo = colon == 0 ? -great : parseTimeSpec(spec.substr(0, colon));
        const double hi = colon + 1 == spec.size() ? great : parseTimeSpec(spec.substr(colon + 1));
        for (const auto& t : all)
            if (t.value >= lo - 1e-12 && t.value <= hi + 1e-12)
                out.push_back(t);
        if (out.empty())
            throw InputError(fmt::format("no time directory in the range {}", spec), timeOption,
                             "available times: " + timeNames(all));
        return out;
    }
    std::size_t start = 0;
    while (start <= spec.size()) {
        const auto comma = spec.find(',', start);
        const std::string item = spec.substr(start, comma - start);
        const double v = parseTimeSpec(item);
        bool found = false;
        for (const auto& t : all)
            if (t.name == item || std::abs(t.value - v) <= 1e-12 * (1 + std::abs(v))) {
                out.push_back(t);
                found = true;
            }
        if (!found)
            throw InputError(fmt::format("no time directory '{}'", item), timeOption,
                             "available times: " + timeNames(all));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return out;
}

std::vector<TimeDir> listTimeDirectories(const fs::path& caseDir,
                                         const std::string& stateFileName) {
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        throw IoError("case directory does not exist or is not a directory", caseDir.string(),
                      "run from the case directory or pass the right -case");

    std::vector<TimeDir> out;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name.front() == '.')
            continue;
        double value = 0;
        const char* first = name.data();
        const char* last = first + name.size();
        const auto [ptr, err] = std::from_chars(first, last, value);
        if (err != std::errc{} || ptr != last || !std::isfinite(value))
            continue;
        std::error_code statEc;
        if (!fs::is_directory(it->path(), statEc))
            continue;
        if (!fs::is_regular_file(it->path() / stateFileName, statEc))
            continue;
        out.push_back(TimeDir{name, value, it->path()});
    }
    if (ec)
        throwFs("cannot list case directory", caseDir, ec, "check the directory permissions");

    std::sort(out.begin(), out.end(), [](const TimeDir& a, const TimeDir& b) {
        return a.value < b.value || (a.value == b.value && a.name < b.name);
    });
    return out;
}

void writeTimeDirectoryAtomically(const fs::path& caseDir, const std::string& name,
                                  const std::function<void(const fs::path& tmpDir)>& fill) {
    checkName(name);
    const fs::path tmp = caseDir / ("." + name + ".writing");
    const fs::path target = caseDir / name;

    std::error_code ec;
    fs::create_directories(caseDir, ec);
    if (ec)
        throwFs("cannot create case directory", caseDir, ec);
    removeAll(tmp); // stale leftover of an interrupted write
    fs::create_directory(tmp, ec);
    if (ec)
        throwFs("cannot create temporary time directory", tmp, ec);

    try {
        fill(tmp);
        syncTree(tmp);
    } catch (...) {
        removeAllQuietly(tmp);
        throw;
    }

    if (!existsNoFollow(target)) {
        if (::rename(tmp.c_str(), target.c_str()) == 0) {
            syncDirectory(caseDir);
            return;
        }
        const int err = errno;
        if (err != EEXIST && err != ENOTEMPTY) { // anything but "appeared meanwhile"
            removeAllQuietly(tmp);
            throwErrno(fmt::format("cannot move '{}' into place", tmp.string()), target, err);
        }
    }

    // Replace an existing directory.
    if (exchange(tmp, target)) {
        syncDirectory(caseDir);
        removeAllQuietly(tmp); // now holds the old content; a leftover is hidden and harmless
        return;
    }
    const fs::path old = caseDir / ("." + name + ".old");
    removeAll(old);
    renameOrThrow(target, old);
    renameOrThrow(tmp, target);
    syncDirectory(caseDir);
    removeAllQuietly(old);
}

void removeTimeDirectoryLeftovers(const fs::path& caseDir) {
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        return;
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() < 2 || name.front() != '.')
            continue;
        for (const std::string suffix : {".writing", ".old", ".purging"}) {
            if (name.size() <= suffix.size() + 1 ||
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
                continue;
            const std::string time = name.substr(1, name.size() - 1 - suffix.size());
            double value = 0;
            const auto [ptr, err] = std::from_chars(time.data(), time.data() + time.size(), value);
            if (err == std::errc{} && ptr == time.data() + time.size())
                stale.push_back(it->path());
        }
    }
    if (ec)
        throwFs("cannot list case directory", caseDir, ec, "check the directory permissions");
    for (const fs::path& p : stale)
        removeAll(p);
}

void purgeTimeDirectories(const fs::path& caseDir, std::size_t keep,
                          const std::vector<std::string>& protectNames,
                          const std::string& stateFileName) {
    if (keep == 0)
        return;
    std::vector<TimeDir> candidates;
    for (TimeDir& t : listTimeDirectories(caseDir, stateFileName))
        if (std::find(protectNames.begin(), protectNames.end(), t.name) == protectNames.end())
            candidates.push_back(std::move(t));
    if (candidates.size() <= keep)
        return;
    const std::size_t remove = candidates.size() - keep;
    for (std::size_t k = 0; k < remove; ++k) {
        const fs::path hidden = caseDir / ("." + candidates[k].name + ".purging");
        removeAll(hidden);
        renameOrThrow(candidates[k].path, hidden);
        removeAll(hidden);
    }
    syncDirectory(caseDir);
}

} // namespace fvp
