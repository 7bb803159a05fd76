// Factory and FamilyRegistry: creation by name, sorted names, duplicate registration naming both
// origins, unknown names and families with the list of valid ones, registration scopes.
#include "libcore/config/Parameters.hpp"
#include "libcore/error/Error.hpp"
#include "libcore/selection/Factory.hpp"
#include "libcore/selection/Registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

using namespace fvp;

namespace {

#define EXPECT_CONTAINS(haystack, needle)                                                          \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                               \
        << "'" << (needle) << "' not found in:\n"                                                  \
        << (haystack)

// -- a family with a constructor argument ---------------------------------------------------------

class Shape {
public:
    static std::string familyName() { return "factoryTestShape"; }
    static std::string familyDescription() { return "shapes of the factory tests"; }
    virtual ~Shape() = default;
    virtual double area() const = 0;
    virtual std::string kind() const = 0;
};

class Circle : public Shape {
public:
    static ParameterSchema schema() {
        ParameterSchema s("circle");
        s.real("radius").unit("m").defaultValue(1.0).positive().doc("radius");
        return s;
    }
    static std::string description() { return "a circle"; }
    Circle(const ModelChoice& choice, double scale) : r_(choice.coeffs->real("radius") * scale) {}
    double area() const override { return 3.0 * r_ * r_; }
    std::string kind() const override { return "circle"; }

private:
    double r_;
};

class Square : public Shape {
public:
    static ParameterSchema schema() {
        ParameterSchema s("square");
        s.real("side").unit("m").defaultValue(1.0).positive().doc("edge length");
        return s;
    }
    static std::string description() { return "a square"; }
    Square(const ModelChoice& choice, double scale) : a_(choice.coeffs->real("side") * scale) {}
    double area() const override { return a_ * a_; }
    std::string kind() const override { return "square"; }

private:
    double a_;
};

using ShapeFactory = Factory<Shape, double>;

void registerShapes() {
    static const bool done = [] {
        RegistrationScope scope("test_factory");
        auto& f = ShapeFactory::instance();
        f.add<Square>("square"); // out of alphabetical order on purpose
        f.add<Circle>("circle");
        return true;
    }();
    (void)done;
}

// -- a family whose creator takes a reference -----------------------------------------------------

struct Counter {
    int created = 0;
};

class Counted {
public:
    static std::string familyName() { return "factoryTestCounted"; }
    static std::string familyDescription() { return "models that count their creation"; }
    virtual ~Counted() = default;
};

class CountedA : public Counted {
public:
    static ParameterSchema schema() { return ParameterSchema("a"); }
    static std::string description() { return "counts"; }
    CountedA(const ModelChoice&, Counter& c) { ++c.created; }
};

// -- families for names, duplicates and type clashes ----------------------------------------------

class Sorted {
public:
    static std::string familyName() { return "factoryTestSorted"; }
    static std::string familyDescription() { return "sorted names"; }
    virtual ~Sorted() = default;
};

class Duplicated {
public:
    static std::string familyName() { return "factoryTestDuplicate"; }
    static std::string familyDescription() { return "duplicate registrations"; }
    virtual ~Duplicated() = default;
};

class Empty {
public:
    static std::string familyName() { return "factoryTestEmpty"; }
    static std::string familyDescription() { return "a family without models"; }
    virtual ~Empty() = default;
};

/// Another base class claiming the family name of Shape.
class Impostor {
public:
    static std::string familyName() { return "factoryTestShape"; }
    static std::string familyDescription() { return "not really shapes"; }
    virtual ~Impostor() = default;
};

template <class Base> auto nullCreator() {
    return [](const ModelChoice&) -> std::unique_ptr<Base> { return nullptr; };
}

ModelChoice chooseShape(const std::string& yaml) {
    ParameterSchema s;
    s.model("shape", "factoryTestShape").required();
    const ParameterValues p = s.read(Dictionary::fromString(yaml, "shape.yaml"));
    return p.model("shape");
}

class FactoryTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { registerShapes(); }
};

} // namespace

