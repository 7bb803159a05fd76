// The settings of the FVP fluid, read from the three case dictionaries, each declared once:
//
//   constant/fvpProperties.yaml   the physics: fluid density and viscosity, gravity, the
//                                 prescribed motion of boundary groups, the domain
//   system/fvpSchemes.yaml        the discretisation: kernel, gradient form, Laplacian
//                                 normalisation, PPE source, free-surface detection, PISO
//                                 corrections, viscosity treatment, collision limiter,
//                                 particle shifting, dynamic stabilizer, CFL
//   system/fvpSolution.yaml       the linear solvers of the pressure and viscous systems
//
// Defaults are those of METHOD.md (the paper's where it is explicit): r_e = 3.1 dl, pmin pressure
// gradient, lap_norm paper, div_proj PPE source, beta = 0.97, 3 PISO corrections, implicit
// viscosity, collision limiter on (0.5 dl, restitution 0.2), CFL epsilon 0.2 with halving and
// recovery after 20 quiet steps, ICCG to 1e-9 (pressure); particle shifting and the dynamic
// stabilizer off (METHOD §12 options). One default is not METHOD's: the
// viscous system is solved by Jacobi-CG to 1e-9 (METHOD §4.3: ICCG to 1e-10), chosen by
// measurement (docs/performance.md, "Viscous solver"); write the block below for METHOD's.
//
// constant/fvpProperties.yaml
//     fluid:   { density: 1000, viscosity: 1.0e-3 }     # kg/m^3, Pa s
//     gravity: [0, -9.81]                               # m/s^2
//     motion:                                           # boundary groups that move
//       plate: { type: translate, translate: { startTime: 0, velocity: [0, 2] } }
//     domain:  { min: [-0.01, -0.01], max: [0.27, 0.26] }   # optional (default: the state's)
//     periodic: [true, false]                           # optional, per axis; needs `domain`
//     leavingDomain: { fluid: remove, maxFraction: 0.01 }   # remove | stop; METHOD §0 INACTIVE
//
// system/fvpSchemes.yaml (every entry optional)
//     kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1 } }
//     pressureGradient: pmin          # pmin | diff | paper_literal | corrected     (METHOD §3.1)
//     surfacePressureGradient: same   # same | pmin | diff | ...: the form within r_e of
//                                     # a free-surface particle
//     gradientDensity: pair           # pair | own
//     laplacianNormalisation: paper   # paper | lattice                             (METHOD §3.3)
//     wallSlip: noslip                # noslip | freeslip                           (METHOD §3.5)
//     nCorrectors: 3                  # PISO iterations K_piso                      (METHOD §6.3)
//     ppe: { source: div_proj, gamma: 0.01, compressibility: 0, clipNegative: true,
//            projection: approximate }                                            (§4.1-4.2)
//     freeSurface: { beta: 0.97, neighbourRatio: 0, centroidShift: 0 }   (METHOD §5.1)
//       # kernel: { type: fvpAsin, fvpAsin: { reOverDl: 2.1 } }   (own n_i for detection only)
//     dummyPressure: false            # hydrostatic dummy pressure in grad p         (METHOD §5.3)
//     viscosity: implicit             # implicit | explicit | none                  (METHOD §4.3)
//     collision: { enabled: true, distance: 0.5, restitution: 0.2 }               (METHOD §12)
//     shifting: { type: off, coefficient: 2.0, maxShift: 0.2, velocityCorrection: false }
//       # off | fickian: dr_i = -A dl |u_i| dt grad C_i at the end of the step, fluid only,
//       # |dr_i| <= maxShift dl, no normal shift at the free surface (METHOD §12;
//       # ParticleShifting.hpp: Lind et al. 2012, Skillen et al. 2013)
//     dynamicStabilizer: { enabled: false, distance: 1.0 }   # pairs closer than distance dl
//       # get a momentum-conserving repulsive velocity correction (METHOD §12;
//       # DynamicStabilizer.hpp: Tsuruta, Khayyer & Gotoh 2013)
//     wallGuard: true                 # fluid that went through a wall row is put back  [ours]
//     timeStep: { courant: 0.2, recoverySteps: 20, advection: 0 }                 (METHOD §6.2)
//
// system/fvpSolution.yaml
//     pressure: { type: iccg, iccg: { tolerance: 1e-9, maxIterations: 2000 } }
//     viscous:  { type: iccg, iccg: { tolerance: 1e-10 } }   # METHOD's; default jacobiCG, 1e-9
//     neighbours: { skin: 0.5 }     # dl; Verlet candidates (speed only, results unchanged)
//     pressureOrdering: bands       # bands | particles: numbering of the PPE unknowns (speed)
#pragma once

#include "libcore/config/Parameters.hpp"
#include "libcore/util/Types.hpp"
#include "libfvp/operators/OperatorOptions.hpp"
#include "libfvp/solver/DynamicStabilizer.hpp"
#include "libfvp/solver/ParticleShifting.hpp"

#include <array>
#include <string>
#include <vector>

