// fvpToVTK: convert saved time directories to binary VTU files plus a .pvd collection, for
// ParaView — the same files the vtkWrite function object writes while a solver runs.
//
//   fvpToVTK                          every time directory
//   fvpToVTK --latestTime             the newest only
//   fvpToVTK --time 0.1:0.5           a range (inclusive); --time 0,0.2,1 a list
//   fvpToVTK --fields pressure,type   only these fields (position is always written)
#include "AppMain.hpp"

#include "libcore/driver/Case.hpp"
#include "libcore/io/StateFile.hpp"
#include "libcore/io/TimeDirectories.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/util/Strings.hpp"
#include "libcore/vtk/VtuWriter.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    CLI::App app{"Convert OpenFVP time directories to VTU files and a .pvd series for ParaView",
                 "fvpToVTK"};
    std::string caseDir = ".", timeSpec, directory = "VTK";
    std::vector<std::string> fields;
    bool latest = false;
    app.add_option("-c,--case", caseDir, "case directory")->capture_default_str();
    fvp::addTimeSelectionOptions(app, timeSpec, latest);
    app.add_option("--fields", fields, "fields to write (default: all output fields)")
        ->delimiter(',');
    app.add_option("-d,--directory", directory, "output directory, relative to the case")
        ->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }

    return fvp::guardedMain("fvpToVTK", [&] {
        if (!fs::is_directory(caseDir))
            throw fvp::InputError(fmt::format("case directory '{}' does not exist", caseDir),
                                  fvp::InputLocation{"command line", "--case", -1, -1},
                                  "give an existing case directory with --case");
        fvp::Case c(caseDir);
        const auto all = fvp::listTimeDirectories(c.dir());
        if (all.empty())
            throw fvp::InputError(
                fmt::format("no time directories with state files in '{}'", c.dir().string()),
                fvp::InputLocation{c.dir().string(), {}, -1, -1},
                "run the pre-processing (particleGen) or the solver first");
        const auto times = fvp::selectTimeDirectories(all, timeSpec, latest);
        // Every selected field in every selected time, before anything is written.
        for (const auto& t : times) {
            const auto state = fvp::StateReader::read(t.path / "state.fvp");
            fvp::ParticleSet ps;
            state.getParticles("particles", ps);
            for (const std::string& name : fields)
                if (!ps.has(name)) {
                    std::vector<std::string> names;
                    for (const auto& f : ps.fields())
                        names.push_back(f->info.name);
                    throw fvp::InputError(
                        fmt::format("the state of time {} has no particle field '{}'", t.name,
                                    name),
                        fvp::InputLocation{"command line", "--fields", -1, -1},
                        "choose among its fields: " + fvp::join(names));
                }
        }
        const fs::path out = c.dir() / directory;
        const fs::path pvdFile = out / (c.name() + ".pvd");
        fvp::PvdCollection pvd =
            fs::exists(pvdFile) ? fvp::PvdCollection::read(pvdFile) : fvp::PvdCollection(pvdFile);
        for (std::size_t k = 0; k < times.size(); ++k) {
            const auto state = fvp::StateReader::read(times[k].path / "state.fvp");
            fvp::ParticleSet ps;
            state.getParticles("particles", ps);
            const double t = state.has("time.value") ? state.getReal("time.value") : times[k].value;
            const long index = state.has("time.index")
                                   ? static_cast<long>(state.getInt("time.index"))
                                   : static_cast<long>(k);
            const fs::path vtu = out / fmt::format("{}_{}.vtu", c.name(), index);
            fvp::writeVtu(vtu, ps, t, fields);
            pvd.add(t, vtu);
            std::cout << fmt::format("time {:<12} {} particles -> {}\n", times[k].name, ps.size(),
                                     fs::relative(vtu, c.dir()).string());
        }
        pvd.write();
        std::cout << fmt::format("series: {}\n", fs::relative(pvdFile, c.dir()).string());
        return 0;
    });
}