TEST_F(FactoryTest, CreateByName) {
    const ModelChoice circle = chooseShape("shape: {type: circle, circle: {radius: 2}}\n");
    const auto c = ShapeFactory::instance().create(circle, 1.5);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->kind(), "circle");
    EXPECT_EQ(c->area(), 3.0 * 3.0 * 3.0);
    const ModelChoice square = chooseShape("shape: square\n");
    const auto s = ShapeFactory::instance().create(square, 2.0);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind(), "square");
    EXPECT_EQ(s->area(), 4.0);
    // Through the entry too.
    const auto s2 = ShapeFactory::instance().entry("square").create(square, 3.0);
    EXPECT_EQ(s2->area(), 9.0);
    EXPECT_EQ(ShapeFactory::instance().entry("circle").description, "a circle");
    EXPECT_EQ(ShapeFactory::instance().entry("circle").origin, "test_factory");
    ASSERT_TRUE(ShapeFactory::instance().entry("circle").schema);
    EXPECT_TRUE(ShapeFactory::instance().entry("circle").schema->find("radius"));
}

TEST_F(FactoryTest, InstanceIsOnePerFamily) {
    EXPECT_EQ(&ShapeFactory::instance(), &ShapeFactory::instance());
    EXPECT_TRUE(ShapeFactory::instance().has("circle"));
    EXPECT_FALSE(ShapeFactory::instance().has("triangle"));
}

TEST_F(FactoryTest, ReferenceArgumentsAreForwarded) {
    auto& f = Factory<Counted, Counter&>::instance();
    if (!f.has("a"))
        f.add<CountedA>("a");
    Counter counter;
    ModelChoice choice;
    choice.type = "a";
    choice.family = "factoryTestCounted";
    (void)f.create(choice, counter);
    (void)f.create(choice, counter);
    EXPECT_EQ(counter.created, 2);
}

TEST_F(FactoryTest, NamesAreSorted) {
    auto& f = Factory<Sorted>::instance();
    for (const char* n : {"zeta", "alpha", "Mid", "beta"})
        if (!f.has(n))
            f.add(n, nullCreator<Sorted>(), "", ParameterSchema());
    EXPECT_EQ(f.names(), (std::vector<std::string>{"Mid", "alpha", "beta", "zeta"}));
    EXPECT_EQ(ShapeFactory::instance().names(), (std::vector<std::string>{"circle", "square"}));
    const std::vector<ModelInfo> infos = ShapeFactory::instance().infos();
    ASSERT_EQ(infos.size(), 2u);
    EXPECT_EQ(infos[0].name, "circle");
    EXPECT_EQ(infos[0].description, "a circle");
    EXPECT_EQ(infos[0].origin, "test_factory");
    EXPECT_EQ(infos[1].name, "square");
}

TEST_F(FactoryTest, DuplicateRegistrationNamesBothOrigins) {
    static std::atomic<int> counter{0};
    const std::string name = "twin" + std::to_string(counter++);
    auto& f = Factory<Duplicated>::instance();
    {
        RegistrationScope scope("libA");
        f.add(name, nullCreator<Duplicated>(), "first", ParameterSchema());
    }
    try {
        RegistrationScope scope("libB");
        f.add(name, nullCreator<Duplicated>(), "second", ParameterSchema());
        FAIL() << "a duplicate registration must throw";
    } catch (const InputError& e) {
        FAIL() << "a duplicate registration is not an input error: " << e.what();
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "factoryTestDuplicate model '" + name +
                                   "' is registered twice: by libA and by libB");
        EXPECT_EQ(e.where(), "model registration");
        EXPECT_CONTAINS(e.hint(), "rename the model");
        EXPECT_CONTAINS(e.what(), "libA");
        EXPECT_CONTAINS(e.what(), "libB");
    }
    // The first registration is kept.
    EXPECT_EQ(f.entry(name).origin, "libA");
    EXPECT_EQ(f.entry(name).description, "first");
}

TEST_F(FactoryTest, DuplicateRegistrationWithTemplateAdd) {
    auto& f = ShapeFactory::instance();
    RegistrationScope scope("libPlugin");
    try {
        f.add<Square>("circle");
        FAIL() << "a duplicate registration must throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(),
                  "factoryTestShape model 'circle' is registered twice: by test_factory and by "
                  "libPlugin");
    }
    EXPECT_EQ(f.names(), (std::vector<std::string>{"circle", "square"}));
}

TEST_F(FactoryTest, UnknownNameListsValidNames) {
    try {
        (void)ShapeFactory::instance().entry("circel");
        FAIL() << "unknown name must throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "unknown factoryTestShape model 'circel'. Did you mean 'circle'?");
        EXPECT_EQ(e.hint(), "valid names: circle, square");
    }
    try {
        (void)ShapeFactory::instance().entry("hexagonal");
        FAIL() << "unknown name must throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "unknown factoryTestShape model 'hexagonal'.");
        EXPECT_EQ(e.hint(), "valid names: circle, square");
    }
    try {
        (void)Factory<Empty>::instance().entry("x");
        FAIL() << "unknown name must throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.hint(), "valid names: (none)");
    }
}

