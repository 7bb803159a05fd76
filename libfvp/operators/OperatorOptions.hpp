// Run-time switches of the FVP operators (METHOD §3, §12), as enums with dictionary words.
//
// Why enums and not Factory families: each switch picks one of a closed set of one-line
// variants of the same neighbour sum, with no coefficients of its own, and the choice is made
// per call (the pressure gradient uses pmin, div u and every other gradient use diff). An enum
// lets the loops dispatch once, outside the pair loop, into a separately compiled loop per
// variant (no virtual call per pair); a schema entry `word(...).options(gradientFormNames())`
// still gives the user named choices, validation and "did you mean". New kernels, PPE sources
// and linear solvers, which carry their own parameters and are extended by users, are
// families.
#pragma once

#include <string>
#include <vector>

namespace fvp {

/// `grad_form` (METHOD §3.1, §12).
enum class GradientForm {
    Pmin,         ///< `pmin`: phi_i replaced by min(phi_i, min_j phi_j) (Koshizuka et al. 1998)
    Diff,         ///< `diff`: (phi_j - phi_i), the consistent reading of eq. 12 ([Z09-fix])
    PaperLiteral, ///< `paper_literal`: eq. 12 as printed (inconsistent: dx/dx = 3.586)
    Corrected,    ///< `corrected`: B_i^-1 times the diff sum, diff where B_i is degenerate
    /// `pmin_corrected`: the corrected gradient plus pmin's repulsion (phi_i - phi^_i) (d/n0)
    /// sum_j (w/rbar) e_ij; pmin where B_i is degenerate. Exact for a linear field on the
    /// lattice; on any cloud its error is the repulsion alone, as repulsive as pmin's
    /// (docs/validation/hydrostatic.md, "A seed for the periodic column").
    PminCorrected,
};

/// `lap_norm` (METHOD §3.3): kappa_L = 1 (`paper`) or calibrated on the lattice (`lattice`).
enum class LaplacianNormalisation { Paper, Lattice };

/// `grad_density` (METHOD §3.1): pressure-gradient density weight 2/(rho_i + rho_j) (`pair`) or
/// 1/rho_i (`own`).
enum class GradientDensity { Pair, Own };

/// `wall_slip` (METHOD §3.5): wall, dummy and plate particles in the viscous sum (`noslip`) or
/// not (`freeslip`).
enum class WallSlip { NoSlip, FreeSlip };

const char* toString(GradientForm v);
const char* toString(LaplacianNormalisation v);
const char* toString(GradientDensity v);
const char* toString(WallSlip v);

/// Dictionary words of each switch, in enumerator order (for ParameterSpec::options).
std::vector<std::string> gradientFormNames();
std::vector<std::string> laplacianNormalisationNames();
std::vector<std::string> gradientDensityNames();
std::vector<std::string> wallSlipNames();

/// Parse a dictionary word; throw fvp::Error with the valid words otherwise.
GradientForm parseGradientForm(const std::string& word);
LaplacianNormalisation parseLaplacianNormalisation(const std::string& word);
GradientDensity parseGradientDensity(const std::string& word);
WallSlip parseWallSlip(const std::string& word);

} // namespace fvp
