#include "libfvp/operators/Operators.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"
#include "libfvp/kernel/Kernel.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>

namespace fvp {

namespace {

inline std::size_t at(Label i) {
    return static_cast<std::size_t>(i);
}

template <class T> void checkSize(std::span<T> a, Label n, const char* what) {
    FVP_CHECK(static_cast<Label>(a.size()) == n,
              InternalError(
                  fmt::format("FVP operator: {} has {} entries, expected {}", what, a.size(), n)));
}

/// The arrays of a neighbour list, resolved once per loop.
struct Lists {
    std::span<const Label> offsets;
    std::span<const Label> indices;
    std::span<const double> distances;
    std::span<const Vector> separations;
    std::span<const double> weights;
    std::span<const double> inverseDistances; ///< empty: divide here

    explicit Lists(const Stencil& s)
        : offsets(s.neighbours().offsets()), indices(s.neighbours().indices()),
          distances(s.neighbours().distances()), separations(s.neighbours().separations()),
          weights(s.weights()), inverseDistances(s.inverseDistances()) {}

    std::size_t begin(Label i) const { return at(offsets[at(i)]); }
    std::size_t end(Label i) const { return at(offsets[at(i) + 1]); }
    PairGeometry geometry(std::size_t k, const OperatorCoefficients& c) const {
        return pairGeometry(
            separations[k], distances[k], weights[k],
            inverseDistances.empty() ? inverseDistance(distances[k], c) : inverseDistances[k], c);
    }
};

/// Which particles enter one sum: the type table resolved to a bit mask once per loop.
struct Members {
    std::span<const std::int32_t> types;
    std::uint32_t mask;

    Members(const Stencil& s, Sum set) : types(s.types()), mask(sumMask(set)) {}
    bool operator()(Label i) const {
        // No type array: every particle is fluid (code 0).
        return types.empty() ? (mask & 1u) != 0 : inMask(mask, types[at(i)]);
    }
};

Sum viscousSum(WallSlip slip) {
    return slip == WallSlip::NoSlip ? Sum::ViscousNoSlip : Sum::ViscousFreeSlip;
}

/// The gradient of every form, with a per-pair factor (1 for a plain gradient, the density
/// weight for the pressure acceleration; factor(i) gives row i's factor as a function of j,
/// so that what depends on i alone is computed once per row) and an overall sign. One instantiation
/// per form keeps the pair loop free of the form switch.
template <GradientForm Form, class PairFactor>
Label gradientLoop(const Stencil& s, const OperatorCoefficients& c, std::span<const double> phi,
                   const PairFactor& factor, double sign, std::span<Vector> out) {
    const Lists l(s);
    const Members in(s, Sum::Pressure);
    const Label n = s.size();
    // Integer counts add associatively: the sum is thread-count independent.
    return parallelSum<Label>(n, useThreads(n), [&](Label i) -> Label {
        if (!in(i)) {
            out[at(i)] = Vector::Zero();
            return 0;
        }
        const double phiI = phi[at(i)];
        const auto rowFactor = factor(i);
        double ref = phiI;
        if constexpr (Form == GradientForm::Pmin || Form == GradientForm::PminCorrected) {
            // p^_i = min(p_i, min_j p_j) over the neighbours of the same sum (dummy excluded).
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    ref = std::min(ref, phi[at(j)]);
            }
        }
        constexpr bool correctedForm =
            Form == GradientForm::Corrected || Form == GradientForm::PminCorrected;
        Vector sum = Vector::Zero();
        Vector stencilAsymmetry = Vector::Zero(); // sum_j f (w/rbar) e, pmin_corrected only
        CorrectionMatrix b = CorrectionMatrix::Zero();
        for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
            const Label j = l.indices[k];
            if (!in(j))
                continue;
            const PairGeometry g = l.geometry(k, c);
            const double f = rowFactor(j);
            if constexpr (Form == GradientForm::PaperLiteral) {
                sum += f * pair::gradientLiteral(g, phiI, phi[at(j)], c.radius);
            } else if constexpr (Form == GradientForm::PminCorrected) {
                sum += f * pair::gradient(g, phi[at(j)], phiI);
                stencilAsymmetry += f * pair::gradient(g, 1.0, 0.0);
            } else {
                sum += f * pair::gradient(g, phi[at(j)], ref);
            }
            if constexpr (correctedForm)
                b += pair::correctionMatrix(g);
        }
        // pmin_corrected: pmin = diff + (phi_i - phi^_i) sum_j (w/rbar) e; the diff part is
        // corrected, the repulsion kept as it is.
        Vector repulsion = Vector::Zero();
        if constexpr (Form == GradientForm::PminCorrected)
            repulsion = ((phiI - ref) * c.gradient) * stencilAsymmetry;
        if constexpr (Form == GradientForm::PaperLiteral) {
            out[at(i)] = (sign * c.surface) * sum;
        } else if constexpr (correctedForm) {
            Eigen::SelfAdjointEigenSolver<CorrectionMatrix> eigen;
            eigen.computeDirect(b, Eigen::EigenvaluesOnly);
            if (eigen.eigenvalues()(0) >= c.minEigenvalue) {
                out[at(i)] = sign * (b.inverse() * sum + repulsion);
            } else {
                // Truncated stencil (free surface, wall with dummy excluded): B_i is near
                // singular and its inverse would amplify noise; METHOD §12 falls back to diff
                // (pmin_corrected to pmin).
                out[at(i)] = sign * (c.gradient * sum + repulsion);
                return 1;
            }
        } else {
            out[at(i)] = (sign * c.gradient) * sum;
        }
        return 0;
    });
}

