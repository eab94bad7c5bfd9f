#include "api/openapi.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "api/origin_policy.hpp"
#include "api/schema.hpp"

namespace armd::api {
namespace {

using nlohmann::json;

bool needs_token(Access access, bool public_reads) {
    return access == Access::token || access == Access::control || access == Access::emergency ||
           (access == Access::public_read && !public_reads);
}

// The errors the pipeline itself answers with, before or instead of the handler.
std::map<unsigned, std::set<std::string>> pipeline_errors(const Route& route, bool tls) {
    std::map<unsigned, std::set<std::string>> out;
    // Plain HTTP on a TLS port: a navigation is redirected, a request with a token refused.
    if (tls) {
        out[400].insert("https_required");
        if (route.method == "GET" || route.method == "HEAD") out[308].insert("https_required");
    }
    if (route.meta.body) {
        out[400].insert({"invalid_json", "invalid_request"});
        out[413].insert("payload_too_large");
    }
    // A token is checked whenever one is presented, so a wrong one is refused on every route.
    out[401].insert("unauthorized");
    out[421].insert("unknown_host");
    out[429].insert("too_many_requests");
    if (is_state_changing(route.method)) out[403].insert("forbidden_origin");
    if (route.meta.access == Access::control) {
        out[403].insert("lease_required");
        out[409].insert("lease_held");
    }
    return out;
}

std::string joined(const std::set<std::string>& codes) {
    std::string out;
    for (const auto& code : codes) out += (out.empty() ? "" : ", ") + code;
    return out;
}

json error_answer(const std::set<std::string>& codes) {
    return {{"description", "error codes: " + joined(codes)},
            {"x-armd-codes", codes},
            {"content", {{"application/json", {{"schema", {{"$ref", "#/components/schemas/Error"}}}}}}}};
}

json parameters(const Route& route) {
    json list = json::array();
    for (const auto& name : pattern_params(route.pattern)) {
        list.push_back({{"name", name}, {"in", "path"}, {"required", true},
                        {"schema", {{"type", "string"}}}});
    }
    for (const auto& field : route.meta.query) {
        list.push_back({{"name", field.name}, {"in", "query"}, {"required", field.required},
                        {"schema", field_schema(field)}});
    }
    if (route.meta.access == Access::control) {
        list.push_back({{"name", "X-Lease-Id"}, {"in", "header"}, {"required", true},
                        {"schema", {{"type", "string"}}},
                        {"description", "the id POST /api/lease returned"}});
    }
    return list;
}

json responses(const Route& route, bool tls) {
    json success = {{"description", "success"}};
    if (!route.meta.response_schema.is_null()) {
        success["content"] = {{route.meta.content_type, {{"schema", route.meta.response_schema}}}};
    }
    json out = {{std::to_string(route.meta.success_status), success}};
    auto errors = pipeline_errors(route, tls);
    for (const auto& declared : route.meta.errors) errors[declared.status].insert(declared.codes.begin(), declared.codes.end());
    for (const auto& [status, codes] : errors) out[std::to_string(status)] = error_answer(codes);
    return out;
}

json operation(const Route& route, const OpenApiInfo& info) {
    json op = {{"summary", route.meta.summary},
               {"x-armd-access", access_name(route.meta.access)},
               {"responses", responses(route, info.tls)}};
    if (auto params = parameters(route); !params.empty()) op["parameters"] = std::move(params);
    if (route.meta.body) {
        op["requestBody"] = {{"required", !route.meta.body->optional},
                             {"content", {{"application/json", {{"schema", route.meta.body->schema()}}}}}};
    }
    op["security"] = needs_token(route.meta.access, info.public_reads)
                         ? json::array({{{"apiKey", json::array()}}, {{"bearer", json::array()}}})
                         : json::array();
    return op;
}

std::string lower(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

json error_schema() {
    using namespace schema;
    json error = object({{"code", with_description(string(), "stable, snake_case")},
                         {"message", with_description(string(), "for people")},
                         optional("field", with_description(string(), "the body member or query parameter at fault")),
                         optional("zone", with_description(string(), "keep_out: the zone, or \"table\"")),
                         optional("link", with_description(text({"upper_arm", "forearm", "hand"}),
                                                           "keep_out: the part of the arm that would enter it"))});
    error["description"] = "a refused lease adds the lease's state (held, holder, expires_in_ms, timeout_ms)";
    return object({{"error", std::move(error)}});
}

// Any message of the server (a topic's or a reply) and any of the client, as one schema each.
void add_ws_unions(json& schemas) {
    json server = json::array();
    json client = json::array();
    for (const auto& [name, schema] : schemas.items()) {
        if (!name.starts_with("ws.")) continue;
        (name.starts_with("ws.client.") ? client : server).push_back(schema::ref(name));
    }
    schemas["WsMessage"] = {{"oneOf", std::move(server)}};
    schemas["WsClientMessage"] = {{"oneOf", std::move(client)}};
}

json components(const Router& router) {
    json schemas = json::object();
    for (const auto& [name, schema] : router.schemas()) schemas[name] = schema;
    schemas["Error"] = error_schema();
    add_ws_unions(schemas);
    return {{"securitySchemes",
             {{"apiKey", {{"type", "apiKey"}, {"in", "header"}, {"name", "X-Api-Key"}}},
              {"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}},
            {"schemas", std::move(schemas)}};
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
        paths[route.pattern][lower(route.method)] = operation(route, info);
    }
    return {{"openapi", "3.1.0"},
            {"info", {{"title", info.title}, {"version", info.version}}},
            {"jsonSchemaDialect", "https://json-schema.org/draft/2020-12/schema"},
            {"paths", std::move(paths)},
            {"components", components(router)}};
}

}  // namespace armd::api
