// Matrices and checks shared by the linear-solver tests (tests/fvp/test_linearSolvers.cpp,
// tests/unit/test_boomerAmg.cpp) and bench/benchLinearSolvers.cpp. Header only.
#pragma once

#include <Eigen/SparseCore>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace fvp::test {

/// 5-point Poisson matrix on nx x ny interior nodes (Dirichlet rows eliminated), full storage;
/// `diagonal` replaces the 4 of the diagonal.
inline Eigen::SparseMatrix<double> poisson(int nx, int ny, double diagonal = 4.0) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(5 * nx * ny));
    const auto id = [nx](int ix, int iy) { return ix + nx * iy; };
    for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            const int k = id(ix, iy);
            t.emplace_back(k, k, diagonal);
            if (ix > 0)
                t.emplace_back(k, id(ix - 1, iy), -1.0);
            if (ix + 1 < nx)
                t.emplace_back(k, id(ix + 1, iy), -1.0);
            if (iy > 0)
                t.emplace_back(k, id(ix, iy - 1), -1.0);
            if (iy + 1 < ny)
                t.emplace_back(k, id(ix, iy + 1), -1.0);
        }
    Eigen::SparseMatrix<double> A(nx * ny, nx * ny);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

/// A solution to test against: 2 + u, u uniform in [-1, 1] (seeded).
inline Eigen::VectorXd knownSolution(Eigen::Index n, std::uint64_t seed = 11) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i)
        x[i] = 2.0 + u(rng);
    return x;
}

/// ||b - A x|| / ||b||.
inline double trueResidual(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& x) {
    return (b - A * x).norm() / b.norm();
}

/// The same size and the same bits.
inline bool bitwiseEqual(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) ==
               0;
}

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
