// Small string helpers used by error messages ("did you mean").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fvp {

/// Edit distance (insert, delete, substitute; case-insensitive).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, or "" when none is close enough to be a plausible typo.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// "a, b, c" of the sorted candidates.
std::string joinSorted(std::vector<std::string> items, std::string_view separator = ", ");

/// " Did you mean 'x'?" or "".
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

} // namespace fvp
