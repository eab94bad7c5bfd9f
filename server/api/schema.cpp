#include "api/schema.hpp"

namespace armd::api::schema {
namespace {

json typed(std::string_view type, std::string_view unit) {
    json out = {{"type", type}};
    if (!unit.empty()) out["x-unit"] = unit;
    return out;
}

}  // namespace

json number(std::string_view unit) { return typed("number", unit); }
json integer(std::string_view unit) { return typed("integer", unit); }
json string() { return {{"type", "string"}}; }
json boolean() { return {{"type", "boolean"}}; }

json text(std::initializer_list<std::string_view> values) {
    json names = json::array();
    for (const auto value : values) names.push_back(value);
    return {{"type", "string"}, {"enum", names}};
}

json constant(const json& value) { return {{"const", value}}; }
json array(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

json array(json items, std::size_t count) {
    json out = array(std::move(items));
    out["minItems"] = count;
    out["maxItems"] = count;
    return out;
}

json ref(std::string_view component) { return {{"$ref", "#/components/schemas/" + std::string(component)}}; }

// A plain type gains "null" in its type list (and enum); anything else (a $ref, a oneOf) is
// wrapped, since 2020-12 has no nullable keyword.
json nullable(json schema) {
    if (schema.contains("type") && schema["type"].is_string()) {
        schema["type"] = json::array({schema["type"], "null"});
        if (schema.contains("enum")) schema["enum"].push_back(nullptr);
        return schema;
    }
    return {{"anyOf", json::array({std::move(schema), {{"type", "null"}}})}};
}

json with_description(json schema, std::string_view description) {
    schema["description"] = description;
    return schema;
}

Property optional(std::string name, json schema) { return {std::move(name), std::move(schema), false}; }

json object(std::vector<Property> properties) {
    json props = json::object();
    json required = json::array();
    for (auto& p : properties) {
        if (p.required) required.push_back(p.name);
        props[p.name] = std::move(p.schema);
    }
    json out = {{"type", "object"}, {"properties", std::move(props)}};
    if (!required.empty()) out["required"] = std::move(required);
    return out;
}

json map_of(json values) { return {{"type", "object"}, {"additionalProperties", std::move(values)}}; }

json topic_message(std::string_view topic, json data) {
    return object({{"topic", constant(topic)},
                   {"data", std::move(data)},
                   {"seq", with_description(integer(), "per topic, from 1: a gap shows skipped samples")},
                   {"t", number("s")}});
}

json typed_message(std::string_view type, std::vector<Property> properties) {
    properties.insert(properties.begin(), Property{"type", constant(type)});
    return object(std::move(properties));
}

}  // namespace armd::api::schema
