#pragma once
// The plant view as one JSON document, the `Fleet` shape (docs/fleet.md "Plant view"): what
// `armd fleet --json` prints a line of, `GET /api/fleet` answers and the `fleet` WebSocket topic
// carries. Its writer and its schema sit side by side here, the only place either is written.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "api/router.hpp"
#include "fleet/fleet_view.hpp"

namespace armd::fleet {

// The view's own connection to the broker.
struct BrokerState {
    std::string url;
    bool connected = false;
    std::optional<std::string> last_error;  // why the last connection failed or ended

    bool operator==(const BrokerState&) const = default;
};

struct Snapshot {
    BrokerState broker;
    std::vector<CellRow> cells;

    bool operator==(const Snapshot&) const = default;
};

nlohmann::json snapshot_json(const Snapshot& snapshot);

// "Fleet" and "FleetCell", with the cells' own "Counts" as the cells publish it.
void add_fleet_schemas(api::Router& router);

}  // namespace armd::fleet
