#include "libcore/neighbour/ClosePairs.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace fvp {

void forEachClosePair(std::span<const Vector> points, double distance,
                      const std::function<bool(std::size_t, std::size_t, double)>& f) {
    const std::size_t n = points.size();
    if (n < 2 || !(distance > 0))
        return;
    Vector lo = points.front();
    for (const Vector& p : points)
        lo = lo.cwiseMin(p);
    auto cellOf = [&](const Vector& p) {
        return std::pair<std::int64_t, std::int64_t>{
            static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / distance)),
            static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / distance))};
    };
    auto key = [](std::int64_t cx, std::int64_t cy) {
        return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint64_t>(cy);
    };
    // One chain of point indices per cell.
    std::unordered_map<std::uint64_t, std::size_t> head;
    head.reserve(n);
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::vector<std::size_t> next(n, none);
    for (std::size_t i = n; i-- > 0;) {
        const auto c = cellOf(points[i]);
        auto [it, inserted] = head.try_emplace(key(c.first, c.second), i);
        if (!inserted) {
            next[i] = it->second;
            it->second = i;
        }
    }
    const double d2 = distance * distance;
    for (std::size_t i = 0; i < n; ++i) {
        const auto c = cellOf(points[i]);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const auto it = head.find(key(c.first + dx, c.second + dy));
                if (it == head.end())
                    continue;
                for (std::size_t j = it->second; j != none; j = next[j]) {
                    if (j <= i)
                        continue;
                    const double r2 = (points[j] - points[i]).squaredNorm();
                    if (r2 < d2 && !f(i, j, std::sqrt(r2)))
                        return;
                }
            }
    }
}

} // namespace fvp
