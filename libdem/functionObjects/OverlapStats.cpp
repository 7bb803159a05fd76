#include "libdem/functionObjects/OverlapStats.hpp"

#include "libdem/solver/DemSystem.hpp"

#include <algorithm>

namespace fvp::dem {

OverlapStats::OverlapStats(const ModelChoice& choice, const FunctionObjectContext& context)
    : FunctionObject(choice, context) {}

void OverlapStats::execute(const RunState& state) {
    const DemSystem& dem = demSystemOf(state.module, name());
    if (!file_)
        file_ = std::make_unique<DatFile>(outputDir(state) / "overlapStats.dat",
                                          "contact overlap delta/D",
                                          std::vector<DatColumn>{{"maxStep", ""},
                                                                 {"max", ""},
                                                                 {"mean", ""},
                                                                 {"maxPair", ""},
                                                                 {"meanPair", ""},
                                                                 {"maxWall", ""},
                                                                 {"meanWall", ""},
                                                                 {"contacts", ""},
                                                                 {"maxSinceStart", ""}});
    double maxP = 0.0, sumP = 0.0, maxW = 0.0, sumW = 0.0;
    long nP = 0, nW = 0;
    for (const ContactInfo& c : dem.contacts()) {
        if (c.wall < 0) {
            maxP = std::max(maxP, c.relativeOverlap);
            sumP += c.relativeOverlap;
            ++nP;
        } else {
            maxW = std::max(maxW, c.relativeOverlap);
            sumW += c.relativeOverlap;
            ++nW;
        }
    }
    const double maxStep = dem.lastStep().maxRelativeOverlap;
    maxSinceStart_ = std::max(maxSinceStart_, maxStep);
    auto mean = [](double s, long n) { return n > 0 ? s / static_cast<double>(n) : 0.0; };
    file_->write(state.time,
                 {maxStep, std::max(maxP, maxW), mean(sumP + sumW, nP + nW), maxP, mean(sumP, nP),
                  maxW, mean(sumW, nW), static_cast<double>(nP + nW), maxSinceStart_});
}

} // namespace fvp::dem
