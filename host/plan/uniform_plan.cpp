#include "plan/uniform_plan.h"

#include <cmath>
#include <limits>

#include "plugin/uniform_type.h"

namespace tamarin {
namespace {

Diagnostic at(const SourceLocation& where, std::string message) {
    return Diagnostic::error(where.file, where.line, where.column, std::move(message));
}

// "Offset[2]" → ("Offset", 2); nullopt for a name without a trailing index.
std::optional<std::pair<std::string, unsigned>> split_element(const std::string& name) {
    if (name.size() < 4 || name.back() != ']') return std::nullopt;
    const std::size_t open = name.rfind('[');
    if (open == std::string::npos || open == 0) return std::nullopt;
    const std::string digits = name.substr(open + 1, name.size() - open - 2);
    if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos ||
        (digits.size() > 1 && digits[0] == '0'))
        return std::nullopt;
    return std::pair{name.substr(0, open), static_cast<unsigned>(std::stoul(digits))};
}

}  // namespace

double reduce_periodic(double x, double period) {
    const double r = std::fmod(x, period);
    return r < 0.0 ? r + period : r;
}

std::string uniform_type_text(tam_uniform_type type, unsigned array_length) {
    std::string text = uniform_type_name(type);
    if (array_length > 0) text += "[" + std::to_string(array_length) + "]";
    return text;
}

double effective_period(const UniformDescription& declared, const TechniqueDesc& entry,
                        const DescriptionIndex& index) {
    if (declared.period <= 0.0 || declared.period_sampler.empty()) return declared.period;
    tam_wrap wrap = TAM_WRAP_REPEAT;
    if (const TextureDescription* texture = index.texture(declared.period_sampler))
        wrap = texture->wrap;
    for (const auto& binding : entry.textures)
        if (binding.sampler == declared.period_sampler && binding.wrap)
            wrap = *binding.wrap == TextureWrap::clamp || *binding.wrap == TextureWrap::border ? TAM_WRAP_CLAMP
                   : *binding.wrap == TextureWrap::mirror ? TAM_WRAP_MIRROR
                                                          : TAM_WRAP_REPEAT;
    // Mirror repeats after a forward and a backward pass; clamp never repeats.
    if (wrap == TAM_WRAP_MIRROR) return 2.0 * declared.period;
    if (wrap == TAM_WRAP_CLAMP) return 0.0;
    return declared.period;
}

std::optional<std::string> value_shape_error(const std::string& name, const std::vector<double>& values,
                                             const std::vector<std::size_t>& shape, tam_uniform_type type,
                                             unsigned array_length, const std::string& where_type) {
    const UniformTypeInfo* info = uniform_type_info(type);
    if (!info) return "uniform '" + name + "' has a type the host cannot supply";
    const unsigned elements = array_length == 0 ? 1u : array_length;
    const std::size_t expected = std::size_t{info->components()} * elements;
    const std::string what = "uniform '" + name + "' is a " + uniform_type_text(type, array_length) +
                             (where_type.empty() ? "" : " " + where_type);
    if (values.size() != expected) {
        std::string message = what + "; expected " + std::to_string(expected) + " number" +
                              (expected == 1 ? "" : "s");
        if (array_length > 0)
            message += " (" + std::to_string(array_length) + " elements of " +
                       std::to_string(info->components()) + ", nested [[…], …] or flat)";
        else if (info->is_matrix())
            message += " (" + std::to_string(info->columns) + " columns of " + std::to_string(info->rows) +
                       ", column-major, nested or flat)";
        return message + ", got " + std::to_string(values.size());
    }
    // Written nested, the outer array must be the elements (or a matrix's columns).
    if (shape.size() >= 2) {
        const std::size_t outer = array_length > 0 ? array_length : info->columns;
        if (shape[0] != outer)
            return what + "; its nested value has " + std::to_string(shape[0]) + " entries at the outer level, expected " +
                   std::to_string(outer) + (array_length > 0 ? " (the array's length)" : " (the columns)");
    }
    // Written inf/nan reach a float uniform as written; a finite number beyond float's range would
    // reach it as an infinity nobody wrote.
    if (info->scalar == ScalarKind::float32)
        for (double v : values)
            if (std::isfinite(v) && std::abs(v) > std::numeric_limits<float>::max())
                return what + "; " + number_text(v) +
                       " is beyond single precision's 3.4e38 and would arrive as an infinity (write inf or -inf "
                       "to mean one)";
    if (is_integer_scalar(info->scalar)) {
        const double low = info->scalar == ScalarKind::int32 ? -2147483648.0 : 0.0;
        const double high = info->scalar == ScalarKind::int32    ? 2147483647.0
                            : info->scalar == ScalarKind::uint32 ? 4294967295.0
                                                                 : 1.0;
        for (double v : values)
            if (v != std::floor(v) || v < low || v > high)
                return what + "; expected " +
                       (info->scalar == ScalarKind::boolean ? std::string("true, false, 0 or 1")
                                                            : "integers in [" + number_text(low) + ", " + number_text(high) + "]") +
                       ", got " + number_text(v);
    }
    return std::nullopt;
}

