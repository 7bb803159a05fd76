#include "libcore/particles/ParticleSet.hpp"

#include "libcore/error/Error.hpp"

#include <fmt/format.h>

namespace fvp {

const char* toString(FieldType type) {
    switch (type) {
    case FieldType::Real:
        return "real";
    case FieldType::Vec:
        return "vector";
    case FieldType::Int32:
        return "int32";
    case FieldType::Int64:
        return "int64";
    }
    return "?";
}

ParticleSet::ParticleSet(const ParticleSet& other) : size_(other.size_), initial_(other.initial_) {
    fields_.reserve(other.fields_.size());
    for (const auto& f : other.fields_)
        fields_.push_back(std::make_unique<Field>(*f));
}

ParticleSet& ParticleSet::operator=(const ParticleSet& other) {
    if (this != &other) {
        ParticleSet copy(other);
        *this = std::move(copy);
    }
    return *this;
}

void ParticleSet::resize(Label n) {
    FVP_CHECK(n >= 0, InternalError(fmt::format("negative particle count {}", n)));
    for (std::size_t k = 0; k < fields_.size(); ++k) {
        std::visit(
            [&](auto& vec) {
                using Vec = std::decay_t<decltype(vec)>;
                const auto& init = std::get<Vec>(initial_[k]);
                vec.resize(static_cast<std::size_t>(n), init.front());
            },
            fields_[k]->data);
    }
    size_ = n;
}

const ParticleSet::Field* ParticleSet::find(const std::string& name) const {
    for (const auto& f : fields_)
        if (f->info.name == name)
            return f.get();
    return nullptr;
}

ParticleSet::Field* ParticleSet::find(const std::string& name) {
    for (auto& f : fields_)
        if (f->info.name == name)
            return f.get();
    return nullptr;
}

ParticleSet::Field& ParticleSet::checkedField(const std::string& name, FieldType expected) const {
    const Field* f = find(name);
    if (!f) {
        std::string known;
        for (const auto& g : fields_)
            known += (known.empty() ? "" : ", ") + g->info.name;
        throw InternalError(fmt::format("particle field '{}' is not registered", name),
                            "ParticleSet", fmt::format("registered fields: {}", known));
    }
    if (f->info.type != expected)
        throw InternalError(fmt::format("particle field '{}' is {}, requested as {}", name,
                                        toString(f->info.type), toString(expected)),
                            "ParticleSet");
    return const_cast<Field&>(*f);
}

const ParticleSet::Field& ParticleSet::field(const std::string& name) const {
    const Field* f = find(name);
    FVP_CHECK(f, InternalError(fmt::format("particle field '{}' is not registered", name)));
    return *f;
}

ParticleSet::Field& ParticleSet::field(const std::string& name) {
    Field* f = find(name);
    FVP_CHECK(f, InternalError(fmt::format("particle field '{}' is not registered", name)));
    return *f;
}

void ParticleSet::reorder(std::span<const Label> newToOld) {
    FVP_CHECK(static_cast<Label>(newToOld.size()) == size_,
              InternalError(fmt::format("reorder: permutation has {} entries for {} particles",
                                        newToOld.size(), size_)));
    for (auto& f : fields_) {
        std::visit(
            [&](auto& vec) {
                auto old = vec;
                for (std::size_t k = 0; k < newToOld.size(); ++k)
                    vec[k] = old[static_cast<std::size_t>(newToOld[k])];
            },
            f->data);
    }
}

void ParticleSet::compact(std::span<const std::uint8_t> keep) {
    FVP_CHECK(static_cast<Label>(keep.size()) == size_,
              InternalError("compact: mask length differs from particle count"));
    Label kept = 0;
    for (auto& f : fields_) {
        std::visit(
            [&](auto& vec) {
                std::size_t out = 0;
                for (std::size_t k = 0; k < keep.size(); ++k)
                    if (keep[k])
                        vec[out++] = vec[k];
                vec.resize(out);
                kept = static_cast<Label>(out);
            },
            f->data);
    }
    if (fields_.empty()) {
        for (auto k : keep)
            kept += k ? 1 : 0;
    }
    size_ = kept;
}

void ParticleSet::append(const ParticleSet& other) {
    for (auto& f : fields_) {
        const Field* g = other.find(f->info.name);
        FVP_CHECK(g && g->info.type == f->info.type,
                  InternalError(fmt::format("append: field '{}' missing or of another type in the "
                                            "appended set",
                                            f->info.name)));
        std::visit(
            [&](auto& vec) {
                using Vec = std::decay_t<decltype(vec)>;
                const auto& src = std::get<Vec>(g->data);
                vec.insert(vec.end(), src.begin(), src.end());
            },
            f->data);
    }
    size_ += other.size_;
}

} // namespace fvp
