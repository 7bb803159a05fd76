// A plugin that registers a functionObject named `fieldMinMax` again (libcore already has it).
// Loading it must be an error naming both libraries.
#include "libcore/functionObjects/FieldMinMax.hpp"
#include "libcore/selection/Factory.hpp"
#include "libcore/selection/Plugins.hpp"

OPENFVP_PLUGIN_REGISTER {
    fvp::FunctionObject::Factory::instance().add<fvp::FieldMinMax>("fieldMinMax");
}
