#include "libfvp/Dimension.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/preprocessing/Scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fvp {

ControlVolume controlVolume(int d, double dl) {
    FVP_CHECK(dl > 0.0 && std::isfinite(dl),
              Error(fmt::format("particle spacing must be positive and finite, got {}", dl),
                    "FVP control volume", "give the initial particle spacing dl in metres"));
    ControlVolume cv;
    cv.dimension = d;
    cv.spacing = dl;
    switch (d) {
    case 2:
        cv.volume = dl * dl;
        cv.radius = dl / std::sqrt(std::numbers::pi);
        cv.surface = 2.0 * std::numbers::pi * cv.radius;
        break;
    case 3:
        cv.volume = dl * dl * dl;
        cv.radius = std::cbrt(3.0 / (4.0 * std::numbers::pi)) * dl;
        cv.surface = 4.0 * std::numbers::pi * cv.radius * cv.radius;
        break;
    default:
        throw Error(
            fmt::format("the FVP control volume is defined for 2 and 3 dimensions, not {}", d),
            "FVP control volume");
    }
    return cv;
}

int latticeHalfWidth(double reOverDl) {
    // Nodes with r < reOverDl dl have |k_a| < reOverDl, i.e. |k_a| <= ceil(reOverDl) - 1.
    return std::max(6, static_cast<int>(std::ceil(reOverDl)));
}

std::vector<Vector> perfectLattice(double dl, int halfWidth) {
    FVP_CHECK(halfWidth >= 1, InternalError("perfect lattice needs halfWidth >= 1"));
    const int side = 2 * halfWidth + 1;
    std::size_t count = 1;
    for (int a = 0; a < dim; ++a)
        count *= static_cast<std::size_t>(side);
    std::vector<Vector> nodes;
    nodes.reserve(count - 1);
    // Odometer over k in [-h, h]^dim, last axis fastest; works for any fvp::dim.
    std::array<int, dim> k;
    k.fill(-halfWidth);
    for (std::size_t n = 0; n < count; ++n) {
        bool centre = true;
        Vector x;
        for (int a = 0; a < dim; ++a) {
            const auto ua = static_cast<std::size_t>(a);
            centre = centre && k[ua] == 0;
            x[a] = static_cast<double>(k[ua]) * dl;
        }
        if (!centre)
            nodes.push_back(x);
        for (int a = dim - 1; a >= 0; --a) {
            const auto ua = static_cast<std::size_t>(a);
            if (++k[ua] <= halfWidth)
                break;
            k[ua] = -halfWidth;
        }
    }
    return nodes;
}

std::vector<Vector> triangularLattice(double dl, int halfWidth) {
    FVP_CHECK(halfWidth >= 1, InternalError("triangular lattice needs halfWidth >= 1"));
    FVP_CHECK(dim == 2, InternalError("the triangular lattice is two-dimensional"));
    // The rows are only sqrt(3)/2 a apart: two more rows (and nodes) than the square lattice's
    // half-width keep every node closer than halfWidth dl.
    const int h = halfWidth + 2;
    const TriangularLattice lattice(dl, Vector::Zero()); // the nodes particleGen places
    const double a = lattice.side, rowStep = lattice.row;
    std::vector<Vector> nodes;
    nodes.reserve(static_cast<std::size_t>((2 * h + 1) * (2 * h + 1)));
    for (int j = -h; j <= h; ++j)
        for (int i = -h; i <= h; ++i) {
            if (i == 0 && j == 0)
                continue;
            Vector x = Vector::Zero();
            x[0] = (static_cast<double>(i) + 0.5 * static_cast<double>(std::abs(j) % 2)) * a;
            x[1] = static_cast<double>(j) * rowStep;
            nodes.push_back(x);
        }
    return nodes;
}

} // namespace fvp
