// Dictionary words of the FVP's closed run-time switches (enums): the list of valid words and
// the parse with "did you mean" and the valid words in the hint. Shared by OperatorOptions and
// FvpSettings so that every switch reports a bad word the same way.
#pragma once

#include "libcore/error/Error.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <array>
#include <string>
#include <vector>

namespace fvp::enumWords {

template <std::size_t N> std::vector<std::string> words(const std::array<const char*, N>& a) {
    return {a.begin(), a.end()};
}

/// The enumerator whose word (index in `a`) is `word`; fvp::Error naming `what` otherwise.
template <class E, std::size_t N>
E parse(const std::string& word, const std::array<const char*, N>& a, const char* what) {
    for (std::size_t k = 0; k < N; ++k)
        if (word == a[k])
            return static_cast<E>(k);
    throw Error(fmt::format("unknown {} '{}'.{}", what, word, didYouMean(word, words(a))), {},
                fmt::format("valid values: {}", join(words(a))));
}

} // namespace fvp::enumWords
