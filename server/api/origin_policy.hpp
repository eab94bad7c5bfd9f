#pragma once
// Cross-site request defence: a browser page on another site can send requests to the appliance,
// but it cannot hide its Origin. State-changing requests and the WebSocket upgrade are refused
// unless they come from no browser at all (no Origin), from the server's own origin, or from an
// origin the operator allowed.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armd::api {

// POST, PUT, PATCH, DELETE.
bool is_state_changing(std::string_view method);

// `host` is the request's Host header; the server's own origin is "http://" + host, or
// "https://" + host for a request that came over TLS (`secure`).
bool origin_allowed(std::optional<std::string_view> origin, std::string_view host, bool secure,
                    const std::vector<std::string>& allowed_origins);

}  // namespace armd::api
