#pragma once
// The schemas of the JSON shapes domain_json.cpp and the route files write, registered as the
// document's components so that routes and WebSocket topics refer to them by name ("Job",
// "Arm", ...). Each sits here next to no other definition of the shape: the contract tests
// validate every answer the integration tests receive against them.
#include "api/router.hpp"

namespace armd::routes {

void add_domain_schemas(api::Router& router);

}  // namespace armd::routes
