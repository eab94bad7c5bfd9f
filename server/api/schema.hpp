#pragma once
// Building blocks of the JSON Schemas (2020-12, as OpenAPI 3.1 uses) that the routes declare for
// their answers and the WebSocket topics for their messages. Every property of an object is
// listed in `required` unless made optional(); nullable() keeps the type and adds null.
//
//   const json kPose = schema::object({{"x_mm", schema::number("mm")}, optional("roll_deg", ...)});
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace armd::api::schema {

using nlohmann::json;

json number(std::string_view unit = {});
json integer(std::string_view unit = {});
json string();
json boolean();
json text(std::initializer_list<std::string_view> values);  // a string, one of `values`
json constant(const json& value);
json array(json items);
json array(json items, std::size_t count);  // exactly `count` items
json ref(std::string_view component);       // "#/components/schemas/<component>"
json nullable(json schema);
json with_description(json schema, std::string_view description);

struct Property {
    std::string name;
    json schema;
    bool required = true;
};
Property optional(std::string name, json schema);
json object(std::vector<Property> properties);
// An object whose members are not fixed: every value of this schema.
json map_of(json values);

// A topic's message as the hub sends it: {"topic": <name>, "data": <data>, "seq", "t"}.
json topic_message(std::string_view topic, json data);
// A message with a "type" member fixed to `type`, and the other properties listed.
json typed_message(std::string_view type, std::vector<Property> properties);

}  // namespace armd::api::schema
