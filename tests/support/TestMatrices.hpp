// Matrices shared by the linear-solver tests.
#pragma once

#include <Eigen/SparseCore>

#include <cstdint>
#include <random>

namespace fvp::test {

/// A with every symmetric pair of off-diagonal entries scaled by the same factor 1 + d,
/// d uniform in [-amplitude, amplitude]: the matrix of the next PISO corrector (the same
/// pattern, the values a little off), still symmetric.
inline Eigen::SparseMatrix<double> perturbedSymmetric(const Eigen::SparseMatrix<double>& A,
                                                      double amplitude, std::uint64_t seed) {
    Eigen::SparseMatrix<double> B = A;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    for (Eigen::Index j = 0; j < B.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(B, j); it; ++it)
            if (it.row() > it.col()) {
                const double f = 1.0 + u(rng);
                it.valueRef() *= f;
                B.coeffRef(it.col(), it.row()) *= f;
            }
    return B;
}

} // namespace fvp::test
