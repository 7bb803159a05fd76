#include "libcoupling/solver/CouplingSettings.hpp"

#include "libcore/config/Dictionary.hpp"
#include "libcore/driver/Case.hpp"

#include <memory>

namespace fvp::coupling {

ParameterSchema CouplingSettings::schema() {
    ParameterSchema s("constant/couplingProperties.yaml: PMS projection and DEM sub-cycling");
    s.word("collisions")
        .options({"on", "off"})
        .defaultValue("on")
        .doc("on: DEM contacts between bodies and with the walls, sub-cycled K = ceil(dt_FVP / "
             "dt_DEM) times per fluid step (METHOD §10.7); off: no DEM, bodies meet only through "
             "the FVP pressure (the paper's runs without DEM)");
    s.boolean("wallGuard")
        .defaultValue(true)
        .doc("[ours] collisions off only: a body with a solid particle behind a wall row's face "
             "line is moved back rigidly, that particle dl/2 in front of the row, and loses its "
             "velocity into the wall (the FVP pressure alone lets a body pushed against a wall "
             "pass through it); a body in front of every wall row is never touched");
    auto pms = std::make_shared<ParameterSchema>("pms");
    pms->word("inertia")
        .options(inertiaModelNames())
        .defaultValue("particles")
        .doc("moment of inertia of a body: particles sum m|q|^2 (eq. 35, consistent with the "
             "projection), particlesCell adds m dl^2/6 per particle, disc M D^2/8 (METHOD §9)");
    pms->word("omega")
        .options(omegaFormNames())
        .defaultValue("direct")
        .doc("angular velocity of the projection: direct (1/I) sum m q x u**, or incremental "
             "omega^n + (1/I) sum m q x (u** - u^n) (eq. 34)");
    pms->word("solidVelocity")
        .options({"rigid", "secant"})
        .defaultValue("rigid")
        .doc("velocity of a solid particle after the step: rigid u_c + omega x q, or secant "
             "(r^{n+1} - r^n)/dt (eq. 38)");
    s.dict("pms", pms).doc("passively moving solid projection (METHOD §9)");
    return s;
}

CouplingSettings CouplingSettings::fromValues(ParameterValues values) {
    CouplingSettings s;
    s.collisions = values.word("collisions") == "on";
    s.wallGuard = values.boolean("wallGuard");
    const auto& pms = values.dict("pms");
    s.inertia = parseInertiaModel(pms.word("inertia"));
    s.omega = parseOmegaForm(pms.word("omega"));
    s.secantVelocity = pms.word("solidVelocity") == "secant";
    s.values = std::move(values);
    return s;
}

CouplingSettings CouplingSettings::read(const Case& c) {
    const std::string file = "constant/couplingProperties.yaml";
    Dictionary d = c.hasFile(file) ? c.dictionary(file, "PMS projection and DEM sub-cycling")
                                   : Dictionary::fromString("{}", file, c.roots());
    return fromValues(schema().read(d));
}

} // namespace fvp::coupling
