// One place for the OpenMP loop pragma of libcore's particle loops. Each iteration writes only
// its own outputs, so results are identical for any thread count. Small loops stay serial: a
// parallel region costs microseconds (milliseconds on a loaded machine), more than the work.
//
//     const bool fvpParallel = useThreads(n);
//     FVP_OMP_PARALLEL_FOR
//     for (Label i = 0; i < n; ++i) ...
#pragma once

#include <cstddef>

namespace fvp {

/// Loops shorter than this run on one thread.
inline constexpr long parallelLoopThreshold = 4096;

inline bool useThreads(long iterations) {
    return iterations >= parallelLoopThreshold;
}

} // namespace fvp

#ifdef _OPENMP
#include <omp.h>
#define FVP_OMP_PARALLEL_FOR _Pragma("omp parallel for schedule(static) if(fvpParallel)")
#else
#define FVP_OMP_PARALLEL_FOR
#endif
