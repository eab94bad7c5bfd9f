#pragma once
// The routes the infrastructure itself serves: the lease, the OpenAPI document, metrics.
namespace armd::api {

struct ServerState;

void add_builtin_routes(ServerState& state);

}  // namespace armd::api
