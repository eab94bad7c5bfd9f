#pragma once
// A request body declared once, field by field: the route's parser and the body's schema in the
// OpenAPI document are both made from it, so they cannot drift. The pipeline parses the body
// before the handler runs; the handler reads the checked values from RequestContext::body_fields().
//
//   const api::BodySpec kJog{{
//       {.name = "joint", .type = api::FieldType::string, .required = true, .one_of = {"base", ...}},
//       {.name = "step_deg", .type = api::FieldType::number, .unit = "deg"}}};
//   ... ctx.body_fields().optional_number("step_deg")
//
// Rules that tie fields together (give exactly one of step_deg and target_deg) stay in the
// handler, which names the field in its error as well.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.hpp"

namespace armd::api {

// document: a nested JSON value whose shape `schema` gives to the OpenAPI document and the
// domain's own parser checks in the handler, naming the path of what it refuses.
enum class FieldType { number, integer, string, boolean, numbers, document };

struct Field {
    std::string name;
    FieldType type = FieldType::number;
    bool required = false;
    std::optional<double> minimum = {};
    std::optional<double> maximum = {};
    bool exclusive_minimum = false;      // minimum itself is refused
    std::vector<nlohmann::json> one_of = {};  // the only values accepted, if any
    std::size_t count = 0;               // numbers: exactly this many
    std::string unit = {};
    std::string description = {};
    nlohmann::json schema = nullptr;     // document: its schema
};

struct BodySpec;

// A body that passed its declaration. Reading a field the declaration does not list is a
// programming error (std::logic_error).
class Body {
public:
    Body(const BodySpec& spec, nlohmann::json value) : spec_(&spec), value_(std::move(value)) {}

    bool has(std::string_view name) const;
    double number(std::string_view name) const;
    std::optional<double> optional_number(std::string_view name) const;
    std::optional<std::int64_t> optional_integer(std::string_view name) const;
    std::string string(std::string_view name) const;
    std::optional<std::string> optional_string(std::string_view name) const;
    std::vector<double> numbers(std::string_view name) const;
    std::optional<bool> optional_boolean(std::string_view name) const;
    // A document field as given; null when absent.
    const nlohmann::json& document(std::string_view name) const;

private:
    const nlohmann::json* member(std::string_view name) const;

    const BodySpec* spec_;
    nlohmann::json value_;
};

struct BodySpec {
    std::vector<Field> fields;
    bool optional = false;  // an empty body is the same as {}

    nlohmann::json schema() const;
    // Error invalid_json (not JSON, not an object) or invalid_request naming the field: a
    // missing required field, a wrong type, a value out of range or not among one_of, or a
    // member the declaration does not know.
    Result<Body> parse(const std::string& text) const;
    const Field* find(std::string_view name) const;
};

// A query parameter's schema for the document; the values are read by the route (as strings).
nlohmann::json field_schema(const Field& field);

}  // namespace armd::api