Expected<std::vector<PlannedValue>> plan_uniform_values(const TechniqueDesc& entry,
                                                        const DescriptionIndex& index) {
    std::vector<PlannedValue> out;
    for (const auto& declared : index.description().uniforms) {
        if (declared.semantic != TAM_SEMANTIC_NONE) continue;
        PlannedValue value;
        value.name = declared.name;
        value.declared = declared;
        value.values = declared.default_value;
        value.period = effective_period(declared, entry, index);
        out.push_back(std::move(value));
    }
    const auto find = [&](const std::string& name) -> PlannedValue* {
        for (auto& v : out)
            if (v.name == name) return &v;
        return nullptr;
    };
    const auto check_range = [](const UniformSetting& setting, const UniformDescription& declared) -> Status {
        if (!declared.has_range()) return ok_status();
        for (double v : setting.values)
            if (v < declared.min_value || v > declared.max_value)
                return at(setting.where, "uniform '" + setting.name + "': " + number_text(v) +
                                             " is outside the plugin's range [" + number_text(declared.min_value) +
                                             ", " + number_text(declared.max_value) + "]");
        return ok_status();
    };
    for (const auto& setting : entry.uniforms) {
        if (PlannedValue* whole = find(setting.name); whole && whole->declared) {
            const UniformDescription& declared = *whole->declared;
            if (auto e = value_shape_error(setting.name, setting.values, setting.shape, declared.type,
                                           declared.array_length, "in the plugin"))
                return at(setting.where, *e);
            if (auto s = check_range(setting, declared); !s) return s.error();
            whole->values = setting.values;
            whole->setting = setting;
            continue;
        }
        // One element of a declared array: it replaces that element of the default.
        if (const auto element = split_element(setting.name)) {
            PlannedValue* array = find(element->first);
            if (array && array->declared && array->declared->array_length > 0) {
                const UniformDescription& declared = *array->declared;
                if (element->second >= declared.array_length)
                    return at(setting.where, "uniform '" + setting.name + "': index " + std::to_string(element->second) +
                                                 " is outside " + declared.name + "'s " +
                                                 std::to_string(declared.array_length) + " elements");
                if (auto e = value_shape_error(setting.name, setting.values, setting.shape, declared.type, 0,
                                               "element in the plugin"))
                    return at(setting.where, *e);
                if (auto s = check_range(setting, declared); !s) return s.error();
                const std::size_t n = component_count(declared.type);
                std::copy(setting.values.begin(), setting.values.end(),
                          array->values.begin() + static_cast<std::ptrdiff_t>(n * element->second));
                continue;
            }
        }
        // "w[ 1]", "w[01]", "w[-1]", "w[4294967296]": meant as an element, yet no element GL or
        // the plugin would match; refused, never silently dropped.
        if (!setting.name.empty() && setting.name.back() == ']' && !split_element(setting.name))
            return at(setting.where, "uniform '" + setting.name + "': an element is written NAME[N], N a decimal "
                                     "index without spaces, sign or leading zeros, below 1000000");
        if (const UniformDescription* declared = index.uniform(setting.name);
            declared && declared->semantic != TAM_SEMANTIC_NONE)
            return at(setting.where, "uniform '" + setting.name + "' is fed by the semantic '" +
                                         semantic_name(declared->semantic) + "' (the plugin's); a value cannot "
                                         "replace it");
        // Not declared: its GLSL type decides, when the renderer has reflected the program.
        PlannedValue value;
        value.name = setting.name;
        value.values = setting.values;
        value.setting = setting;
        out.push_back(std::move(value));
    }
    for (auto& value : out)
        if (value.period > 0.0)
            for (double& v : value.values) v = reduce_periodic(v, value.period);
    return out;
}

}  // namespace tamarin