template <class PairFactor>
GradientStats dispatchGradient(const Stencil& s, const OperatorCoefficients& c, GradientForm form,
                               std::span<const double> phi, const PairFactor& factor, double sign,
                               std::span<Vector> out) {
    GradientStats stats;
    switch (form) {
    case GradientForm::Pmin:
        stats.fallbacks = gradientLoop<GradientForm::Pmin>(s, c, phi, factor, sign, out);
        break;
    case GradientForm::Diff:
        stats.fallbacks = gradientLoop<GradientForm::Diff>(s, c, phi, factor, sign, out);
        break;
    case GradientForm::PaperLiteral:
        stats.fallbacks = gradientLoop<GradientForm::PaperLiteral>(s, c, phi, factor, sign, out);
        break;
    case GradientForm::Corrected:
        stats.fallbacks = gradientLoop<GradientForm::Corrected>(s, c, phi, factor, sign, out);
        break;
    case GradientForm::PminCorrected:
        stats.fallbacks = gradientLoop<GradientForm::PminCorrected>(s, c, phi, factor, sign, out);
        break;
    }
    return stats;
}

} // namespace

Stencil::Stencil(const NeighbourList& neighbours, std::span<const double> weights,
                 std::span<const std::int32_t> types, std::span<const double> inverseDistances)
    : neighbours_(&neighbours), weights_(weights), types_(types),
      inverseDistances_(inverseDistances) {
    FVP_CHECK(neighbours.hasDistances() && neighbours.hasSeparations(),
              InternalError("FVP operators need a neighbour list built with distances and "
                            "separations"));
    checkSize(weights, neighbours.totalPairs(), "the pair-weight array");
    if (!types.empty())
        checkSize(types, neighbours.size(), "the particle-type array");
    if (!inverseDistances.empty())
        checkSize(inverseDistances, neighbours.totalPairs(), "the inverse-distance array");
}

