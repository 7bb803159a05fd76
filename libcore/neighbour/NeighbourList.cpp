#include "libcore/neighbour/NeighbourList.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

#include "libcore/util/OpenMP.hpp"
#include "libcore/util/WorkArrays.hpp"

namespace fvp {

namespace {

/// The cells of the stencil along one axis: up to 5 coordinates, ascending, no repeats.
struct AxisCells {
    std::array<Label, 5> c{};
    int count = 0;
};

/// Cells centre - below .. centre + above along an axis of n cells: clamped to [0, n-1] on a
/// bounded axis; on a periodic axis wrapped modulo n, every cell of the axis once when the
/// stencil is as long as the axis, then sorted.
inline AxisCells axisCells(Label centre, Label below, Label above, Label n, bool periodic) {
    AxisCells a;
    if (!periodic) {
        for (Label c = std::max<Label>(centre - below, 0); c <= std::min(centre + above, n - 1);
             ++c)
            a.c[static_cast<std::size_t>(a.count++)] = c;
        return a;
    }
    if (below + above + 1 >= n) {
        for (Label c = 0; c < n; ++c)
            a.c[static_cast<std::size_t>(a.count++)] = c;
        return a;
    }
    for (Label c = centre - below; c <= centre + above; ++c)
        a.c[static_cast<std::size_t>(a.count++)] = ((c % n) + n) % n;
    std::sort(a.c.begin(), a.c.begin() + a.count);
    return a;
}

/// Call f(kBegin, kEnd) for every stencil row around particle i (position xi, cell `cell`), in
/// ascending cell order; [kBegin, kEnd) is a range of positions in cells.sortedIndices()
/// (ordered by cell, then by index). A row spans consecutive cells along axis 0 (a stencil
/// that wraps around a periodic axis 0 gives two rows per line).
///
/// The stencil is +/-1 cell on each axis, widened by one cell on the side of a face that xi
/// lies within `slack` (in cell units) of. Rounding in (x - xmin)/h can put two points closer
/// than h two cells apart only when both lie that close to a face, so the widened stencil makes
/// the candidate search exact, for any position, at the cost of a few extra rows for a
/// vanishing fraction (~2 slack) of the particles. On a periodic axis the stencil wraps and
/// never visits a cell twice.
template <class F>
inline void forEachStencilRow(const CellList& cells, const Vector& xi, Label cell,
                              const std::array<double, dim>& slack, F&& f) {
    using Coords = CellList::CellCoords;
    const Coords centre = cells.cellCoords(cell);
    const Coords& n = cells.cellsPerAxis();
    const PeriodicBox& box = cells.periodicBox();
    const std::span<const Label> start = cells.cellStart();
    std::array<AxisCells, dim> axis{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k) {
        const double frac =
            cells.gridCoordinate(xi, static_cast<int>(k)) - static_cast<double>(centre[k]);
        axis[k] = axisCells(centre[k], frac < slack[k] ? 2 : 1, frac > 1.0 - slack[k] ? 2 : 1, n[k],
                            box.periodic(static_cast<int>(k)));
    }
    // Odometer over axes 1..dim-1 with axis 1 fastest: rows come in ascending cell order.
    std::array<int, dim> pos{};
    while (true) {
        Coords row{};
        for (std::size_t k = 1; k < static_cast<std::size_t>(dim); ++k)
            row[k] = axis[k].c[static_cast<std::size_t>(pos[k])];
        // Runs of consecutive cells along axis 0.
        const AxisCells& a0 = axis[0];
        int m = 0;
        while (m < a0.count) {
            int e = m;
            while (e + 1 < a0.count &&
                   a0.c[static_cast<std::size_t>(e + 1)] == a0.c[static_cast<std::size_t>(e)] + 1)
                ++e;
            Coords first = row;
            Coords last = row;
            first[0] = a0.c[static_cast<std::size_t>(m)];
            last[0] = a0.c[static_cast<std::size_t>(e)];
            f(start[static_cast<std::size_t>(cells.cellIndex(first))],
              start[static_cast<std::size_t>(cells.cellIndex(last)) + 1]);
            m = e + 1;
        }
        std::size_t k = 1;
        for (; k < static_cast<std::size_t>(dim); ++k) {
            if (++pos[k] < axis[k].count)
                break;
            pos[k] = 0;
        }
        if (k == static_cast<std::size_t>(dim))
            return;
    }
}

/// Separation components x_j - x_i without periodic axes.
struct PlainMetric {
    double component(const Vector& xi, const Vector& xj, int k) const { return xj[k] - xi[k]; }
};

/// Minimum-image separation components for positions inside the periodic box (|d| < L on a
/// periodic axis, so one shift by L suffices; the same value as PeriodicBox::minimumImage
/// for every pair closer than L/2).
struct PeriodicMetric {
    std::array<double, dim> period{}, half{};
    std::array<bool, dim> periodic{};
    double component(const Vector& xi, const Vector& xj, int k) const {
        const auto ku = static_cast<std::size_t>(k);
        double d = xj[k] - xi[k];
        if (periodic[ku]) {
            d -= d > half[ku] ? period[ku] : 0.0;
            d += d < -half[ku] ? period[ku] : 0.0;
        }
        return d;
    }
};

/// The minimum-image metric of `box`; its periods must exceed 2 radius (else the image of a
/// neighbour is not unique).
PeriodicMetric periodicMetricOf(const PeriodicBox& box, double radius) {
    PeriodicMetric metric;
    for (int k = 0; k < dim; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        if (!box.periodic(k))
            continue;
        FVP_CHECK(box.length(k) > 2.0 * radius,
                  Error(fmt::format("neighbour list: the period {:.9g} m along axis {} is not "
                                    "longer than twice the radius {:.9g} m, so the minimum image "
                                    "of a neighbour is not unique",
                                    box.length(k), k, radius),
                        "NeighbourList::build",
                        "make the periodic box longer than 2 r_e on every periodic axis"));
        metric.periodic[ku] = true;
        metric.period[ku] = box.length(k);
        metric.half[ku] = 0.5 * box.length(k);
    }
    return metric;
}

/// Squared distance |x_j - x_i|^2 with the components summed in axis order.
template <class Metric>
inline double squaredDistance(const Metric& metric, const Vector& xi, const Vector& xj) {
    double r2 = 0.0;
    for (int k = 0; k < dim; ++k) {
        const double d = metric.component(xi, xj, k);
        r2 += d * d;
    }
    return r2;
}

/// The neighbour predicate of the header, fl(sqrt(r2)) < radius, as one comparison: sqrt is
/// correctly rounded and monotone, so the predicate holds exactly for r2 <= the returned value
/// (the largest double whose square root rounds below the radius; within an ulp of radius^2).
inline double largestSquaredDistanceBelow(double radius) {
    double r2 = radius * radius;
    while (r2 > 0.0 && std::sqrt(r2) >= radius)
        r2 = std::nextafter(r2, 0.0);
    while (std::sqrt(std::nextafter(r2, great)) < radius)
        r2 = std::nextafter(r2, great);
    return r2;
}

/// Upper bound of the OpenMP team size, and this thread's index in the team.
inline std::size_t maxThreads() {
#ifdef _OPENMP
    return static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
#else
    return 1;
#endif
}

inline std::size_t threadIndex() {
#ifdef _OPENMP
    return static_cast<std::size_t>(omp_get_thread_num());
#else
    return 0;
#endif
}

} // namespace

void NeighbourList::reservePairs(std::size_t total) {
    // Grow the pair storage with slack, never shrink it (no allocation in steady state).
    const auto ensure = [total](auto& vec) {
        if (vec.size() < total) {
            if (vec.capacity() < total)
                vec.reserve(total + total / 8);
            vec.resize(total);
        }
    };
    ensure(indices_);
    if (hasDistances_)
        ensure(distances_);
    if (hasSeparations_)
        ensure(separations_);
}

void NeighbourList::build(const CellList& cells, std::span<const Vector> positions, double radius,
                          std::span<const std::uint8_t> active) {
    build(cells, positions, radius, active, Options{});
}

void NeighbourList::build(const CellList& cells, std::span<const Vector> positions, double radius,
                          std::span<const std::uint8_t> active, const Options& options) {
    const std::size_t n = positions.size();
    FVP_CHECK(static_cast<Label>(n) == cells.size(),
              InternalError(fmt::format("neighbour list: {} positions for a cell list of {} "
                                        "particles",
                                        n, cells.size()),
                            "NeighbourList::build",
                            "rebuild the cell list from the current positions first"));
    FVP_CHECK(std::isfinite(radius) && radius > 0.0,
              InternalError(fmt::format("neighbour list: the radius {} m is not a positive "
                                        "finite length",
                                        radius),
                            "NeighbourList::build", "pass the interaction radius r_e (m)"));
    FVP_CHECK(n == 0 || cells.cellSize() >= radius,
              InternalError(fmt::format("neighbour list: the cell size {:.9g} m is smaller than "
                                        "the radius {:.9g} m, so the +/-1 cell stencil would miss "
                                        "neighbours",
                                        cells.cellSize(), radius),
                            "NeighbourList::build",
                            "build the CellList with a cell size >= the radius (e.g. r_e)"));
    FVP_CHECK(active.empty() || active.size() == n,
              InternalError(fmt::format("neighbour list: the activity mask has {} entries for {} "
                                        "particles",
                                        active.size(), n),
                            "NeighbourList::build",
                            "pass an empty mask (all active) or one byte per particle"));
    const PeriodicBox& box = cells.periodicBox();
    const PeriodicMetric periodicMetric = periodicMetricOf(box, radius);

    radius_ = radius;
    hasDistances_ = options.storeDistances;
    hasSeparations_ = options.storeSeparations;
    const double maxR2 = largestSquaredDistanceBelow(radius);
    const bool masked = !active.empty();
    const std::span<const Label> order = cells.sortedIndices();
    const auto nl = static_cast<Label>(n);
    const bool fvpParallel = useThreads(nl);

    // Face slack in cell units: 8 u (n_k + 1) bounds twice the rounding error of the grid
    // coordinate (x - xmin)/h <= n_k and of the pair distance (u = unit roundoff).
    std::array<double, dim> slack{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(dim); ++k)
        slack[k] = 8.0 * (0.5 * std::numeric_limits<double>::epsilon()) *
                   (static_cast<double>(cells.cellsPerAxis()[k]) + 1.0);

    offsets_.resize(n + 1);
    offsets_[0] = 0;
    sortedPositions_.resize(n);
    if (masked)
        sortedActive_.resize(n);

    // Pass 0: positions (and activity) in cell order, so that every stencil row is one
    // contiguous run of memory whatever the particle order.
    Vector* const xs = sortedPositions_.data();
    std::uint8_t* const as = masked ? sortedActive_.data() : nullptr;
    parallelFor(nl, fvpParallel, [&](Label k) {
        const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
        xs[k] = positions[i];
        if (as)
            as[k] = active[i] != 0 ? 1 : 0;
    });

    // Passes 1 and 2, with the metric of the box: plain differences without periodic axes (the
    // original arithmetic, bitwise), minimum images with them.
    std::atomic<bool> passesDisagree{false};
    const auto countAndFill = [&](const auto& metric) {
        // A copy local to this generic lambda: clang 14 cannot capture the enclosing function's
        // maxR2 into the OpenMP regions below ("reference to local variable declared in
        // enclosing function").
        const double r2Limit = maxR2;
        // Pass 1: count. Particles are visited in cell order (k) for locality; each writes only its
        // own count, so the result does not depend on the schedule. Branch-free: the particle
        // itself (r2 = 0) is counted and taken off at the end.
        parallelFor(nl, fvpParallel, [&](Label k) {
            const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
            Label count = 0;
            if (!as || as[k]) {
                const Vector xi = xs[k];
                forEachStencilRow(
                    cells, xi, cells.cellOf(static_cast<Label>(i)), slack, [&](Label b, Label e) {
                        // A local accumulator of exact small integers in double vectorises with
                        // SSE2 (an int64 sum of comparison results does not).
                        double rowCount = 0.0;
                        if (as) {
                            for (Label m = b; m < e; ++m)
                                rowCount +=
                                    ((squaredDistance(metric, xi, xs[m]) <= r2Limit) & (as[m] != 0))
                                        ? 1.0
                                        : 0.0;
                        } else {
                            for (Label m = b; m < e; ++m)
                                rowCount +=
                                    squaredDistance(metric, xi, xs[m]) <= r2Limit ? 1.0 : 0.0;
                        }
                        count += static_cast<Label>(rowCount);
                    });
                --count;
            }
            offsets_[i + 1] = count;
        });

        // Serial prefix sum (fixed order).
        Label maxCount = 0;
        for (std::size_t i = 0; i < n; ++i) {
            maxCount = std::max(maxCount, offsets_[i + 1]);
            offsets_[i + 1] += offsets_[i];
        }
        maxNeighbours_ = maxCount;
        const auto total = static_cast<std::size_t>(offsets_[n]);

        reservePairs(total);

        // Per-thread scratch for the cell-order positions m of one particle's neighbours.
        const auto stride = static_cast<std::size_t>(maxCount);
        if (scratch_.size() < maxThreads() * stride)
            resizeWithSlack(scratch_, maxThreads() * stride);

        // Pass 2: fill, sort each particle's neighbours, then store the geometry.
        Label* const indices = indices_.data();
        double* const distances = hasDistances_ ? distances_.data() : nullptr;
        Vector* const separations = hasSeparations_ ? separations_.data() : nullptr;
        const Label* const orderData = order.data();
        parallelFor(nl, fvpParallel, [&](Label k) {
            const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
            const Label begin = offsets_[i];
            const Label count = offsets_[i + 1] - begin;
            if (count == 0)
                return;
            const Vector xi = xs[k];
            Label* const seg = indices + begin;
            Label* const cand = scratch_.data() + threadIndex() * stride;
            // Branch-free compaction: every candidate m is written at the next free slot, which
            // only advances on a neighbour; once all `count` slots are final, writes go to a dummy.
            Label pos = 0;
            Label dummy = 0;
            forEachStencilRow(
                cells, xi, cells.cellOf(static_cast<Label>(i)), slack, [&](Label b, Label e) {
                    for (Label m = b; m < e; ++m) {
                        const bool accept = (squaredDistance(metric, xi, xs[m]) <= r2Limit) &
                                            (m != k) & (!as || as[m] != 0);
                        Label* const slot = pos < count ? cand + pos : &dummy;
                        *slot = m;
                        pos += static_cast<Label>(accept);
                    }
                });
            if (pos != count) [[unlikely]] // cannot happen unless the two passes round differently
                passesDisagree.store(true, std::memory_order_relaxed);
            for (Label p = 0; p < count; ++p)
                seg[p] = orderData[cand[p]];
            // Already ascending when the particles are ordered by cell (CellList::sortedOrder);
            // otherwise sort the candidates by original index (the keys are nearby in memory).
            if (!std::is_sorted(seg, seg + count)) {
                std::sort(cand, cand + count,
                          [orderData](Label a, Label b) { return orderData[a] < orderData[b]; });
                for (Label p = 0; p < count; ++p)
                    seg[p] = orderData[cand[p]];
            }
            // Geometry from the cell-ordered copy: the rows were just read, so these are cache hits
            // whatever the particle order.
            if (distances) {
                for (Label p = 0; p < count; ++p)
                    distances[begin + p] = std::sqrt(squaredDistance(metric, xi, xs[cand[p]]));
            }
            if (separations) {
                for (Label p = 0; p < count; ++p) {
                    const Vector& xj = xs[cand[p]];
                    for (int d = 0; d < dim; ++d)
                        separations[begin + p][d] = metric.component(xi, xj, d);
                }
            }
        });
    };
    if (box.any())
        countAndFill(periodicMetric);
    else
        countAndFill(PlainMetric{});
    FVP_CHECK(!passesDisagree.load(),
              InternalError("neighbour list: the count and fill passes found different neighbours",
                            "NeighbourList::build",
                            "the distance test must round identically in both passes: do not "
                            "compile libcore with -ffast-math or -ffp-contract=fast"));
}

void NeighbourList::filter(const NeighbourList& candidates, const PeriodicBox& box,
                           std::span<const Vector> positions, double radius,
                           std::span<const std::uint8_t> active, const Options& options) {
    const std::size_t n = positions.size();
    FVP_CHECK(static_cast<Label>(n) == candidates.size(),
              InternalError(fmt::format("neighbour list: {} positions for a candidate list of {} "
                                        "particles",
                                        n, candidates.size()),
                            "NeighbourList::filter", "rebuild the candidates for these particles"));
    FVP_CHECK(std::isfinite(radius) && radius > 0.0 && radius <= candidates.radius(),
              InternalError(fmt::format("neighbour list: the radius {} m is not a positive length "
                                        "within the candidates' radius {} m",
                                        radius, candidates.radius()),
                            "NeighbourList::filter",
                            "build the candidates with radius + skin, skin >= 0"));
    FVP_CHECK(active.empty() || active.size() == n,
              InternalError(fmt::format("neighbour list: the activity mask has {} entries for {} "
                                        "particles",
                                        active.size(), n),
                            "NeighbourList::filter",
                            "pass an empty mask (all active) or one byte per particle"));
    const PeriodicMetric periodicMetric = periodicMetricOf(box, radius);
    radius_ = radius;
    hasDistances_ = options.storeDistances;
    hasSeparations_ = options.storeSeparations;
    const double maxR2 = largestSquaredDistanceBelow(radius);
    const std::uint8_t* const as = active.empty() ? nullptr : active.data();
    const auto nl = static_cast<Label>(n);
    const bool fvpParallel = useThreads(nl);
    offsets_.resize(n + 1);
    offsets_[0] = 0;

    // The predicate, the distance and the separation are those of build(), evaluated on the
    // same values, and the candidates are ascending: the result is build()'s, bitwise.
    const auto countAndFill = [&](const auto& metric) {
        parallelFor(nl, fvpParallel, [&](Label i) {
            const auto iu = static_cast<std::size_t>(i);
            Label count = 0;
            if (!as || as[iu]) {
                const Vector xi = positions[iu];
                for (const Label j : candidates.neighbours(i))
                    count += static_cast<Label>(
                        (squaredDistance(metric, xi, positions[static_cast<std::size_t>(j)]) <=
                         maxR2) &
                        (!as || as[static_cast<std::size_t>(j)] != 0));
            }
            offsets_[iu + 1] = count;
        });
        Label maxCount = 0;
        for (std::size_t i = 0; i < n; ++i) {
            maxCount = std::max(maxCount, offsets_[i + 1]);
            offsets_[i + 1] += offsets_[i];
        }
        maxNeighbours_ = maxCount;
        reservePairs(static_cast<std::size_t>(offsets_[n]));

        Label* const indices = indices_.data();
        double* const distances = hasDistances_ ? distances_.data() : nullptr;
        Vector* const separations = hasSeparations_ ? separations_.data() : nullptr;
        parallelFor(nl, fvpParallel, [&](Label i) {
            const auto iu = static_cast<std::size_t>(i);
            auto p = static_cast<std::size_t>(offsets_[iu]);
            if (offsets_[iu + 1] == offsets_[iu])
                return;
            const Vector xi = positions[iu];
            for (const Label j : candidates.neighbours(i)) {
                const Vector& xj = positions[static_cast<std::size_t>(j)];
                const double r2 = squaredDistance(metric, xi, xj);
                if (!(r2 <= maxR2) || (as && as[static_cast<std::size_t>(j)] == 0))
                    continue;
                indices[p] = j;
                if (distances)
                    distances[p] = std::sqrt(r2);
                if (separations)
                    for (int d = 0; d < dim; ++d)
                        separations[p][d] = metric.component(xi, xj, d);
                ++p;
            }
        });
    };
    if (box.any())
        countAndFill(periodicMetric);
    else
        countAndFill(PlainMetric{});
}

} // namespace fvp
