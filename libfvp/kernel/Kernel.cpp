#include "libfvp/kernel/Kernel.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fvp {

ParameterSchema Kernel::commonSchema(const std::string& title) {
    ParameterSchema s(title);
    // Below 1 dl a lattice node has no neighbours (n0 = 0); above 10 dl the stencil is far
    // larger than any particle method uses and the lattice sums would be meaningless.
    // Dimensionless: no unit, shown as "-" like every ratio in the reference.
    s.real("reOverDl")
        .defaultValue(3.1)
        .min(1.0, false)
        .max(10.0)
        .doc("interaction radius r_e in units of the particle spacing dl");
    s.word("lattice")
        .options({"square", "triangular"})
        .defaultValue("square")
        .doc("the perfect lattice of n0, lambda and kappa_L (METHOD §2.2): the arrangement of "
             "the initial particles; triangular: equilateral, the square's area dl^2 per "
             "particle (2D; docs/validation/hydrostatic.md)");
    return s;
}

Kernel::Kernel(const ModelChoice& choice, double dl)
    : name_(choice.type), cv_(fvp::controlVolume(dl)) {
    // A ModelChoice built by hand (programmatic set-up) may carry no coefficients: then the
    // declared defaults apply.
    const ParameterValues defaults = commonSchema(choice.type).read(Dictionary());
    const ParameterValues& p = choice.coeffs ? *choice.coeffs : defaults;
    reOverDl_ = p.real("reOverDl");
    triangular_ = p.word("lattice") == "triangular";
    if (triangular_ && dim != 2)
        throw p.error("lattice", fmt::format("kernel '{}': the triangular lattice is 2D", name_),
                      "use lattice: square");
    re_ = reOverDl_ * dl;
}

const LatticeConstants& Kernel::lattice() const {
    FVP_CHECK(latticeReady_,
              InternalError(fmt::format("kernel '{}' did not compute its lattice constants", name_),
                            "fvpKernel", "call computeLatticeConstants() in its constructor"));
    return lattice_;
}

void Kernel::computeLatticeConstants() {
    const std::vector<Vector> nodes =
        triangular_ ? fvp::triangularLattice(cv_.spacing, latticeHalfWidth(reOverDl_))
                    : perfectLattice(cv_.spacing, latticeHalfWidth(reOverDl_));
    LatticeConstants c;
    double r2w = 0.0;
    double x2wOverR = 0.0;
    for (const Vector& x : nodes) {
        // The same distance formula as the neighbour list, so that an interior particle of a
        // lattice-shaped cloud sees exactly these neighbours.
        const double r = std::sqrt(x.dot(x));
        if (r >= re_)
            continue;
        const double w = weight(r);
        ++c.neighbours;
        c.n0 += w;
        r2w += r * r * w;
        x2wOverR += x[0] * x[0] * w / std::max(r, cv_.radius);
    }
    FVP_CHECK(c.n0 > 0.0,
              InternalError(fmt::format("kernel '{}' has n0 = {} on the lattice", name_, c.n0)));
    c.lambda = r2w / c.n0;
    c.laplacianX2 = cv_.surface / (cv_.volume * c.n0) * x2wOverR;
    c.kappaLattice = 2.0 / c.laplacianX2;
    lattice_ = c;
    latticeReady_ = true;
}

} // namespace fvp
