// particleCount: a function object counting particles of each type, registered from a plugin.
//
// YAML (system/controlDict.yaml):
//     libs: [ "./libparticleCount.so" ]
//     functions:
//       count: { type: particleCount, particleCount: { maxType: 3 } }
#include "libcore/driver/SolverModule.hpp"
#include "libcore/functionObjects/FunctionObject.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/selection/Plugins.hpp"

#include <memory>

namespace {

class ParticleCount : public fvp::FunctionObject {
public:
    static fvp::ParameterSchema schema() {
        fvp::ParameterSchema s("particleCount");
        s.integer("maxType").defaultValue(3).min(0).doc("largest particle type counted");
        return s;
    }
    static std::string description() { return "number of particles of each type (plugin example)"; }

    ParticleCount(const fvp::ModelChoice& choice, const fvp::FunctionObjectContext& context)
        : FunctionObject(choice, context), maxType_(choice.coeffs->integer("maxType")) {}

protected:
    void execute(const fvp::RunState& state) override {
        const auto& type = state.module.particles().get<std::int32_t>(fvp::field::type);
        std::vector<double> counts(static_cast<std::size_t>(maxType_ + 1), 0.0);
        for (auto t : type)
            if (t >= 0 && t <= maxType_)
                counts[static_cast<std::size_t>(t)] += 1;
        if (!file_) {
            std::vector<fvp::DatColumn> cols;
            for (long t = 0; t <= maxType_; ++t)
                cols.push_back({"type" + std::to_string(t), ""});
            file_ = std::make_unique<fvp::DatFile>(outputDir(state) / "particleCount.dat",
                                                   "particles per type", cols);
        }
        file_->write(state.time, counts);
    }

private:
    long maxType_;
    std::unique_ptr<fvp::DatFile> file_;
};

} // namespace

OPENFVP_PLUGIN_REGISTER {
    fvp::FunctionObject::Factory::instance().add<ParticleCount>("particleCount");
}
