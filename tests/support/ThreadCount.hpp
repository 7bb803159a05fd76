// Scoped OpenMP thread count for determinism tests: the run inside the scope uses n threads,
// the previous count is restored at its end (a no-op without OpenMP).
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fvp::test {

class ThreadCount {
public:
    explicit ThreadCount(int n) {
#ifdef _OPENMP
        saved_ = omp_get_max_threads();
        omp_set_num_threads(n);
#else
        (void)n;
#endif
    }
    ~ThreadCount() {
#ifdef _OPENMP
        omp_set_num_threads(saved_);
#endif
    }
    ThreadCount(const ThreadCount&) = delete;
    ThreadCount& operator=(const ThreadCount&) = delete;

private:
    int saved_ = 1;
};

} // namespace fvp::test
