#pragma once
// What the routes share for reading requests: the body fields several routes declare, and query
// parameters. Each error names the field it refuses (Error::field), so a 400 tells the client
// exactly what to fix.
#include <optional>
#include <string>
#include <string_view>

#include "api/body_spec.hpp"
#include "api/request_context.hpp"
#include "api/response.hpp"
#include "arm/joint.hpp"
#include "common/result.hpp"

namespace armd::routes {

// Error code "invalid_request"; the message starts with the field.
Error field_error(std::string_view field, std::string_view problem);
// A 400 with the error's field.
api::Response bad_request(const Error& error);

// `angles_deg`: five joint angles in degrees, in chain order.
api::Field angles_field();
// The declared `angles_deg` of a checked body, in radians.
arm::JointVector joint_angles(const api::Body& body);

// A query parameter; empty values count as absent (the page sends every filter, set or not).
std::optional<std::string_view> query_value(const api::RequestContext& ctx, std::string_view name);
Result<std::optional<double>> query_number(const api::RequestContext& ctx, std::string_view name);
Result<std::optional<std::int64_t>> query_integer(const api::RequestContext& ctx, std::string_view name);

}  // namespace armd::routes
