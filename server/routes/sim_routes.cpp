// GET /api/sim: the simulator's ground truth, registered only when the app runs the simulator.
#include "api/schema.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

void add_sim_routes(api::Server& server, Domain& d) {
    if (!d.sim_truth) return;
    server.router().add("GET", "/api/sim",
                        {.summary = "The simulated world: objects, bins, servos, current now and peak",
                         .access = api::Access::public_read, .response_schema = api::schema::ref("SimTruth")},
                        api::SyncHandler([&d](api::RequestContext&) { return api::json_response(d.sim_truth()); }));
}

}  // namespace armd::routes
