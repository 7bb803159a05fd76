#include "libdem/walls/Wall.hpp"

namespace fvp::dem {

std::shared_ptr<const ParameterSchema> Wall::wrapperSchema() {
    auto s = std::make_shared<ParameterSchema>("wall segment");
    s->vector("start").unit("m").required().doc("first end of the segment (at rest position)");
    s->vector("end").unit("m").required().doc("second end of the segment (at rest position)");
    s->dict("contact", ContactLaw::schema())
        .doc("contact law of this wall (default: the bodies' contact block)");
    return s;
}

} // namespace fvp::dem
