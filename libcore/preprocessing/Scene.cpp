#include "libcore/preprocessing/Scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace fvp {

bool Box::contains(const Vector& p, double margin) const {
    for (int d = 0; d < dim; ++d)
        if (p[d] < min[d] - margin || p[d] > max[d] + margin)
            return false;
    return true;
}

std::pair<long, long> firstBodyOverlap(const std::vector<BodySpec>& bodies,
                                       double relativeTolerance) {
    if (bodies.size() < 2)
        return {-1, -1};
    double dmax = 0;
    Vector lo = bodies.front().position, hi = lo;
    for (const auto& b : bodies) {
        dmax = std::max(dmax, b.diameter);
        lo = lo.cwiseMin(b.position);
        hi = hi.cwiseMax(b.position);
    }
    const double h = std::max(dmax, 1e-300);
    // Sparse grid keyed by cell coordinates: bodies may be spread over a large box.
    std::map<std::pair<long, long>, std::vector<long>> cells;
    auto cellOf = [&](const Vector& p) {
        return std::pair<long, long>{static_cast<long>(std::floor((p.x() - lo.x()) / h)),
                                     static_cast<long>(std::floor((p.y() - lo.y()) / h))};
    };
    for (long i = 0; i < static_cast<long>(bodies.size()); ++i)
        cells[cellOf(bodies[static_cast<std::size_t>(i)].position)].push_back(i);
    std::pair<long, long> first{-1, -1};
    for (long i = 0; i < static_cast<long>(bodies.size()); ++i) {
        const auto& bi = bodies[static_cast<std::size_t>(i)];
        const auto c = cellOf(bi.position);
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy) {
                auto it = cells.find({c.first + dx, c.second + dy});
                if (it == cells.end())
                    continue;
                for (long j : it->second) {
                    if (j <= i)
                        continue;
                    const auto& bj = bodies[static_cast<std::size_t>(j)];
                    const double contact = 0.5 * (bi.diameter + bj.diameter);
                    const double allowed =
                        contact - relativeTolerance * std::min(bi.diameter, bj.diameter);
                    if ((bi.position - bj.position).norm() < allowed &&
                        (first.first < 0 || std::pair(i, j) < first))
                        first = {i, j};
                }
            }
    }
    return first;
}

InputError SceneGenerator::error(const std::string& key, const std::string& what,
                                 const std::string& hint) const {
    if (choice_.coeffs && choice_.coeffs->has(key))
        return choice_.coeffs->error(key, what, hint);
    return choice_.dict.error(what, hint);
}

} // namespace fvp
