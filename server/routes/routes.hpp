#pragma once
// Registers every domain route of docs/rest.md and the WebSocket topics and messages on the
// server. The domain must outlive the server's io_context run, and be wired in full: a service
// left null is refused here (error code "domain_unwired", naming it) rather than found by the
// first request that reaches it.
#include "api/server.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

Status add_routes(api::Server& server, Domain& domain);

}  // namespace armd::routes
