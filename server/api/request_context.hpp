#pragma once
// What a handler sees of a request: path params, query, headers, the body (JSON parsed on first
// use), who is asking and whether they authenticated. Beast-free so route files compile fast.
#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/body_spec.hpp"
#include "common/result.hpp"

namespace armd::api {

struct Request {
    std::string method;  // upper case, "GET"
    std::string target;  // path and query as sent, still percent-encoded
    std::vector<std::pair<std::string, std::string>> headers;  // names lower-cased
    std::string body;
    std::string client_address;  // peer IP, the identity the auth throttle counts by
    bool secure = false;         // arrived over TLS
};

class RequestContext {
public:
    explicit RequestContext(Request request);

    const std::string& method() const { return request_.method; }
    // Path and query as sent.
    const std::string& target() const { return request_.target; }
    // The path without query, still percent-encoded.
    std::string_view path() const { return path_; }
    const std::string& body() const { return request_.body; }
    const std::string& client_address() const { return request_.client_address; }
    bool secure() const { return request_.secure; }

    // A `{name}` segment of the route pattern, percent-decoded; empty if the pattern has none.
    std::string_view param(std::string_view name) const;
    // A query parameter, decoded ('+' is a space); nullopt if absent.
    std::optional<std::string_view> query(std::string_view name) const;
    // Case-insensitive; the first occurrence.
    std::optional<std::string_view> header(std::string_view name) const;

    // The body as JSON, parsed once; an empty body is an error too (invalid_json, 400).
    Result<const nlohmann::json*> json();

    // The body as the route declared it, parsed and checked by the pipeline before the handler
    // runs. Calling it on a route that declares no body is a programming error (std::logic_error).
    const Body& body_fields() const;

    bool authenticated() const { return authenticated_; }
    // The control lease this request proved it holds (X-Lease-Id), if any.
    const std::optional<std::string>& lease_id() const { return lease_id_; }

    // Set by the router and the request pipeline, not by handlers.
    void set_params(std::map<std::string, std::string, std::less<>> params) {
        params_ = std::move(params);
    }
    void set_authenticated(bool value) { authenticated_ = value; }
    void set_lease_id(std::string id) { lease_id_ = std::move(id); }
    void set_body_fields(Body body) { body_fields_.emplace(std::move(body)); }

private:
    Request request_;
    std::string_view path_;
    std::map<std::string, std::string, std::less<>> params_;
    std::map<std::string, std::string, std::less<>> query_;
    std::optional<Result<nlohmann::json>> json_;
    bool authenticated_ = false;
    std::optional<std::string> lease_id_;
    std::optional<Body> body_fields_;
};

}  // namespace armd::api
