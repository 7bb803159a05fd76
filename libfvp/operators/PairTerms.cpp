#include "libfvp/operators/PairTerms.hpp"

#include "libfvp/kernel/Kernel.hpp"

namespace fvp {

OperatorCoefficients operatorCoefficients(const Kernel& kernel, LaplacianNormalisation norm) {
    const ControlVolume& cv = kernel.controlVolume();
    const LatticeConstants& lattice = kernel.lattice();
    OperatorCoefficients c;
    c.radius = cv.radius;
    c.invRadius = 1.0 / cv.radius;
    c.coincident = 1.0e-12 * cv.spacing;
    c.n0 = lattice.n0;
    // Literally S R / (V n0) (= d / n0 up to rounding), as METHOD §11.1 asks for any d.
    c.gradient = cv.surface * cv.radius / (cv.volume * lattice.n0);
    c.surface = cv.surface / (cv.volume * lattice.n0);
    c.kappaL = norm == LaplacianNormalisation::Lattice ? lattice.kappaLattice : 1.0;
    c.laplacian = c.kappaL * c.surface;
    c.minEigenvalue = 0.2 * lattice.n0 / static_cast<double>(cv.dimension);
    return c;
}

} // namespace fvp
