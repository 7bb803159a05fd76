#include "libcore/util/Strings.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace fvp {

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    std::iota(prev.begin(), prev.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = std::string::npos;
    for (const auto& c : candidates) {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance || (d == bestDistance && c < best)) {
            bestDistance = d;
            best = c;
        }
    }
    // A plausible typo changes at most a third of the word (at least 2 edits allowed).
    const std::size_t allowed = std::max<std::size_t>(2, word.size() / 3);
    return bestDistance <= allowed ? best : std::string{};
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i)
            out += separator;
        out += items[i];
    }
    return out;
}

std::string joinSorted(std::vector<std::string> items, std::string_view separator) {
    std::sort(items.begin(), items.end());
    return join(items, separator);
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
    const std::string best = closestMatch(word, candidates);
    return best.empty() ? std::string{} : " Did you mean '" + best + "'?";
}

} // namespace fvp
