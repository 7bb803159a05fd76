#include "libcore/preprocessing/Scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace fvp {

TriangularLattice::TriangularLattice(double dl, const Vector& o)
    : side(dl * std::pow(4.0 / 3.0, 0.25)), row(side * std::sqrt(3.0) / 2.0), origin(o) {}

long TriangularLattice::firstRowAbove(double y) const {
    // The smallest j with y0 + (j + 1/2) h > y.
    return static_cast<long>(std::floor((y - origin.y()) / row - 0.5)) + 1;
}

double TriangularLattice::rowY(long j) const {
    return origin.y() + (static_cast<double>(j) + 0.5) * row;
}

double TriangularLattice::rowShift(long j) {
    return 0.25 + 0.5 * static_cast<double>(((j % 2) + 2) % 2);
}

double TriangularLattice::nodeX(long i, long j) const {
    return origin.x() + (static_cast<double>(i) + rowShift(j)) * side;
}

long TriangularLattice::firstNodeRightOf(double x, long j) const {
    return static_cast<long>(std::floor((x - origin.x()) / side - rowShift(j))) + 1;
}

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

std::int32_t Scene::addGroup(const std::string& name) {
    if (findGroup(name) >= 0)
        throw Error(fmt::format("boundary group '{}' exists already", name), {},
                    "give every generator that makes boundary particles its own name");
    groups.push_back(name);
    return static_cast<std::int32_t>(groups.size() - 1);
}

std::int32_t Scene::findGroup(const std::string& name) const {
    for (std::size_t g = 0; g < groups.size(); ++g)
        if (groups[g] == name)
            return static_cast<std::int32_t>(g);
    return -1;
}

std::pair<long, long> firstParticleOverlap(const std::vector<ParticleSpec>& particles,
                                           double minDistance) {
    const long n = static_cast<long>(particles.size());
    if (n < 2 || !(minDistance > 0))
        return {-1, -1};
    Vector lo = particles.front().position;
    for (const auto& p : particles)
        lo = lo.cwiseMin(p.position);
    // Cells of size minDistance: a pair closer than that lies in the same or adjacent cells.
    // Hashed (the particles may be spread over a large box); one chain per cell, in index order.
    const double h = minDistance;
    auto cellOf = [&](const Vector& p) {
        return std::pair<std::int64_t, std::int64_t>{
            static_cast<std::int64_t>(std::floor((p.x() - lo.x()) / h)),
            static_cast<std::int64_t>(std::floor((p.y() - lo.y()) / h))};
    };
    auto key = [](std::int64_t cx, std::int64_t cy) {
        return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint64_t>(cy);
    };
    std::unordered_map<std::uint64_t, long> head;
    head.reserve(static_cast<std::size_t>(n));
    std::vector<long> next(static_cast<std::size_t>(n), -1);
    for (long i = n - 1; i >= 0; --i) {
        const auto c = cellOf(particles[static_cast<std::size_t>(i)].position);
        auto [it, inserted] = head.try_emplace(key(c.first, c.second), i);
        if (!inserted) {
            next[static_cast<std::size_t>(i)] = it->second;
            it->second = i;
        }
    }
    const double h2 = minDistance * minDistance;
    for (long i = 0; i < n; ++i) {
        const Vector& pi = particles[static_cast<std::size_t>(i)].position;
        const auto c = cellOf(pi);
        long best = -1;
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                auto it = head.find(key(c.first + dx, c.second + dy));
                if (it == head.end())
                    continue;
                for (long j = it->second; j >= 0; j = next[static_cast<std::size_t>(j)]) {
                    if (j <= i || (best >= 0 && j >= best))
                        continue;
                    if ((particles[static_cast<std::size_t>(j)].position - pi).squaredNorm() < h2)
                        best = j;
                }
            }
        if (best >= 0)
            return {i, best};
    }
    return {-1, -1};
}

InputError SceneGenerator::error(const std::string& key, const std::string& what,
                                 const std::string& hint) const {
    if (choice_.coeffs && choice_.coeffs->has(key))
        return choice_.coeffs->error(key, what, hint);
    return choice_.dict.error(what, hint);
}

double SceneGenerator::spacing(const Scene& scene) const {
    if (!(scene.spacing > 0))
        throw choice_.dict.error(
            fmt::format("generator '{}' ({}) makes particles, but the particle spacing is not set",
                        name_, choice_.type),
            "add 'spacing: <dl in m>' at the top level of system/particleGenDict.yaml, e.g. "
            "spacing: 0.001");
    return scene.spacing;
}

long SceneGenerator::wholeCells(double from, double to, double dl, const std::string& key,
                                const std::string& fromName, const std::string& toName) const {
    const double length = to - from;
    const double cells = length / dl;
    constexpr double tolerance = 1e-6;
    if (!(cells >= 1.0 - tolerance))
        throw error(key,
                    fmt::format("{} - {} = {:.6g} m is less than one particle spacing ({:.6g} m): "
                                "the generator would make no particles",
                                toName, fromName, length, dl),
                    fmt::format("make {} larger than {} = {:.6g} m by a whole number of spacings",
                                toName, fromName, from));
    checkParticleCount(cells, key);
    const double whole = std::round(cells);
    if (std::abs(cells - whole) > tolerance) {
        const double below = std::floor(cells), excess = cells - below;
        throw error(key,
                    fmt::format("{} - {} = {:.6g} m is not a whole number of particle spacings: "
                                "{:.6g} dl, {:.6g} dl ({:.3g} m) more than {:.0f} (dl = {:.6g} m)",
                                toName, fromName, length, cells, excess, excess * dl, below, dl),
                    fmt::format("the lattice is cell-centred: make {} - {} a multiple of the "
                                "spacing, e.g. {} = {:.6g} or {:.6g}",
                                toName, fromName, toName, from + below * dl,
                                from + (below + 1) * dl));
    }
    return static_cast<long>(whole);
}

void SceneGenerator::checkParticleCount(double count, const std::string& key) const {
    if (count > maxGeneratorParticles)
        throw error(key,
                    fmt::format("generator '{}' ({}) would make {:.3g} particles, more than the "
                                "{:.0e} one generator may make",
                                name_, choice_.type, count, maxGeneratorParticles),
                    "check the spacing and the geometry (both in m; spacing: 1.0e-3 is 1 mm)");
}

std::int32_t SceneGenerator::addGroup(Scene& scene, const std::string& group) const {
    if (scene.findGroup(group) >= 0)
        throw choice_.dict.error(
            fmt::format("generator '{}' makes the boundary group '{}', which an earlier "
                        "generator made already",
                        name_, group),
            "rename one of the generators");
    return scene.addGroup(group);
}

} // namespace fvp
