// Helpers of the libdem tests: demProperties from YAML text, body sets, CSV tables.
#pragma once

#include "libcore/config/Dictionary.hpp"
#include "libcore/registerCoreModels.hpp"
#include "libdem/registerDemModels.hpp"
#include "libdem/solver/DemSystem.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fvp::dem::test {

inline void registerModels() {
    registerCoreModels();
    registerDemModels();
}

/// Validated constant/demProperties.yaml from text.
inline ParameterValues demProps(const std::string& yaml) {
    registerModels();
    return DemSystem::schema().read(Dictionary::fromString(yaml, "demProperties.yaml"));
}

struct Disc {
    Vector x;
    double d;
    Vector u = Vector::Zero();
    double omega = 0.0;
};

/// A body set with all fields registered; bodyId = index.
inline ParticleSet makeBodies(const std::vector<Disc>& discs) {
    ParticleSet s;
    BodyFields f = BodyFields::add(s);
    s.resize(static_cast<Label>(discs.size()));
    for (std::size_t i = 0; i < discs.size(); ++i) {
        f.position[i] = discs[i].x;
        f.diameter[i] = discs[i].d;
        f.velocity[i] = discs[i].u;
        f.angularVelocity[i] = discs[i].omega;
        f.bodyId[i] = static_cast<std::int64_t>(i);
    }
    return s;
}

/// Rows of a validation CSV ('#' lines skipped, first other line = header), by column name.
inline std::vector<std::map<std::string, std::string>> readCsv(const std::string& name) {
    std::ifstream in(std::string(OPENFVP_VALIDATION_DIR) + "/" + name);
    std::vector<std::map<std::string, std::string>> rows;
    std::vector<std::string> header;
    std::string line;
    auto split = [](const std::string& l) {
        std::vector<std::string> out;
        std::stringstream ss(l);
        std::string cell;
        while (std::getline(ss, cell, ','))
            out.push_back(cell);
        return out;
    };
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (header.empty()) {
            header = split(line);
            continue;
        }
        const auto cells = split(line);
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k)
            row[header[k]] = cells[k];
        rows.push_back(row);
    }
    return rows;
}

} // namespace fvp::dem::test
