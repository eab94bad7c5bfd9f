#include "routes/body.hpp"

#include <charconv>
#include <cmath>

#include "common/units.hpp"

namespace armd::routes {

Error field_error(std::string_view field, std::string_view problem) {
    return make_field_error("invalid_request", std::string(field), std::string(field) + ": " + std::string(problem));
}

api::Response bad_request(const Error& error) { return api::error_response(400, error); }

api::Field angles_field() {
    return {.name = "angles_deg", .type = api::FieldType::numbers, .required = true, .count = arm::kJointCount,
            .unit = "deg", .description = "base, shoulder, elbow, wrist, wrist_rotate"};
}

arm::JointVector joint_angles(const api::Body& body) {
    const auto angles = body.numbers("angles_deg");
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) q[i] = angles[static_cast<std::size_t>(i)] * (std::numbers::pi / 180.0);
    return q;
}

std::optional<std::string_view> query_value(const api::RequestContext& ctx, std::string_view name) {
    const auto value = ctx.query(name);
    if (!value || value->empty()) return std::nullopt;
    return value;
}

Result<std::optional<double>> query_number(const api::RequestContext& ctx, std::string_view name) {
    const auto text = query_value(ctx, name);
    if (!text) return std::optional<double>{};
    double value = 0;
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (ec != std::errc{} || end != text->data() + text->size() || !std::isfinite(value))
        return field_error(name, "must be a number");
    return std::optional<double>{value};
}

Result<std::optional<std::int64_t>> query_integer(const api::RequestContext& ctx, std::string_view name) {
    const auto text = query_value(ctx, name);
    if (!text) return std::optional<std::int64_t>{};
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (ec != std::errc{} || end != text->data() + text->size()) return field_error(name, "must be an integer");
    return std::optional<std::int64_t>{value};
}

}  // namespace armd::routes