namespace ops {

void pairWeights(const Kernel& kernel, const NeighbourList& neighbours, std::span<double> w) {
    std::vector<Label> cursor;
    pairWeights(kernel, neighbours, w, cursor);
}

void pairWeights(const Kernel& kernel, const NeighbourList& neighbours, std::span<double> w,
                 std::vector<Label>& cursor) {
    FVP_CHECK(neighbours.hasDistances(),
              InternalError("pair weights need a neighbour list built with distances"));
    checkSize(w, neighbours.totalPairs(), "the pair-weight array");
    const std::span<const double> r = neighbours.distances();
    const std::span<const Label> offsets = neighbours.offsets();
    const std::span<const Label> indices = neighbours.indices();
    const Label np = neighbours.size();
    // The kernel (an asin per pair for fvpAsin) is the costly part: it is evaluated once per
    // unordered pair, on i -> j with j > i, and copied to j -> i. Both directions hold the same
    // distance bitwise (the neighbour list squares the components of x_j - x_i, or of its
    // periodic image), so the copy is the value the kernel would give.
    parallelFor(np, useThreads(np), [&](Label i) {
        for (std::size_t k = at(offsets[at(i)]); k < at(offsets[at(i) + 1]); ++k)
            if (indices[k] > i)
                w[k] = kernel.weight(r[k]);
    });
    // Rows list their neighbours in ascending order. A lower entry without its reverse (a
    // list that is not symmetric) is evaluated. Either way below, each lower entry gets the
    // same value, so the weights do not depend on the thread count.
    if (enterParallelRegion(useThreads(np))) {
        // Threads: each lower entry i -> j (j < i) finds its reverse in row j by bisection, so
        // that every row fills itself (2.5 % more instructions for the step than the cursor).
        parallelFor(np, true, [&](Label i) {
            for (std::size_t k = at(offsets[at(i)]); k < at(offsets[at(i) + 1]) && indices[k] <= i;
                 ++k) {
                const Label j = indices[k];
                const auto rowJ = indices.begin() + offsets[at(j)];
                const auto endJ = indices.begin() + offsets[at(j) + 1];
                const auto reverse = j < i ? std::lower_bound(rowJ, endJ, i) : endJ;
                w[k] = reverse != endJ && *reverse == i ? w[at(reverse - indices.begin())]
                                                        : kernel.weight(r[k]);
            }
        });
        return;
    }
    // One thread: the reverse pairs j -> i (j > i) are met in the order of their rows' entries
    // when i ascends, so one cursor per row finds them without a search. A row's entries below
    // its cursor were copied; the rest of its lower entries are evaluated.
    assignWithSlack(cursor, offsets.begin(), offsets.end() - 1);
    for (Label i = 0; i < np; ++i)
        for (std::size_t k = at(offsets[at(i)]); k < at(offsets[at(i) + 1]); ++k) {
            const Label j = indices[k];
            if (j <= i)
                continue;
            Label& c = cursor[at(j)];
            if (c < offsets[at(j) + 1] && indices[at(c)] == i)
                w[at(c++)] = w[k];
        }
    for (Label i = 0; i < np; ++i)
        for (std::size_t k = at(cursor[at(i)]); k < at(offsets[at(i) + 1]) && indices[k] <= i; ++k)
            w[k] = kernel.weight(r[k]);
}

void inverseDistances(const NeighbourList& neighbours, const OperatorCoefficients& c,
                      std::span<double> invR) {
    checkSize(invR, neighbours.totalPairs(), "the inverse-distance array");
    const std::span<const double> r = neighbours.distances();
    const auto pairs = static_cast<Label>(r.size());
    parallelFor(pairs, useThreads(pairs / 40),
                [&](Label k) { invR[at(k)] = inverseDistance(r[at(k)], c); });
}

void numberDensity(const Stencil& s, std::span<double> n) {
    const Label np = s.size();
    checkSize(n, np, "the number-density array");
    const Lists l(s);
    const Members in(s, Sum::NumberDensity);
    parallelFor(np, useThreads(np), [&](Label i) {
        double sum = 0.0;
        if (in(i))
            for (std::size_t k = l.begin(i); k < l.end(i); ++k)
                if (in(l.indices[k]))
                    sum += l.weights[k];
        n[at(i)] = sum;
    });
}

GradientStats gradient(const Stencil& s, const OperatorCoefficients& c, GradientForm form,
                       std::span<const double> phi, std::span<Vector> grad) {
    checkSize(phi, s.size(), "the field");
    checkSize(grad, s.size(), "the gradient array");
    const auto one = [](Label) { return [](Label) { return 1.0; }; };
    return dispatchGradient(s, c, form, phi, one, 1.0, grad);
}

GradientStats pressureAcceleration(const Stencil& s, const OperatorCoefficients& c,
                                   GradientForm form, GradientDensity density,
                                   std::span<const double> p, std::span<const double> rho,
                                   std::span<Vector> a) {
    checkSize(p, s.size(), "the pressure array");
    checkSize(rho, s.size(), "the density array");
    checkSize(a, s.size(), "the acceleration array");
    if (density == GradientDensity::Pair) {
        const auto pairRho = [rho](Label i) {
            return [rho, mean = pair::RowDensityWeight(rho[at(i)])](Label j) {
                return mean(rho[at(j)]);
            };
        };
        return dispatchGradient(s, c, form, p, pairRho, -1.0, a);
    }
    const auto ownRho = [rho](Label i) {
        return [inverse = 1.0 / rho[at(i)]](Label) { return inverse; };
    };
    return dispatchGradient(s, c, form, p, ownRho, -1.0, a);
}

void divergence(const Stencil& s, const OperatorCoefficients& c, std::span<const Vector> u,
                std::span<double> div) {
    const Label n = s.size();
    checkSize(u, n, "the velocity array");
    checkSize(div, n, "the divergence array");
    const Lists l(s);
    const Members in(s, Sum::Pressure);
    parallelFor(n, useThreads(n), [&](Label i) {
        double sum = 0.0;
        if (in(i)) {
            const Vector& uI = u[at(i)];
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    sum += pair::divergence(l.geometry(k, c), uI, u[at(j)]);
            }
        }
        div[at(i)] = c.gradient * sum;
    });
}

