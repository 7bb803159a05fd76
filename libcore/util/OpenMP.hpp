// One place for the OpenMP loop pragma of libcore's particle loops. Each iteration writes only
// its own outputs, so results are identical for any thread count. Small loops stay serial: a
// parallel region costs microseconds (milliseconds on a loaded machine), more than the work.
//
//     const bool fvpParallel = useThreads(n);
//     FVP_OMP_PARALLEL_FOR
//     for (Label i = 0; i < n; ++i) ...
#pragma once

#include <cstddef>
#include <cstdlib>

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

} // namespace fvp

#ifdef _OPENMP
#include <omp.h>
#define FVP_OMP_PARALLEL_FOR _Pragma("omp parallel for schedule(static) if(fvpParallel)")
#else
#define FVP_OMP_PARALLEL_FOR
#endif
