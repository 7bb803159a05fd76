// checkCase's building blocks: the collecting mode of ParameterSchema::read (every faulty entry
// recorded, the reading goes on), the de-duplication and series of CaseProblems, and the close
// pairs of the geometry checks.
#include "libcore/config/Parameters.hpp"
#include "libcore/driver/CaseCheck.hpp"
#include "libcore/neighbour/ClosePairs.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

using namespace fvp;

namespace {

ParameterSchema sampleSchema() {
    ParameterSchema s("test");
    s.real("endTime").required();
    s.real("deltaT").positive().defaultValue(1.0);
    s.integer("count").defaultValue(3);
    auto sub = std::make_shared<ParameterSchema>("sub");
    sub->real("x").defaultValue(2.0);
    s.dict("sub", sub);
    return s;
}

} // namespace

TEST(CaseCheck, ReadStopsAtTheFirstErrorWithoutACollector) {
    const Dictionary d = Dictionary::fromString("endTme: 1\ndeltaT: -1\n", "c.yaml");
    EXPECT_THROW(sampleSchema().read(d), InputError);
}

TEST(CaseCheck, CollectorRecordsEveryFaultyEntryAndReadsOn) {
    const Dictionary d =
        Dictionary::fromString("endTme: 1\ndeltaT: -1\ncount: many\nsub: 5\n", "c.yaml");
    InputErrorCollector collector;
    const ParameterValues p = sampleSchema().read(d);
    std::vector<std::string> keys;
    for (const InputError& e : collector.errors())
        keys.push_back(e.location().keyPath);
    // unknown endTme, missing endTime, deltaT out of range, count not an integer, sub not a block
    EXPECT_EQ(keys, (std::vector<std::string>{"endTme", "endTime", "deltaT", "count", "sub"}));
    EXPECT_EQ(p.real("deltaT"), 1.0); // the default replaces the refused value
    EXPECT_EQ(p.integer("count"), 3);
    EXPECT_EQ(p.dict("sub").real("x"), 2.0);
    EXPECT_THROW(p.real("endTime"), InputError); // no value: reading it fails again
}

TEST(CaseCheck, ProblemsDropConsequencesAndCountSeries) {
    CaseProblems problems;
    problems.add(InputError("value -1 out of range", InputLocation{"c.yaml", "deltaT", 2, 9}));
    problems.add(
        InputError("entry 'deltaT' has no value", InputLocation{"c.yaml", "deltaT", 2, 1}));
    problems.add(InputError("bad kernel", InputLocation{"s.yaml", "kernel.wendland.re", 3, 1}));
    problems.add(
        InputError("no model chosen for 'kernel'", InputLocation{"s.yaml", "kernel", 2, 1}));
    problems.add(InputError("other file", InputLocation{"t.yaml", "deltaT", 1, 1}));
    ASSERT_EQ(problems.problems().size(), 3u);
    for (int i = 0; i < 15; ++i)
        problems.addToSeries("overlaps", IoError("overlap"));
    EXPECT_EQ(problems.problems().size(), 3u + CaseProblems::maxListed);
    EXPECT_EQ(problems.unlisted().at("overlaps"), 15u - CaseProblems::maxListed);
    EXPECT_EQ(problems.count(), 18u);
}

TEST(CaseCheck, ClosePairs) {
    std::vector<Vector> x{Vector(0, 0),     Vector(0.4, 0), Vector(5, 5),
                          Vector(5.3, 5.3), Vector(-3, 2),  Vector(1.2, 0)};
    std::set<std::pair<std::size_t, std::size_t>> found;
    forEachClosePair(x, 0.5, [&](std::size_t i, std::size_t j, double d) {
        EXPECT_LT(d, 0.5);
        found.emplace(i, j);
        return true;
    });
    EXPECT_EQ(found, (std::set<std::pair<std::size_t, std::size_t>>{{0, 1}, {2, 3}}));
    int calls = 0;
    forEachClosePair(x, 10.0, [&](std::size_t, std::size_t, double) { return ++calls < 2; });
    EXPECT_EQ(calls, 2); // stopped early
}
