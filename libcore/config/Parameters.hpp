// Parameter declarations: every configurable class declares its parameters once, and that one
// declaration reads, validates, rejects unknown keys ("did you mean"), prints the effective
// values at start-up and feeds fvpInfo, checkCase and the generated user guide.
//
// Usage (in a model):
//
//     static ParameterSchema schema() {
//         ParameterSchema s("Linear spring on the overlap");
//         s.real("stiffness").unit("N/m").doc("normal spring constant k_n").required().positive();
//         s.word("mode").options({"paper", "overlap"}).defaultValue("paper").doc("...");
//         s.model("damping", "demDamping").doc("normal damping model");
//         return s;
//     }
//     ParameterValues p = schema().read(dict);   // throws InputError with file:line and key path
//     double k = p.real("stiffness");
//
// Model choices have one shape everywhere: `type: name` and an optional block named after the
// type with that model's coefficients:
//
//     damping:
//       type: restitution
//       restitution: { coefficient: 0.5 }
#pragma once

#include "libcore/config/Dictionary.hpp"
#include "libcore/util/Types.hpp"

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace fvp {

class ParameterSchema;
class ParameterValues;

enum class ParamKind {
    Real,
    Integer,
    Boolean,
    Word,
    String,
    Vec,
    RealList,
    WordList,
    Dict,
    Model,
    ModelMap
};

const char* toString(ParamKind kind);

using ParamValue = std::variant<double, Label, bool, std::string, Vector, std::vector<double>,
                                std::vector<std::string>>;

std::string formatValue(const ParamValue& value);

/// One declared parameter. Built with chained setters from ParameterSchema::real() etc.
class ParameterSpec {
public:
    ParameterSpec(std::string name, ParamKind kind) : name_(std::move(name)), kind_(kind) {}

    ParameterSpec& unit(std::string u) {
        unit_ = std::move(u);
        return *this;
    }
    ParameterSpec& doc(std::string d) {
        doc_ = std::move(d);
        return *this;
    }
    ParameterSpec& required() {
        required_ = true;
        return *this;
    }
    ParameterSpec& defaultValue(ParamValue v);
    ParameterSpec& defaultValue(const char* v) { return defaultValue(ParamValue(std::string(v))); }
    ParameterSpec& defaultValue(int v) { return defaultValue(ParamValue(static_cast<Label>(v))); }
    ParameterSpec& defaultValue(double v) { return defaultValue(ParamValue(v)); }
    ParameterSpec& defaultValue(bool v) { return defaultValue(ParamValue(v)); }
    ParameterSpec& min(double v, bool inclusive = true);
    ParameterSpec& max(double v, bool inclusive = true);
    ParameterSpec& range(double lo, double hi) {
        min(lo);
        return max(hi);
    }
    ParameterSpec& positive() { return min(0.0, false); }
    ParameterSpec& nonNegative() { return min(0.0, true); }
    ParameterSpec& options(std::vector<std::string> opts) {
        options_ = std::move(opts);
        return *this;
    }
    /// For RealList/WordList: required length — 0 means any.
    ParameterSpec& length(std::size_t n) {
        length_ = n;
        return *this;
    }
    /// For Dict: the schema of the nested block.
    ParameterSpec& schema(std::shared_ptr<const ParameterSchema> s) {
        sub_ = std::move(s);
        return *this;
    }
    /// For Model/ModelMap: entries allowed beside `type` (e.g. write control of function objects).
    ParameterSpec& wrapper(std::shared_ptr<const ParameterSchema> s) {
        wrapper_ = std::move(s);
        return *this;
    }
    /// For Model: default model type when the block is absent.
    ParameterSpec& defaultModel(std::string type) {
        defaultModel_ = std::move(type);
        return *this;
    }

    const std::string& name() const { return name_; }
    ParamKind kind() const { return kind_; }
    const std::string& unitText() const { return unit_; }
    const std::string& docText() const { return doc_; }
    bool isRequired() const { return required_; }
    const std::optional<ParamValue>& defaultVal() const { return default_; }
    const std::vector<std::string>& optionList() const { return options_; }
    std::size_t lengthValue() const { return length_; }
    const std::string& family() const { return family_; }
    const std::string& defaultModelType() const { return defaultModel_; }
    const std::shared_ptr<const ParameterSchema>& subSchema() const { return sub_; }
    const std::shared_ptr<const ParameterSchema>& wrapperSchema() const { return wrapper_; }

    /// "real, > 0", "one of {a, b}", ...
    std::string constraintText() const;
    /// "default 0.3", "required", ...
    std::string defaultText() const;

    /// Throw an InputError located at `at` when v violates the declared range.
    void checkNumber(double v, const Dictionary& at) const;

private:
    friend class ParameterSchema;

    std::string name_;
    ParamKind kind_;
    std::string unit_;
    std::string doc_;
    bool required_ = false;
    std::optional<ParamValue> default_;
    std::optional<double> min_, max_;
    bool minInclusive_ = true, maxInclusive_ = true;
    std::vector<std::string> options_;
    std::size_t length_ = 0;
    std::string family_;       // Model, ModelMap
    std::string defaultModel_; // Model
    std::shared_ptr<const ParameterSchema> sub_;
    std::shared_ptr<const ParameterSchema> wrapper_;
};

/// A chosen model: its type name, its validated coefficients and where it was chosen.
struct ModelChoice {
    std::string type;
    std::string family;
    std::shared_ptr<const ParameterValues> coeffs;  ///< the block named after the type
    std::shared_ptr<const ParameterValues> wrapper; ///< entries beside `type` (may be empty)
    Dictionary dict;                                ///< the whole model block (for errors)
    std::string instanceName;                       ///< key in a ModelMap, else the parameter
};

/// The declared parameters of one block.
class ParameterSchema {
public:
    explicit ParameterSchema(std::string title = {}) : title_(std::move(title)) {}

    ParameterSpec& real(const std::string& name) { return add(name, ParamKind::Real); }
    ParameterSpec& integer(const std::string& name) { return add(name, ParamKind::Integer); }
    ParameterSpec& boolean(const std::string& name) { return add(name, ParamKind::Boolean); }
    ParameterSpec& word(const std::string& name) { return add(name, ParamKind::Word); }
    ParameterSpec& string(const std::string& name) { return add(name, ParamKind::String); }
    ParameterSpec& vector(const std::string& name) { return add(name, ParamKind::Vec); }
    ParameterSpec& realList(const std::string& name) { return add(name, ParamKind::RealList); }
    ParameterSpec& wordList(const std::string& name) { return add(name, ParamKind::WordList); }
    ParameterSpec& dict(const std::string& name, std::shared_ptr<const ParameterSchema> sub);
    /// A model of a registered family, chosen by `type:`.
    ParameterSpec& model(const std::string& name, const std::string& family);
    /// A block of user-named model instances of one family (e.g. `functions:`).
    ParameterSpec& modelMap(const std::string& name, const std::string& family);

    /// Validate `dict` and return the effective values. Unknown keys are errors.
    ParameterValues read(const Dictionary& dict) const;

    const std::string& title() const { return title_; }
    const std::vector<ParameterSpec>& specs() const { return specs_; }
    const ParameterSpec* find(const std::string& name) const;
    std::vector<std::string> names() const;
    bool empty() const { return specs_.empty(); }

    /// Human-readable table of the parameters (fvpInfo, docs).
    void describe(std::ostream& os, const std::string& indent = "  ") const;
    /// Markdown table (generated user guide).
    void describeMarkdown(std::ostream& os) const;

private:
    ParameterSpec& add(const std::string& name, ParamKind kind);
    std::string title_;
    std::vector<ParameterSpec> specs_;
};

/// Validated, effective values of one block (defaults filled in).
class ParameterValues {
public:
    /// Validate `dict` against `schema`, ignoring the keys in `ignoreKeys` (they belong to an
    /// enclosing reader). Prefer ParameterSchema::read.
    static ParameterValues fromDictionary(const ParameterSchema& schema, const Dictionary& dict,
                                          const std::set<std::string>& ignoreKeys = {});

    double real(const std::string& name) const;
    Label integer(const std::string& name) const;
    bool boolean(const std::string& name) const;
    const std::string& word(const std::string& name) const;
    const std::string& string(const std::string& name) const { return word(name); }
    Vector vector(const std::string& name) const;
    const std::vector<double>& reals(const std::string& name) const;
    const std::vector<std::string>& words(const std::string& name) const;
    const ParameterValues& dict(const std::string& name) const;
    const ModelChoice& model(const std::string& name) const;
    const std::vector<ModelChoice>& models(const std::string& name) const;

    /// True when the user wrote the entry (false when it took its default or is absent).
    bool isSet(const std::string& name) const;
    /// True when the entry has a value (set or defaulted).
    bool has(const std::string& name) const;

    const Dictionary& source() const { return dict_; }
    /// InputError located at the entry `name` (for cross-parameter checks in models).
    InputError error(const std::string& name, const std::string& what,
                     const std::string& hint = {}) const;

    /// Print "name = value unit (default)" lines, nested blocks indented.
    void print(std::ostream& os, const std::string& indent = "    ") const;

private:
    friend class ParameterSchema;
    struct Entry {
        const ParameterSpec* spec = nullptr;
        std::optional<ParamValue> value;
        std::shared_ptr<ParameterValues> nested; // Dict
        std::vector<ModelChoice> models;         // Model (1) and ModelMap (n)
        bool set = false;
    };
    const Entry& entry(const std::string& name, ParamKind kind) const;
    static void readEntry(const ParameterSpec& spec, const Dictionary& dict, Entry& e);

    std::shared_ptr<const ParameterSchema> schemaKeepAlive_;
    const ParameterSchema* schema_ = nullptr;
    std::map<std::string, Entry> entries_;
    std::vector<std::string> order_;
    Dictionary dict_;
};

/// While one is alive on a thread, ParameterSchema::read does not stop at the first input error:
/// it records every unknown entry, wrong type, out-of-range value, unknown model and missing
/// required entry here and reads on, the faulty entry taking its default (or no value: reading
/// it later throws). checkCase uses it to report all the problems of a case at once; a run
/// never does (it stops at the first).
class InputErrorCollector {
public:
    InputErrorCollector();
    ~InputErrorCollector();
    InputErrorCollector(const InputErrorCollector&) = delete;
    InputErrorCollector& operator=(const InputErrorCollector&) = delete;

    /// The innermost collector of this thread, or null.
    static InputErrorCollector* active();
    void add(const InputError& e) { errors_.push_back(e); }
    const std::vector<InputError>& errors() const { return errors_; }

private:
    std::vector<InputError> errors_;
    InputErrorCollector* previous_;
};

/// How the parameter layer finds the schema of a model by family and type name. Installed by the
/// selection layer (selection/Registry.hpp); throws InputError for unknown families/types.
struct ModelSchemaLookup {
    /// Valid type names of a family (sorted). Throws InternalError for an unknown family.
    std::function<std::vector<std::string>(const std::string& family)> names;
    /// Schema of one model.
    std::function<std::shared_ptr<const ParameterSchema>(const std::string& family,
                                                         const std::string& type)>
        schema;
};
void setModelSchemaLookup(ModelSchemaLookup lookup);

} // namespace fvp
