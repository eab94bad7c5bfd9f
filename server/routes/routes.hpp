#pragma once
// Registers every domain route of docs/rest.md and the WebSocket topics and messages on the
// server. The domain must outlive the server's io_context run.
#include "api/server.hpp"
#include "routes/domain.hpp"

namespace armd::routes {

void add_routes(api::Server& server, Domain& domain);

}  // namespace armd::routes
