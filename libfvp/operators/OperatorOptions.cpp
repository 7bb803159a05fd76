#include "libfvp/operators/OperatorOptions.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/util/Strings.hpp"
#include "libfvp/operators/EnumWords.hpp"

#include <fmt/format.h>

#include <array>
#include <cstddef>

namespace fvp {

namespace {

using enumWords::parse;
using enumWords::words;

constexpr std::array<const char*, 5> gradientFormWords{"pmin", "diff", "paper_literal", "corrected",
                                                       "pmin_corrected"};
constexpr std::array<const char*, 2> laplacianWords{"paper", "lattice"};
constexpr std::array<const char*, 2> densityWords{"pair", "own"};
constexpr std::array<const char*, 2> wallSlipWords{"noslip", "freeslip"};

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
