// Test support: count the heap allocations made while a scope is active (issue 8: no
// allocation inside the time step).
//
// What is counted
//   Every call, from any thread, of
//     - the replaceable global allocation functions: operator new and new[] in all their
//       standard forms (plain, nothrow, aligned, aligned nothrow), counted as `operatorNew`;
//     - the C allocator: malloc, calloc, realloc, reallocarray, posix_memalign, aligned_alloc,
//       memalign, valloc and pvalloc, counted as `malloc`. Eigen (its dense and sparse storage,
//       through its aligned allocator), CHOLMOD, hypre and OpenMP allocate this way, not with
//       new.
//   The matching deallocations (operator delete in all forms, free; null pointers excepted) are
//   counted as `deallocations`. A std::vector or std::string that grows counts under
//   operatorNew; an Eigen vector that changes its size counts under malloc.
//
// How
//   AllocationCounter.cpp defines these functions in the test executable. On Linux (ELF
//   symbol interposition) the executable's definitions replace the C++ runtime's operator new
//   and glibc's malloc for the whole process, shared libraries included: libopenfvp_*.so,
//   libstdc++ (whose own operator new would call malloc), Eigen code inlined into them, CHOLMOD
//   and hypre. Each replacement counts when a scope is active and forwards to glibc's
//   allocator under its internal names (__libc_malloc, __libc_memalign, __libc_free, ...), so
//   every block still comes from and returns to the one glibc heap whatever function allocated
//   it, and nothing is resolved with dlsym (which itself allocates). operator new does not go
//   through the counted malloc: each allocation is counted once. The test
//   AllocationCounter.CountsAllocationsInsideTheSharedLibraries checks that allocations made
//   inside libcore and libfvp are seen.
//
//   The counters are process-wide relaxed atomics, so allocations of OpenMP worker threads
//   inside the scope count too. Scopes may nest; each reports what happened since it started.
//
//   Backtraces: with OPENFVP_ALLOCATION_BACKTRACE=n in the environment, the first n
//   allocations counted in scopes print a backtrace (glibc backtrace_symbols_fd, which does not
//   allocate) to stderr; pipe it through c++filt. Build with -DCMAKE_BUILD_TYPE=RelWithDebInfo
//   and use addr2line, or gdb with `break __libc_malloc` inside a scope, for file and line.
//
// Not available (available() is false, the scope counts nothing, tests skip) when the
// executable is built with AddressSanitizer, ThreadSanitizer, MemorySanitizer or LeakSanitizer:
// they replace malloc and operator new themselves.
//
// Link the object library openfvp_allocationcounter into the test executable (not into a
// shared library, where the definitions would not replace anything for the executable).
//
// Usage
//   const fvp::test::AllocationScope scope;
//   system.advance(t, dt, step);
//   EXPECT_EQ(scope.counts().total(), 0) << scope.counts();
#pragma once

#include <cstdint>
#include <ostream>

namespace fvp::test {

/// Allocations counted since a scope started.
struct AllocationCounts {
    std::int64_t operatorNew = 0;   ///< operator new / new[] (all forms)
    std::int64_t malloc = 0;        ///< malloc, calloc, realloc, memalign, ... (all forms)
    std::int64_t deallocations = 0; ///< operator delete / free of a non-null pointer

    /// Heap allocations of either kind.
    std::int64_t total() const { return operatorNew + malloc; }
};

inline std::ostream& operator<<(std::ostream& os, const AllocationCounts& c) {
    return os << c.total() << " allocations (" << c.operatorNew << " operator new, " << c.malloc
              << " malloc family), " << c.deallocations << " deallocations";
}

/// Counts the allocations of the whole process (every thread) during its lifetime.
class AllocationScope {
public:
    AllocationScope();
    ~AllocationScope();
    AllocationScope(const AllocationScope&) = delete;
    AllocationScope& operator=(const AllocationScope&) = delete;

    /// What was allocated since construction.
    AllocationCounts counts() const;

    /// False in sanitizer builds, where nothing is counted.
    static bool available();

private:
    AllocationCounts start_;
};

} // namespace fvp::test
