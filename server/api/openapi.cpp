#include "api/openapi.hpp"

#include <algorithm>
#include <cctype>

#include "api/origin_policy.hpp"

namespace armd::api {
namespace {

using nlohmann::json;

json error_ref(std::string_view description) {
    return {{"description", description},
            {"content",
             {{"application/json", {{"schema", {{"$ref", "#/components/schemas/Error"}}}}}}}};
}

bool needs_token(Access access, bool public_reads) {
    return access == Access::token || access == Access::control || access == Access::emergency ||
           (access == Access::public_read && !public_reads);
}

json parameters(const Route& route) {
    json list = json::array();
    for (const auto& name : pattern_params(route.pattern)) {
        list.push_back({{"name", name}, {"in", "path"}, {"required", true},
                        {"schema", {{"type", "string"}}}});
    }
    for (const auto& name : route.meta.query_params) {
        list.push_back({{"name", name}, {"in", "query"}, {"required", false},
                        {"schema", {{"type", "string"}}}});
    }
    if (route.meta.access == Access::control) {
        list.push_back({{"name", "X-Lease-Id"}, {"in", "header"}, {"required", true},
                        {"schema", {{"type", "string"}}},
                        {"description", "the id POST /api/lease returned"}});
    }
    return list;
}

json responses(const Route& route, bool public_reads) {
    json success = {{"description", "success"}};
    if (!route.meta.response_schema.is_null()) {
        success["content"] = {{"application/json", {{"schema", route.meta.response_schema}}}};
    }
    json out = {{std::to_string(route.meta.success_status), success}};
    if (!route.meta.request_schema.is_null()) out["400"] = error_ref("bad request or invalid JSON");
    if (needs_token(route.meta.access, public_reads)) {
        out["401"] = error_ref("missing or wrong token");
        out["429"] = error_ref("too many bad tokens from this address");
    }
    if (is_state_changing(route.method)) out["403"] = error_ref("foreign Origin");
    if (route.meta.access == Access::control) {
        out["403"] = error_ref("foreign Origin, or the control lease is needed");
        out["409"] = error_ref("another client holds the control lease");
    }
    return out;
}

json operation(const Route& route, bool public_reads) {
    json op = {{"summary", route.meta.summary},
               {"x-armd-access", access_name(route.meta.access)},
               {"responses", responses(route, public_reads)}};
    if (auto params = parameters(route); !params.empty()) op["parameters"] = std::move(params);
    if (!route.meta.request_schema.is_null()) {
        op["requestBody"] = {{"required", !route.meta.body_optional},
                             {"content",
                              {{"application/json", {{"schema", route.meta.request_schema}}}}}};
    }
    op["security"] = needs_token(route.meta.access, public_reads)
                         ? json::array({{{"apiKey", json::array()}}, {{"bearer", json::array()}}})
                         : json::array();
    return op;
}

std::string lower(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

json components() {
    return {{"securitySchemes",
             {{"apiKey", {{"type", "apiKey"}, {"in", "header"}, {"name", "X-Api-Key"}}},
              {"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}},
            {"schemas",
             {{"Error",
               {{"type", "object"},
                {"required", {"error"}},
                {"properties",
                 {{"error",
                   {{"type", "object"},
                    {"required", {"code", "message"}},
                    {"properties",
                     {{"code", {{"type", "string"}}}, {"message", {{"type", "string"}}}}}}}}}}}}}};
}

}  // namespace

std::vector<std::string> pattern_params(std::string_view pattern) {
    std::vector<std::string> names;
    for (auto open = pattern.find('{'); open != std::string_view::npos;
         open = pattern.find('{', open + 1)) {
        const auto close = pattern.find('}', open);
        if (close == std::string_view::npos) break;
        names.emplace_back(pattern.substr(open + 1, close - open - 1));
    }
    return names;
}

json openapi_document(const Router& router, const OpenApiInfo& info) {
    json paths = json::object();
    for (const Route& route : router.routes()) {
        paths[route.pattern][lower(route.method)] = operation(route, info.public_reads);
    }
    return {{"openapi", "3.0.3"},
            {"info", {{"title", info.title}, {"version", info.version}}},
            {"paths", std::move(paths)},
            {"components", components()}};
}

}  // namespace armd::api
