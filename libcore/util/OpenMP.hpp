// One place for the OpenMP particle loops of the libraries. Each iteration writes only its own
// outputs, so results are identical for any thread count. Small loops stay serial: a parallel
// region costs microseconds (milliseconds on a loaded machine), more than the work.
//
//     parallelFor(n, useThreads(n), [&](Label i) { ... });   // `return` ends one iteration
//
// A serial loop does not enter a parallel region at all (not even one with if(false) or on one
// thread): libgomp allocates the team of a region that runs on one thread and frees it at the
// region's end, a heap allocation per loop and step (docs/performance.md, "Allocations in the
// step"). Teams of several threads are kept from one region to the next.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fvp {

/// Loops shorter than this run on one thread. Measured on the 2-core machine (6-layer
/// damBreakCylinders at dl = 2 mm, 3149 particles, 1680 PPE unknowns, 500 steps, 2 threads):
/// 4.96 s at 256, 4.99 s at 1024, 5.6 s at 2000 and 6.5 s at 4096 (= 1 thread). On a machine
/// shared by several runs, give each OMP_NUM_THREADS=1 (docs/performance.md).
inline constexpr long defaultParallelLoopThreshold = 1024;

/// The environment variable OPENFVP_PARALLEL_THRESHOLD (a positive integer), or 0 when it is
/// not set (or not a positive integer). When set it replaces every loop threshold, this one and
/// the DEM's search.parallelThreshold, so that a thread-determinism test of a small case takes
/// every parallel path (OPENFVP_PARALLEL_THRESHOLD=1). Read once.
inline long parallelThresholdOverride() {
    static const long value = [] {
        const char* s = std::getenv("OPENFVP_PARALLEL_THRESHOLD");
        if (s == nullptr || *s == '\0')
            return 0L;
        char* end = nullptr;
        const long v = std::strtol(s, &end, 10);
        return (*end == '\0' && v > 0) ? v : 0L;
    }();
    return value;
}

/// The threshold in effect for libcore's and libfvp's particle loops.
inline long parallelLoopThreshold() {
    const long o = parallelThresholdOverride();
    return o > 0 ? o : defaultParallelLoopThreshold;
}

inline bool useThreads(long iterations) {
    return iterations >= parallelLoopThreshold();
}

/// Whether a loop that may run on threads (`parallel`, from useThreads) enters a parallel region:
/// only when there is more than one thread to run it (OMP_NUM_THREADS, omp_set_num_threads).
inline bool enterParallelRegion(bool parallel) {
#ifdef _OPENMP
    return parallel && omp_get_max_threads() > 1;
#else
    (void)parallel;
    return false;
#endif
}

/// for (Index i = 0; i < n; ++i) body(i): on the OpenMP threads (static schedule) when
/// `parallel` and there are several, else on the calling thread outside any parallel region
/// (see above).
template <class Index, class Body> void parallelFor(Index n, bool parallel, const Body& body) {
#ifdef _OPENMP
    if (enterParallelRegion(parallel)) {
#pragma omp parallel for schedule(static)
        for (Index i = 0; i < n; ++i)
            body(i);
        return;
    }
#else
    (void)parallel;
#endif
    for (Index i = 0; i < n; ++i)
        body(i);
}

/// The sum of body(i) over i = 0 .. n-1, as parallelFor. Integers only: their sum does not depend
/// on the order, so neither does the result on the thread count.
template <class T, class Index, class Body>
T parallelSum(Index n, bool parallel, const Body& body) {
    static_assert(std::is_integral_v<T>, "a floating-point sum would depend on the thread count");
    T sum = 0;
#ifdef _OPENMP
    if (enterParallelRegion(parallel)) {
#pragma omp parallel for schedule(static) reduction(+ : sum)
        for (Index i = 0; i < n; ++i)
            sum += body(i);
        return sum;
    }
#else
    (void)parallel;
#endif
    for (Index i = 0; i < n; ++i)
        sum += body(i);
    return sum;
}

/// The largest of `init` and body(i) over i = 0 .. n-1, as parallelFor. A maximum does not
/// depend on the order (NaNs aside: std::max keeps the first argument), so neither does the
/// result on the thread count.
template <class T, class Index, class Body>
T parallelMax(Index n, bool parallel, T init, const Body& body) {
    T m = init;
#ifdef _OPENMP
    if (enterParallelRegion(parallel)) {
#pragma omp parallel for schedule(static) reduction(max : m)
        for (Index i = 0; i < n; ++i)
            m = std::max(m, body(i));
        return m;
    }
#else
    (void)parallel;
#endif
    for (Index i = 0; i < n; ++i)
        m = std::max(m, body(i));
    return m;
}

} // namespace fvp

// The former loop pragma, kept so that loops written with it still build:
//     const bool fvpParallel = useThreads(n);
//     FVP_OMP_PARALLEL_FOR
//     for (Label i = 0; i < n; ++i) ...
// It enters a parallel region even when the loop runs serially, which allocates the team (see
// above; tests/allocation/test_stepAllocations.cpp fails on a step that does): use parallelFor.
#ifdef _OPENMP
#define FVP_OMP_PARALLEL_FOR _Pragma("omp parallel for schedule(static) if(fvpParallel)")
#else
#define FVP_OMP_PARALLEL_FOR
#endif
