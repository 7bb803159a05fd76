// The allocation counter itself (tests/support/AllocationCounter.hpp): it sees operator new and
// the C allocator, from the executable and from inside the shared libraries, and nothing
// outside a scope.
#include "AllocationCounter.hpp"

#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/util/Timers.hpp"
#include "libfvp/linear/LinearSolver.hpp"
#include "libfvp/solver/SparseAssembly.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace fvp::test {
namespace {

/// Keeps the compiler from removing an allocation whose result is not otherwise used.
template <class T> void escape(T* p) {
    asm volatile("" : : "g"(p) : "memory");
}

#define SKIP_WITHOUT_COUNTER()                                                                     \
    if (!AllocationScope::available())                                                             \
    GTEST_SKIP() << "allocation counting is off in sanitizer builds"

TEST(AllocationCounter, CountsOperatorNewInAllItsForms) {
    SKIP_WITHOUT_COUNTER();
    const AllocationScope scope;
    int* a = new int(1);
    escape(a);
    delete a;
    int* b = new int[3];
    escape(b);
    delete[] b;
    int* c = new (std::nothrow) int(2);
    escape(c);
    delete c;
    struct alignas(64) Wide {
        double v[8];
    };
    Wide* d = new Wide();
    escape(d);
    delete d;
    Wide* e = new Wide[2];
    escape(e);
    delete[] e;
    const AllocationCounts n = scope.counts();
    EXPECT_EQ(n.operatorNew, 5) << n;
    EXPECT_EQ(n.malloc, 0) << n;
    EXPECT_EQ(n.deallocations, 5) << n;
}

TEST(AllocationCounter, CountsTheCAllocator) {
    SKIP_WITHOUT_COUNTER();
    const AllocationScope scope;
    void* a = std::malloc(16);
    escape(a);
    void* b = std::calloc(4, 8);
    escape(b);
    a = std::realloc(a, 4096);
    escape(a);
    void* c = nullptr;
    ASSERT_EQ(posix_memalign(&c, 64, 128), 0);
    escape(c);
    void* d = std::aligned_alloc(64, 128);
    escape(d);
    for (void* p : {a, b, c, d})
        std::free(p);
    const AllocationCounts n = scope.counts();
    EXPECT_EQ(n.malloc, 5) << n;
    EXPECT_EQ(n.operatorNew, 0) << n;
    EXPECT_EQ(n.deallocations, 4) << n;
}

TEST(AllocationCounter, CountsAllocationsInsideTheSharedLibraries) {
    SKIP_WITHOUT_COUNTER();
    // libcore: Timers::slot grows three std::vectors (operator new, called from the library).
    Timers timers;
    {
        const AllocationScope scope;
        timers.slot("a timer name longer than the small-string buffer");
        EXPECT_GE(scope.counts().operatorNew, 3) << scope.counts();
    }
    // A second lookup of the same name finds it: nothing allocated.
    {
        const AllocationScope scope;
        timers.slot("a timer name longer than the small-string buffer");
        EXPECT_EQ(scope.counts().total(), 0) << scope.counts();
    }
    // libfvp: assembling into an Eigen SparseMatrix (Eigen code inlined into libfvp) allocates
    // the column starts with malloc and the entries with new[]; a CompressedMatrix of that size
    // assembles again without allocating.
    const std::vector<Vector> x{Vector(0.0, 0.0), Vector(1.0, 0.0), Vector(2.0, 0.0)};
    CellList cells;
    cells.build(x, 1.5);
    NeighbourList neighbours;
    neighbours.build(cells, x, 1.5);
    UnknownMap map;
    const std::vector<std::uint8_t> unknown{1, 1, 1};
    map.build(unknown);
    const std::vector<double> k(static_cast<std::size_t>(neighbours.totalPairs()), 1.0);
    const std::vector<double> diag(3, 1.0);
    SparseMatrix A;
    {
        const AllocationScope scope;
        assembleSymmetric(neighbours, map, k, diag, A);
        EXPECT_GE(scope.counts().malloc, 1) << scope.counts();
        EXPECT_GE(scope.counts().operatorNew, 1) << scope.counts();
    }
    EXPECT_EQ(A.nonZeros(), 7);
    CompressedMatrix C;
    std::vector<int> scratch;
    assembleSymmetric(neighbours, map, k, diag, C, scratch);
    {
        const AllocationScope scope;
        assembleSymmetric(neighbours, map, k, diag, C, scratch);
        EXPECT_EQ(scope.counts().total(), 0) << scope.counts();
    }
    EXPECT_EQ(C.nonZeros(), 7);
}

TEST(AllocationCounter, CountsNothingOutsideAScopeAndNests) {
    SKIP_WITHOUT_COUNTER();
    std::unique_ptr<int> before = std::make_unique<int>(1);
    const AllocationScope outer;
    std::vector<int> v(10);
    escape(v.data());
    {
        const AllocationScope inner;
        v.resize(5); // within capacity
        v.shrink_to_fit();
        EXPECT_EQ(inner.counts().operatorNew, 1) << inner.counts();
        EXPECT_EQ(inner.counts().deallocations, 1) << inner.counts();
    }
    EXPECT_EQ(outer.counts().operatorNew, 2) << outer.counts();
    EXPECT_EQ(outer.counts().deallocations, 1) << outer.counts();
}

} // namespace
} // namespace fvp::test
