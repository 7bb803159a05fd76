// Shared set-up of the libfvp unit tests: kernels by name through the factory, perfect and
// jittered lattice clouds with their neighbour lists and pair weights, and comparison with the
// numbers printed in METHOD.md.
#pragma once

#include "libcore/config/Dictionary.hpp"
#include "libcore/config/Parameters.hpp"
#include "libcore/neighbour/CellList.hpp"
#include "libcore/neighbour/NeighbourList.hpp"
#include "libcore/neighbour/PeriodicBox.hpp"
#include "libfvp/kernel/Kernel.hpp"
#include "libfvp/operators/Operators.hpp"
#include "libfvp/registerFvpModels.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace fvp::test {

inline constexpr double dl = 1.0e-3; ///< m, the paper's particle spacing

/// Every registered kernel name (the tests iterate them, so a new kernel is tested as soon as it
/// is registered in libfvp/registerFvpModels.cpp).
inline std::vector<std::string> kernelNames() {
    registerFvpModels();
    return KernelFactory::instance().names();
}

/// The kernel `name` with reOverDl, built as a case would: from a YAML model block.
inline std::unique_ptr<Kernel> makeKernel(const std::string& name, double reOverDl,
                                          double spacing = dl,
                                          const std::string& lattice = "square") {
    registerFvpModels();
    ParameterSchema s("fvpSchemes");
    s.model("kernel", "fvpKernel").required().doc("kernel");
    const std::string yaml = fmt::format(
        "kernel: {{type: {0}, {0}: {{reOverDl: {1}, lattice: {2}}}}}\n", name, reOverDl, lattice);
    const ParameterValues p = s.read(Dictionary::fromString(yaml, "fvpSchemes.yaml"));
    return KernelFactory::instance().create(p.model("kernel"), spacing);
}

/// Absolute tolerance of a number printed in METHOD.md: half a unit of its last printed digit
/// (plus rounding of our own sums), so "agrees with METHOD to every printed digit".
inline double printedTolerance(const std::string& printed) {
    const auto dot = printed.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
    return 0.5 * std::pow(10.0, -decimals) + 1.0e-12 * std::abs(std::stod(printed));
}

#define EXPECT_METHOD(computed, printed)                                                           \
    EXPECT_NEAR((computed), std::stod(printed), ::fvp::test::printedTolerance(printed))            \
        << "METHOD.md value " << (printed)

/// A particle cloud with its neighbour list, pair weights and (optionally) types.
struct Cloud {
    std::vector<Vector> x;
    std::vector<std::int32_t> type; ///< empty: all fluid
    PeriodicBox box;                ///< periodic axes (none by default)
    CellList cells;
    NeighbourList neighbours;
    std::vector<double> weights;

    /// Build the lists for `kernel` (distances and separations stored).
    void build(const Kernel& kernel) {
        cells.build(x, kernel.cutoff(), box);
        neighbours.build(cells, x, kernel.cutoff());
        weights.assign(static_cast<std::size_t>(neighbours.totalPairs()), 0.0);
        ops::pairWeights(kernel, neighbours, weights);
    }
    Stencil stencil() const { return Stencil(neighbours, weights, type); }
    Label size() const { return static_cast<Label>(x.size()); }
};

/// The square block of nodes k dl, |k_a| <= halfWidth (2D; the test lattice of fvp::dim = 2),
/// shifted by `origin`, each moved by a uniform offset of at most jitter*dl per axis.
inline Cloud latticeBlock(int halfWidth, double jitter = 0.0, std::uint64_t seed = 7,
                          const Vector& origin = Vector::Zero(), double spacing = dl) {
    Cloud c;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-jitter * spacing, jitter * spacing);
    for (int ix = -halfWidth; ix <= halfWidth; ++ix)
        for (int iy = -halfWidth; iy <= halfWidth; ++iy) {
            Vector p(static_cast<double>(ix) * spacing, static_cast<double>(iy) * spacing);
            if (jitter > 0.0) {
                const double jx = u(rng);
                const double jy = u(rng);
                p += Vector(jx, jy);
            }
            c.x.push_back(origin + p);
        }
    return c;
}

/// nx x ny nodes ((i + 1/2) dl, (j + 1/2) dl) from `min`, filling the box min + [0, nx dl) x
/// [0, ny dl) as the cell-centred generators do, with that box periodic along the flagged axes.
inline Cloud periodicLattice(int nx, int ny, const std::array<bool, 2>& periodic,
                             const Vector& min = Vector::Zero(), double spacing = dl) {
    Cloud c;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            c.x.push_back(min + Vector((i + 0.5) * spacing, (j + 0.5) * spacing));
    c.box = PeriodicBox(min, min + Vector(nx * spacing, ny * spacing), periodic);
    return c;
}

/// Indices of the particles of `c` whose full stencil lies inside the block of half-width
/// `halfWidth` (at least `margin` from every edge, in m), measured from `origin`.
inline std::vector<Label> interior(const Cloud& c, int halfWidth, double margin,
                                   const Vector& origin = Vector::Zero(), double spacing = dl) {
    std::vector<Label> ids;
    const double edge = halfWidth * spacing;
    for (Label i = 0; i < c.size(); ++i) {
        const Vector p = c.x[static_cast<std::size_t>(i)] - origin;
        if (std::abs(p.x()) <= edge - margin && std::abs(p.y()) <= edge - margin)
            ids.push_back(i);
    }
    return ids;
}

/// Index of the node nearest to `p`.
inline Label nearest(const Cloud& c, const Vector& p) {
    Label best = 0;
    for (Label i = 1; i < c.size(); ++i)
        if ((c.x[static_cast<std::size_t>(i)] - p).norm() <
            (c.x[static_cast<std::size_t>(best)] - p).norm())
            best = i;
    return best;
}

inline std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}

} // namespace fvp::test