TEST_F(FactoryTest, CreateUnknownTypeIsLocatedInputError) {
    ModelChoice choice = chooseShape("shape: {type: square}\n");
    choice.type = "squar";
    try {
        (void)ShapeFactory::instance().create(choice, 1.0);
        FAIL() << "unknown type must throw";
    } catch (const InputError& e) {
        EXPECT_EQ(e.message(), "unknown factoryTestShape model 'squar'. Did you mean 'square'?");
        EXPECT_EQ(e.hint(), "valid names: circle, square");
        EXPECT_EQ(e.location().file, "shape.yaml");
        EXPECT_EQ(e.location().keyPath, "shape");
    }
}

TEST_F(FactoryTest, FamilyRegistryKnowsTheFamilies) {
    (void)Factory<Empty>::instance();
    const FamilyRegistry& reg = FamilyRegistry::instance();
    const std::vector<std::string> names = reg.familyNames();
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    for (const char* fam : {"factoryTestShape", "factoryTestEmpty"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), fam), names.end()) << fam;
        EXPECT_TRUE(reg.hasFamily(fam));
    }
    EXPECT_FALSE(reg.hasFamily("factoryTestNoSuchFamily"));
    const FamilyRegistry::Family& shapes = reg.family("factoryTestShape");
    EXPECT_EQ(shapes.name, "factoryTestShape");
    EXPECT_EQ(shapes.description, "shapes of the factory tests");
    const std::vector<ModelInfo> infos = shapes.list();
    ASSERT_EQ(infos.size(), 2u);
    EXPECT_EQ(infos[0].name, "circle");
    EXPECT_EQ(infos[1].name, "square");
    EXPECT_EQ(infos[1].origin, "test_factory");
    ASSERT_TRUE(infos[1].schema);
    EXPECT_TRUE(infos[1].schema->find("side"));
    EXPECT_TRUE(reg.family("factoryTestEmpty").list().empty());
}

TEST_F(FactoryTest, UnknownFamilyListsFamilies) {
    const FamilyRegistry& reg = FamilyRegistry::instance();
    try {
        (void)reg.family("factoryTestShap");
        FAIL() << "unknown family must throw";
    } catch (const InputError& e) {
        FAIL() << "an unknown family is not an InputError: " << e.what();
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "unknown model family 'factoryTestShap'. Did you mean "
                               "'factoryTestShape'?");
        EXPECT_EQ(e.hint(), "families: " + join(reg.familyNames()));
        EXPECT_CONTAINS(e.hint(), "factoryTestShape");
    }
    try {
        (void)reg.family("completelyUnrelatedName");
        FAIL() << "unknown family must throw";
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "unknown model family 'completelyUnrelatedName'.");
    }
}

TEST_F(FactoryTest, SameFamilyNameWithAnotherBaseIsInternalError) {
    EXPECT_THROW((void)Factory<Impostor>::instance(), InternalError);
    // The original factory is untouched.
    EXPECT_EQ(ShapeFactory::instance().names(), (std::vector<std::string>{"circle", "square"}));
}

TEST_F(FactoryTest, RegistrationScopesNest) {
    const std::string outer = RegistrationScope::current();
    {
        RegistrationScope a("libA");
        EXPECT_EQ(RegistrationScope::current(), "libA");
        {
            RegistrationScope b("libB");
            EXPECT_EQ(RegistrationScope::current(), "libB");
        }
        EXPECT_EQ(RegistrationScope::current(), "libA");
    }
    EXPECT_EQ(RegistrationScope::current(), outer);
}

TEST_F(FactoryTest, RegistryValidatesModelChoicesOfItsFamilies) {
    // The registry installs the schema lookup used by ParameterSchema::read.
    try {
        (void)chooseShape("shape: {type: circle, circle: {radius: -1}}\n");
        FAIL() << "out-of-range coefficient must throw";
    } catch (const InputError& e) {
        EXPECT_EQ(e.location().keyPath, "shape.circle.radius");
    }
    try {
        (void)chooseShape("shape: triangle\n");
        FAIL() << "unknown type must throw";
    } catch (const InputError& e) {
        EXPECT_CONTAINS(e.hint(), "valid factoryTestShape models: circle, square");
    }
}