void laplacian(const Stencil& s, const OperatorCoefficients& c, Sum set,
               std::span<const double> phi, std::span<double> lap) {
    const Label n = s.size();
    checkSize(phi, n, "the field");
    checkSize(lap, n, "the Laplacian array");
    const Lists l(s);
    const Members in(s, set);
    parallelFor(n, useThreads(n), [&](Label i) {
        double sum = 0.0;
        if (in(i)) {
            const double phiI = phi[at(i)];
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    sum += pair::laplacian(l.geometry(k, c), phiI, phi[at(j)]);
            }
        }
        lap[at(i)] = c.laplacian * sum;
    });
}

void ppeCoefficients(const Stencil& s, const OperatorCoefficients& c, std::span<const double> rho,
                     std::span<double> a) {
    const Label n = s.size();
    checkSize(rho, n, "the density array");
    checkSize(a, s.neighbours().totalPairs(), "the PPE coefficient array");
    const Lists l(s);
    const Members in(s, Sum::Pressure);
    parallelFor(n, useThreads(n), [&](Label i) {
        const bool inI = in(i);
        const pair::RowDensityWeight densityWeight(rho[at(i)]);
        for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
            const Label j = l.indices[k];
            a[k] = inI && in(j)
                       ? pair::ppeCoefficientOf(c, l.geometry(k, c), densityWeight(rho[at(j)]))
                       : 0.0;
        }
    });
}

