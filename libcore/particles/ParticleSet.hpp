// Particles as a structure of arrays: named fields of one type each, every field as long as the
// set. Sorting, restart and output are generic because they walk the field table.
#pragma once

#include "libcore/util/Types.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace fvp {

enum class FieldType : std::uint8_t { Real = 0, Vec = 1, Int32 = 2, Int64 = 3 };

const char* toString(FieldType type);

/// What the generic machinery does with a field.
struct FieldFlags {
    bool restart = true; ///< saved in the native state (needed for a bitwise restart)
    bool write = true;   ///< written to VTU output
};

struct FieldInfo {
    std::string name;
    FieldType type = FieldType::Real;
    std::string unit; ///< SI unit, "" for dimensionless, "-" for labels/flags
    FieldFlags flags;
    std::string doc;
};

template <class T> struct FieldTypeOf;
template <> struct FieldTypeOf<double> { static constexpr FieldType value = FieldType::Real; };
template <> struct FieldTypeOf<Vector> { static constexpr FieldType value = FieldType::Vec; };
template <> struct FieldTypeOf<std::int32_t> {
    static constexpr FieldType value = FieldType::Int32;
};
template <> struct FieldTypeOf<std::int64_t> {
    static constexpr FieldType value = FieldType::Int64;
};

/// Standard field names shared by all libraries.
namespace field {
inline constexpr const char* position = "position";
inline constexpr const char* velocity = "velocity";
inline constexpr const char* pressure = "pressure";
inline constexpr const char* type = "type";
inline constexpr const char* bodyId = "bodyId";
} // namespace field

class ParticleSet {
public:
    using Storage = std::variant<std::vector<double>, std::vector<Vector>,
                                 std::vector<std::int32_t>, std::vector<std::int64_t>>;

    struct Field {
        FieldInfo info;
        Storage data;
    };

    ParticleSet() = default;
    ParticleSet(const ParticleSet&);
    ParticleSet& operator=(const ParticleSet&);
    ParticleSet(ParticleSet&&) noexcept = default;
    ParticleSet& operator=(ParticleSet&&) noexcept = default;

    Label size() const { return size_; }
    bool empty() const { return size_ == 0; }

    /// Resize every field; new entries take the field's initial value.
    void resize(Label n);

    /// Register a field. Adding a field that exists with the same type returns it; with another
    /// type it is an error. References stay valid while the set lives (fields are never moved).
    template <class T>
    std::vector<T>& add(const std::string& name, std::string unit, FieldFlags flags = {},
                        std::string doc = {}, T initial = T{});

    bool has(const std::string& name) const { return find(name) != nullptr; }

    template <class T> std::vector<T>& get(const std::string& name);
    template <class T> const std::vector<T>& get(const std::string& name) const;

    const Field& field(const std::string& name) const;
    Field& field(const std::string& name);

    /// Fields in registration order.
    const std::vector<std::unique_ptr<Field>>& fields() const { return fields_; }

    /// Apply a permutation: after the call, particle k holds what particle newToOld[k] held.
    void reorder(std::span<const Label> newToOld);

    /// Keep only the particles with keep[i] != 0, preserving order.
    void compact(std::span<const std::uint8_t> keep);

    /// Append the particles of another set that has the same fields.
    void append(const ParticleSet& other);

private:
    const Field* find(const std::string& name) const;
    Field* find(const std::string& name);
    Field& checkedField(const std::string& name, FieldType expected) const;

    Label size_ = 0;
    std::vector<std::unique_ptr<Field>> fields_;
    std::vector<Storage> initial_; ///< one-element vectors with each field's initial value
};

// ---------------------------------------------------------------------------------------------

template <class T>
std::vector<T>& ParticleSet::add(const std::string& name, std::string unit, FieldFlags flags,
                                 std::string doc, T initial) {
    if (Field* existing = find(name)) {
        return std::get<std::vector<T>>(checkedField(name, FieldTypeOf<T>::value).data);
    }
    auto f = std::make_unique<Field>();
    f->info = FieldInfo{name, FieldTypeOf<T>::value, std::move(unit), flags, std::move(doc)};
    f->data = std::vector<T>(static_cast<std::size_t>(size_), initial);
    fields_.push_back(std::move(f));
    initial_.push_back(std::vector<T>{initial});
    return std::get<std::vector<T>>(fields_.back()->data);
}

template <class T> std::vector<T>& ParticleSet::get(const std::string& name) {
    return std::get<std::vector<T>>(checkedField(name, FieldTypeOf<T>::value).data);
}

template <class T> const std::vector<T>& ParticleSet::get(const std::string& name) const {
    return std::get<std::vector<T>>(checkedField(name, FieldTypeOf<T>::value).data);
}

} // namespace fvp
