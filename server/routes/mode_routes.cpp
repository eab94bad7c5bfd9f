// GET /api/modes: the sort modes of the store's table, for the page's mode picker and labels.
#include "api/schema.hpp"
#include "routes/route_groups.hpp"
#include "store/sort_modes.hpp"

namespace armd::routes {

namespace {

nlohmann::json modes_json() {
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& mode : store::kSortModes) {
        modes.push_back({{"number", mode.number},
                         {"name", mode.name},
                         {"summary", mode.summary},
                         {"destinations", {{"short", mode.short_destination}, {"tall", mode.tall_destination}}},
                         {"placement", store::to_string(mode.placement)}});
    }
    return {{"modes", modes}};
}

}  // namespace

void add_mode_routes(api::Server& server, Domain&) {
    server.router().add("GET", "/api/modes",
                        {.summary = "The sort modes: number, name, and the destination of each height class",
                         .access = api::Access::public_read, .response_schema = api::schema::ref("SortModes")},
                        api::SyncHandler([](api::RequestContext&) { return api::json_response(modes_json()); }));
}

}  // namespace armd::routes
