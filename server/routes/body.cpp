#include "routes/body.hpp"

#include <charconv>
#include <cmath>

#include "common/units.hpp"

namespace armd::routes {

using nlohmann::json;

Error field_error(std::string_view field, std::string_view problem) {
    return make_error("invalid_request", std::string(field) + ": " + std::string(problem));
}

api::Response bad_request(const Error& error) {
    const auto colon = error.message.find(':');
    json details = json::object();
    if (colon != std::string::npos) details["field"] = error.message.substr(0, colon);
    return api::error_response(400, error.code, error.message, details);
}

Result<const json*> body_object(api::RequestContext& ctx) {
    auto body = ctx.json();
    if (!body) return body.error();
    if (!body.value()->is_object()) return make_error("invalid_json", "the body must be a JSON object");
    return body.value();
}

std::optional<double> optional_number(const json& body, std::string_view field, Error& error) {
    const auto it = body.find(field);
    if (it == body.end() || it->is_null()) return std::nullopt;
    if (!it->is_number() || !std::isfinite(it->get<double>())) {
        error = field_error(field, "must be a finite number");
        return std::nullopt;
    }
    return it->get<double>();
}

Result<double> required_number(const json& body, std::string_view field) {
    Error error;
    const auto value = optional_number(body, field, error);
    if (!error.code.empty()) return error;
    if (!value) return field_error(field, "is required");
    return *value;
}

Result<std::string> required_string(const json& body, std::string_view field) {
    const auto it = body.find(field);
    if (it == body.end() || !it->is_string()) return field_error(field, "must be a string");
    return it->get<std::string>();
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

Result<arm::JointVector> joint_angles(const nlohmann::json& body) {
    const auto it = body.find("angles_deg");
    if (it == body.end() || !it->is_array() || it->size() != arm::kJointCount)
        return field_error("angles_deg", "must be an array of 5 angles in degrees");
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& v = (*it)[static_cast<std::size_t>(i)];
        if (!v.is_number()) return field_error("angles_deg", "must hold numbers only");
        q[i] = v.get<double>() * kDeg;
    }
    return q;
}

}  // namespace armd::routes
