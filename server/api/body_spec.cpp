#include "api/body_spec.hpp"

#include <cmath>
#include <stdexcept>

namespace armd::api {
namespace {

using nlohmann::json;

Error refuse(const Field& field, const std::string& problem) {
    return make_field_error("invalid_request", field.name, field.name + ": " + problem);
}

std::string number_text(double value) {
    json j = value;
    if (value == std::floor(value) && std::abs(value) < 1e15) j = static_cast<std::int64_t>(value);
    return j.dump();
}

std::string values_text(const std::vector<json>& values) {
    std::string out;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) out += i + 1 == values.size() ? " or " : ", ";
        out += values[i].is_string() ? values[i].get<std::string>() : values[i].dump();
    }
    return out;
}

bool finite_number(const json& value) { return value.is_number() && std::isfinite(value.get<double>()); }

Status check_range(const Field& field, double value) {
    if (field.minimum && (value < *field.minimum || (field.exclusive_minimum && value == *field.minimum))) {
        return refuse(field, std::string("must be ") + (field.exclusive_minimum ? "above " : "at least ") +
                                 number_text(*field.minimum));
    }
    if (field.maximum && value > *field.maximum) return refuse(field, "must be at most " + number_text(*field.maximum));
    return Ok{};
}

Status check_numbers(const Field& field, const json& value) {
    if (!value.is_array() || (field.count != 0 && value.size() != field.count))
        return refuse(field, "must be an array of " + std::to_string(field.count) + " numbers" +
                                 (field.unit.empty() ? "" : " in " + field.unit));
    for (const auto& item : value) {
        if (!finite_number(item)) return refuse(field, "must hold finite numbers only");
        if (auto in_range = check_range(field, item.get<double>()); !in_range) return in_range;
    }
    return Ok{};
}

Status check_type(const Field& field, const json& value) {
    switch (field.type) {
        case FieldType::number:
            if (!finite_number(value)) return refuse(field, "must be a finite number");
            return check_range(field, value.get<double>());
        case FieldType::integer:
            if (!value.is_number_integer()) return refuse(field, "must be an integer");
            return check_range(field, value.get<double>());
        case FieldType::string:
            if (!value.is_string()) return refuse(field, "must be a string");
            if (field.minimum && value.get<std::string>().size() < static_cast<std::size_t>(*field.minimum))
                return refuse(field, "must not be empty");
            return Ok{};
        case FieldType::boolean:
            if (!value.is_boolean()) return refuse(field, "must be true or false");
            return Ok{};
        case FieldType::numbers: return check_numbers(field, value);
        case FieldType::document:
            if (!value.is_array() && !value.is_object()) return refuse(field, "must be a JSON array or object");
            return Ok{};
    }
    return Ok{};
}

Status check_field(const Field& field, const json& value) {
    if (!field.one_of.empty()) {
        for (const auto& allowed : field.one_of) {
            if (allowed == value) return Ok{};
        }
        return refuse(field, "must be " + values_text(field.one_of));
    }
    return check_type(field, value);
}

const char* type_name(FieldType type) {
    switch (type) {
        case FieldType::number: return "number";
        case FieldType::integer: return "integer";
        case FieldType::string: return "string";
        case FieldType::boolean: return "boolean";
        case FieldType::numbers: return "array";
        case FieldType::document: return "object";
    }
    return "string";
}

void add_range(json& schema, const Field& field) {
    if (field.minimum) schema[field.exclusive_minimum ? "exclusiveMinimum" : "minimum"] = *field.minimum;
    if (field.maximum) schema["maximum"] = *field.maximum;
}

}  // namespace

json field_schema(const Field& field) {
    if (field.type == FieldType::document) {
        json schema = field.schema;
        if (!field.description.empty()) schema["description"] = field.description;
        return schema;
    }
    json schema = {{"type", type_name(field.type)}};
    if (field.type == FieldType::numbers) {
        json items = {{"type", "number"}};
        add_range(items, field);
        schema["items"] = std::move(items);
        if (field.count != 0) {
            schema["minItems"] = field.count;
            schema["maxItems"] = field.count;
        }
    } else if (field.type == FieldType::string) {
        if (field.minimum) schema["minLength"] = static_cast<std::size_t>(*field.minimum);
    } else {
        add_range(schema, field);
    }
    if (!field.one_of.empty()) schema["enum"] = field.one_of;
    if (!field.unit.empty()) schema["x-unit"] = field.unit;
    if (!field.description.empty()) schema["description"] = field.description;
    return schema;
}

json BodySpec::schema() const {
    json properties = json::object();
    json required = json::array();
    for (const auto& field : fields) {
        properties[field.name] = field_schema(field);
        if (field.required) required.push_back(field.name);
    }
    json out = {{"type", "object"}, {"properties", std::move(properties)}, {"additionalProperties", false}};
    if (!required.empty()) out["required"] = std::move(required);
    return out;
}

const Field* BodySpec::find(std::string_view name) const {
    for (const auto& field : fields) {
        if (field.name == name) return &field;
    }
    return nullptr;
}

Result<Body> BodySpec::parse(const std::string& text) const {
    if (optional && text.empty()) return Body(*this, json::object());
    auto value = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded())
        return make_error("invalid_json", text.empty() ? "the request needs a JSON body" : "the request body is not valid JSON");
    if (!value.is_object()) return make_error("invalid_json", "the body must be a JSON object");
    for (const auto& [name, member] : value.items()) {
        const Field* field = find(name);
        if (!field) return make_field_error("invalid_request", name, name + ": is not a field of this request");
        if (member.is_null() && !field->required) continue;
        if (auto checked = check_field(*field, member); !checked) return checked.error();
    }
    for (const auto& field : fields) {
        const auto it = value.find(field.name);
        if (field.required && (it == value.end() || it->is_null())) return refuse(field, "is required");
    }
    return Body(*this, std::move(value));
}

const json* Body::member(std::string_view name) const {
    if (!spec_->find(name)) throw std::logic_error("read of undeclared body field " + std::string(name));
    const auto it = value_.find(name);
    if (it == value_.end() || it->is_null()) return nullptr;
    return &*it;
}

bool Body::has(std::string_view name) const { return member(name) != nullptr; }

double Body::number(std::string_view name) const {
    const json* value = member(name);
    if (!value) throw std::logic_error("required body field " + std::string(name) + " is absent");
    return value->get<double>();
}

std::optional<double> Body::optional_number(std::string_view name) const {
    const json* value = member(name);
    return value ? std::optional<double>(value->get<double>()) : std::nullopt;
}

std::optional<std::int64_t> Body::optional_integer(std::string_view name) const {
    const json* value = member(name);
    return value ? std::optional<std::int64_t>(value->get<std::int64_t>()) : std::nullopt;
}

std::string Body::string(std::string_view name) const { return optional_string(name).value_or(std::string{}); }

std::optional<std::string> Body::optional_string(std::string_view name) const {
    const json* value = member(name);
    return value ? std::optional<std::string>(value->get<std::string>()) : std::nullopt;
}

std::vector<double> Body::numbers(std::string_view name) const {
    const json* value = member(name);
    return value ? value->get<std::vector<double>>() : std::vector<double>{};
}

std::optional<bool> Body::optional_boolean(std::string_view name) const {
    const json* value = member(name);
    return value ? std::optional<bool>(value->get<bool>()) : std::nullopt;
}

const json& Body::document(std::string_view name) const {
    static const json absent = nullptr;
    const json* value = member(name);
    return value ? *value : absent;
}

}  // namespace armd::api
