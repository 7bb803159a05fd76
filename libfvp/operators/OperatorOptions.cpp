#include "libfvp/operators/OperatorOptions.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/Strings.hpp"

#include <fmt/format.h>

#include <array>
#include <cstddef>

namespace fvp {

namespace {

constexpr std::array<const char*, 4> gradientFormWords{"pmin", "diff", "paper_literal",
                                                       "corrected"};
constexpr std::array<const char*, 2> laplacianWords{"paper", "lattice"};
constexpr std::array<const char*, 2> densityWords{"pair", "own"};
constexpr std::array<const char*, 2> wallSlipWords{"noslip", "freeslip"};

template <std::size_t N> std::vector<std::string> words(const std::array<const char*, N>& a) {
    return {a.begin(), a.end()};
}

template <class E, std::size_t N>
E parse(const std::string& word, const std::array<const char*, N>& a, const char* what) {
    for (std::size_t k = 0; k < N; ++k)
        if (word == a[k])
            return static_cast<E>(k);
    throw Error(fmt::format("unknown {} '{}'.{}", what, word, didYouMean(word, words(a))), {},
                fmt::format("valid values: {}", join(words(a))));
}

} // namespace

const char* toString(GradientForm v) {
    return gradientFormWords[static_cast<std::size_t>(v)];
}
const char* toString(LaplacianNormalisation v) {
    return laplacianWords[static_cast<std::size_t>(v)];
}
const char* toString(GradientDensity v) {
    return densityWords[static_cast<std::size_t>(v)];
}
const char* toString(WallSlip v) {
    return wallSlipWords[static_cast<std::size_t>(v)];
}

std::vector<std::string> gradientFormNames() {
    return words(gradientFormWords);
}
std::vector<std::string> laplacianNormalisationNames() {
    return words(laplacianWords);
}
std::vector<std::string> gradientDensityNames() {
    return words(densityWords);
}
std::vector<std::string> wallSlipNames() {
    return words(wallSlipWords);
}

GradientForm parseGradientForm(const std::string& word) {
    return parse<GradientForm>(word, gradientFormWords, "gradient form (grad_form)");
}
LaplacianNormalisation parseLaplacianNormalisation(const std::string& word) {
    return parse<LaplacianNormalisation>(word, laplacianWords,
                                         "Laplacian normalisation (lap_norm)");
}
GradientDensity parseGradientDensity(const std::string& word) {
    return parse<GradientDensity>(word, densityWords, "gradient density weight (grad_density)");
}
WallSlip parseWallSlip(const std::string& word) {
    return parse<WallSlip>(word, wallSlipWords, "wall slip condition (wall_slip)");
}

} // namespace fvp
