#pragma once
// What `armd fleet serve` answers besides the page's files: `GET /api/fleet` and the `fleet`
// WebSocket topic, both the Fleet shape (fleet_json.hpp). Read-only: nothing here reaches a cell.
#include <functional>

#include "api/server.hpp"
#include "fleet/fleet_json.hpp"

namespace armd::fleet {

inline constexpr const char* kFleetTopic = "fleet";

// `current` is the view as of the request.
void add_fleet_api(api::Server& server, std::function<Snapshot()> current);
void publish_fleet(api::Server& server, const Snapshot& snapshot);

}  // namespace armd::fleet
