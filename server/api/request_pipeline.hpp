#pragma once
// One request through the checks every route gets, in order: route match (404/405, else static
// files), Origin on state-changing methods (403), token (401, slowed and then 429 on repeated
// failures), control lease (403 lease_required / 409 lease_held), then the handler (500 if it
// throws). Beast-free: the HTTP session converts to and from the wire.
#include <boost/asio/awaitable.hpp>

#include <string>

#include "api/request_context.hpp"
#include "api/response.hpp"

namespace armd::api {

struct ServerState;

struct Handled {
    Response response;
    std::string route;  // the pattern, "static" or "unmatched": a bounded metrics label
};

boost::asio::awaitable<Handled> handle_request(ServerState& state, RequestContext& ctx);

}  // namespace armd::api
