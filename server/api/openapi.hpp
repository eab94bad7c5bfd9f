#pragma once
// The OpenAPI 3.1 document (schemas in JSON Schema 2020-12), generated from the route table and
// the schemas registered with it, so it cannot drift from the server.
#include <nlohmann/json.hpp>

#include <string_view>

#include "api/router.hpp"

namespace armd::api {

struct OpenApiInfo {
    std::string_view title = "armd";
    std::string_view version = "0.1.0";
    bool public_reads = false;  // whether public_read routes are documented as needing no token
    bool tls = false;           // whether plain-HTTP requests are documented as refused
};

nlohmann::json openapi_document(const Router& router, const OpenApiInfo& info);

// "/api/jobs/{id}" → {"id"}: the path parameters a pattern declares.
std::vector<std::string> pattern_params(std::string_view pattern);

}  // namespace armd::api
