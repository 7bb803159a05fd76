// DatFile: the .dat time series every function object writes (libcore/functionObjects).
#include "libcore/functionObjects/FunctionObject.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

std::string headerLine(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("# Time", 0) == 0)
            return line;
    return {};
}

} // namespace

TEST(DatFile, HeaderColumnsStaySeparatedByTwoSpacesForLongNames) {
    const auto dir = std::filesystem::temp_directory_path() / "openfvp-datfile-test";
    std::filesystem::remove_all(dir);
    fvp::DatFile f(
        dir / "forces.dat", "forces",
        {{"tank.floor.pressure.Fx", "N/m"}, {"short", ""}, {"a.very.long.column.name", ""}});
    f.write(0.5, {1.0, 2.0, 3.0});
    std::string header = headerLine(f.path());
    header.erase(header.find_last_not_of(' ') + 1); // readers strip the line
    // Split as the readers do (bin/fvpDatLib.py): on two or more spaces.
    const std::regex sep("\\s{2,}");
    std::sregex_token_iterator it(header.begin() + 2, header.end(), sep, -1), end;
    std::vector<std::string> cols;
    for (; it != end; ++it)
        if (!it->str().empty())
            cols.push_back(*it);
    ASSERT_EQ(cols.size(), 4u) << header;
    EXPECT_EQ(cols[0], "Time [s]");
    EXPECT_EQ(cols[1], "tank.floor.pressure.Fx [N/m]");
    EXPECT_EQ(cols[2], "short");
    EXPECT_EQ(cols[3], "a.very.long.column.name");
    std::filesystem::remove_all(dir);
}
