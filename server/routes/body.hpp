#pragma once
// Reading request bodies and query strings: each accessor names the field it refuses, so a 400
// tells the client exactly what to fix.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "api/request_context.hpp"
#include "arm/joint.hpp"
#include "api/response.hpp"
#include "common/result.hpp"

namespace armd::routes {

// Error code "invalid_request"; the message starts with the field.
Error field_error(std::string_view field, std::string_view problem);
// A 400 whose details carry the field as well.
api::Response bad_request(const Error& error);

// The body as a JSON object (invalid_json for a missing or malformed one).
Result<const nlohmann::json*> body_object(api::RequestContext& ctx);

std::optional<double> optional_number(const nlohmann::json& body, std::string_view field, Error& error);
Result<double> required_number(const nlohmann::json& body, std::string_view field);
Result<std::string> required_string(const nlohmann::json& body, std::string_view field);
// `angles_deg`: five joint angles in degrees, in chain order, returned in radians.
Result<arm::JointVector> joint_angles(const nlohmann::json& body);

// A query parameter; empty values count as absent (the page sends every filter, set or not).
std::optional<std::string_view> query_value(const api::RequestContext& ctx, std::string_view name);
Result<std::optional<double>> query_number(const api::RequestContext& ctx, std::string_view name);
Result<std::optional<std::int64_t>> query_integer(const api::RequestContext& ctx, std::string_view name);

}  // namespace armd::routes