void ppeOperator(const Stencil& s, const OperatorCoefficients& c, std::span<const double> rho,
                 std::span<const double> p, std::span<double> out) {
    const Label n = s.size();
    checkSize(rho, n, "the density array");
    checkSize(p, n, "the pressure array");
    checkSize(out, n, "the PPE operator array");
    const Lists l(s);
    const Members in(s, Sum::Pressure);
    parallelFor(n, useThreads(n), [&](Label i) {
        double sum = 0.0;
        if (in(i)) {
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    sum += pair::ppeCoefficient(c, l.geometry(k, c), rho[at(i)], rho[at(j)]) *
                           (p[at(j)] - p[at(i)]);
            }
        }
        out[at(i)] = sum;
    });
}

void viscousCoefficients(const Stencil& s, const OperatorCoefficients& c, WallSlip slip,
                         std::span<const double> mu, std::span<double> cij) {
    const Label n = s.size();
    checkSize(mu, n, "the viscosity array");
    checkSize(cij, s.neighbours().totalPairs(), "the viscous coefficient array");
    const Sum set = viscousSum(slip);
    const Lists l(s);
    const Members in(s, set);
    parallelFor(n, useThreads(n), [&](Label i) {
        const bool inI = in(i);
        const pair::RowHarmonicMean muIJ(mu[at(i)]);
        for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
            const Label j = l.indices[k];
            cij[k] = inI && in(j) ? pair::viscousCoefficientOf(c, l.geometry(k, c), muIJ(mu[at(j)]))
                                  : 0.0;
        }
    });
}

void viscousTerm(const Stencil& s, const OperatorCoefficients& c, WallSlip slip,
                 std::span<const double> mu, std::span<const Vector> u, std::span<Vector> out) {
    const Label n = s.size();
    checkSize(mu, n, "the viscosity array");
    checkSize(u, n, "the velocity array");
    checkSize(out, n, "the viscous-term array");
    const Sum set = viscousSum(slip);
    const Lists l(s);
    const Members in(s, set);
    parallelFor(n, useThreads(n), [&](Label i) {
        Vector sum = Vector::Zero();
        if (in(i)) {
            const Vector& uI = u[at(i)];
            const pair::RowHarmonicMean muIJ(mu[at(i)]);
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    sum += pair::viscousCoefficientOf(c, l.geometry(k, c), muIJ(mu[at(j)])) *
                           (u[at(j)] - uI);
            }
        }
        out[at(i)] = sum;
    });
}

void viscousTerm(const Stencil& s, std::span<const double> cij, std::span<const Vector> u,
                 std::span<Vector> out) {
    const Label n = s.size();
    checkSize(cij, s.neighbours().totalPairs(), "the viscous coefficient array");
    checkSize(u, n, "the velocity array");
    checkSize(out, n, "the viscous-term array");
    const Lists l(s);
    parallelFor(n, useThreads(n), [&](Label i) {
        Vector sum = Vector::Zero();
        const Vector& uI = u[at(i)];
        // c_ij = 0 outside the viscous sum: skipping those pairs is what the other overload's
        // membership test does.
        for (std::size_t k = l.begin(i); k < l.end(i); ++k)
            if (cij[k] != 0.0)
                sum += cij[k] * (u[at(l.indices[k])] - uI);
        out[at(i)] = sum;
    });
}

void numberDensityRate(const Stencil& s, const Kernel& kernel, const OperatorCoefficients& c,
                       std::span<const Vector> u, std::span<double> rate) {
    const Label n = s.size();
    checkSize(u, n, "the velocity array");
    checkSize(rate, n, "the number-density-rate array");
    const Lists l(s);
    const Members in(s, Sum::NumberDensity);
    parallelFor(n, useThreads(n), [&](Label i) {
        double sum = 0.0;
        if (in(i)) {
            const Vector& uI = u[at(i)];
            for (std::size_t k = l.begin(i); k < l.end(i); ++k) {
                const Label j = l.indices[k];
                if (in(j))
                    sum += pair::numberDensityRate(l.geometry(k, c),
                                                   kernel.derivative(l.distances[k]), uI, u[at(j)]);
            }
        }
        rate[at(i)] = sum;
    });
}

} // namespace ops

} // namespace fvp
