#include "api/response.hpp"

#include <nlohmann/json.hpp>

#include <array>

namespace armd::api {
namespace {

struct CodeStatus {
    std::string_view code;
    unsigned status;
};

constexpr std::array kCodeStatus{
    CodeStatus{"bad_request", 400},        CodeStatus{"invalid_json", 400},
    CodeStatus{"unauthorized", 401},       CodeStatus{"forbidden_origin", 403},
    CodeStatus{"lease_required", 403},     CodeStatus{"not_found", 404},
    CodeStatus{"method_not_allowed", 405}, CodeStatus{"conflict", 409},
    CodeStatus{"unknown_host", 421},       CodeStatus{"https_required", 400},
    CodeStatus{"lease_held", 409},         CodeStatus{"payload_too_large", 413},
    CodeStatus{"headers_too_large", 431},  CodeStatus{"unprocessable", 422},
    CodeStatus{"too_many_requests", 429},  CodeStatus{"internal", 500},
};

}  // namespace

Response json_response(const nlohmann::json& body, unsigned status) {
    Response response;
    response.status = status;
    response.body = body.dump();
    return response;
}

Response no_content() {
    Response response;
    response.status = 204;
    response.content_type.clear();
    return response;
}

Response error_response(unsigned status, std::string_view code, std::string_view message) {
    return error_response(status, code, message, nlohmann::json::object());
}

Response error_response(unsigned status, std::string_view code, std::string_view message,
                        const nlohmann::json& details) {
    nlohmann::json error = details.is_object() ? details : nlohmann::json::object();
    error["code"] = code;
    error["message"] = message;
    return json_response({{"error", std::move(error)}}, status);
}

Response error_response(unsigned status, const Error& error) {
    nlohmann::json details = nlohmann::json::object();
    if (!error.field.empty()) details["field"] = error.field;
    for (const auto& [name, value] : error.context) details[name] = value;
    return error_response(status, error.code, error.message, details);
}

Response error_response(const Error& error) {
    return error_response(status_for_code(error.code), error);
}

unsigned status_for_code(std::string_view code) {
    for (const auto& entry : kCodeStatus) {
        if (entry.code == code) return entry.status;
    }
    return 500;
}

}  // namespace armd::api