namespace fvp {

class Case;

/// `ppe.source` (METHOD §4.2).
enum class PpeSource { DivPaper, DivProj, Pnd, Blend, Hs, HsEcs };
/// `ppe.projection`: approximate (L p = div u~ / dt, METHOD §4.1-4.2) or consistent (plus the
/// defect L p_k + div a^p(p_k) of the latest pressure, so that div u** = 0 with the operators
/// used; FvpSystem::addProjectionDefect).
enum class Projection { Approximate, Consistent };
/// `viscosity` (METHOD §4.3).
enum class ViscosityTreatment { Implicit, Explicit, None };

const char* toString(PpeSource s);
std::vector<std::string> ppeSourceNames();
PpeSource parsePpeSource(const std::string& word);
const char* toString(Projection p);
std::vector<std::string> projectionNames();
Projection parseProjection(const std::string& word);
const char* toString(ViscosityTreatment v);
std::vector<std::string> viscosityTreatmentNames();
ViscosityTreatment parseViscosityTreatment(const std::string& word);

struct FvpSettings {
    // constant/fvpProperties.yaml
    double density = 1000.0;   ///< rho_l, kg/m^3
    double viscosity = 1.0e-3; ///< mu, Pa s
    Vector gravity = Vector(0.0, -9.81);
    std::vector<ModelChoice> motions; ///< instanceName = group name
    bool hasDomain = false;
    Vector domainMin = Vector::Zero(), domainMax = Vector::Zero();
    /// Periodic axes: the domain's min..max is the period (minimum image, FvpSystem).
    std::array<bool, dim> periodic{};
    bool removeLeavingFluid = true;   ///< leavingDomain.fluid: remove (else stop)
    double maxRemovedFraction = 0.01; ///< leavingDomain.maxFraction of the fluid particles

    // system/fvpSchemes.yaml
    ModelChoice kernel;
    GradientForm pressureGradient = GradientForm::Pmin;
    /// split p = (p - rho g.r) + rho g.r: pressureGradient acts on the dynamic part, the
    /// hydrostatic part rho g.r takes the corrected gradient (exact for linear fields)
    bool hydrostaticSplit = false;
    /// form of the particles within r_e of a free-surface particle (none: pressureGradient)
    bool hasSurfaceGradient = false;
    GradientForm surfaceGradient = GradientForm::Pmin;
    GradientDensity gradientDensity = GradientDensity::Pair;
    LaplacianNormalisation laplacianNormalisation = LaplacianNormalisation::Paper;
    WallSlip wallSlip = WallSlip::NoSlip;
    long nCorrectors = 3;
    PpeSource ppeSource = PpeSource::DivProj;
    double ppeGamma = 0.01;     ///< gamma of pnd / blend, 1
    double compressibility = 0; ///< alpha_c, 1/Pa
    bool clipNegative = true;
    bool dummyUnknowns = false; ///< dummies enter the pressure sums as wall particles
    Projection projection = Projection::Approximate;
    bool dummyPressure = false;    ///< dummy particles carry p_W + rho g.(r_D - r_W) in grad p
    double beta = 0.97;            ///< free surface: n_i < beta n0
    bool hasSurfaceKernel = false; ///< a separate kernel for the surface number density
    ModelChoice surfaceKernel;
    double neighbourRatio = 0; ///< secondary test |N_i| < ratio |N_0| (0: off)
    double centroidShift = 0;  ///< secondary test |sum r_ij w| / sum w > shift dl (0: off)
    ViscosityTreatment viscosityTreatment = ViscosityTreatment::Implicit;
    bool collision = true;
    double collisionDistance = 0.5; ///< / dl
    double collisionRestitution = 0.2;
    ShiftingOptions shifting;                   ///< particle shifting (METHOD §12)
    DynamicStabilizerOptions dynamicStabilizer; ///< Tsuruta et al. 2013 (METHOD §12)
    bool wallGuard = true;                      ///< fluid behind a wall particle's face is put back
    double courant = 0.2;                       ///< epsilon of eq. 21
    long recoverySteps = 20;
    double advectionLimit = 0; ///< max |u| dt / dl (0: off)

    // system/fvpSolution.yaml
    ModelChoice pressureSolver;
    ModelChoice viscousSolver;
    double neighbourSkin = 0.5;        ///< / dl, VerletNeighbourList
    bool pressureOrderingBands = true; ///< PPE unknowns numbered by bands (SpatialOrder)

    // Sources, for located errors and the start-up print.
    ParameterValues properties, schemes, solution;

    static ParameterSchema propertiesSchema();
    static ParameterSchema schemesSchema();
    static ParameterSchema solutionSchema();

    /// Read and validate the three dictionaries of `runCase` (fvpSchemes and fvpSolution may be
    /// absent: every entry has a default).
    static FvpSettings read(const Case& runCase);
    /// From already-validated values (tests, the coupling).
    static FvpSettings fromValues(ParameterValues properties, ParameterValues schemes,
                                  ParameterValues solution);
};

} // namespace fvp
