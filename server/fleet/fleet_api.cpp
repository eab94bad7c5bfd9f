#include "fleet/fleet_api.hpp"

#include "api/schema.hpp"

namespace armd::fleet {

void add_fleet_api(api::Server& server, std::function<Snapshot()> current) {
    add_fleet_schemas(server.router());
    server.router().add_schema(std::string("ws.") + kFleetTopic,
                               api::schema::topic_message(kFleetTopic, api::schema::ref("Fleet")));
    // A sample topic: a page that falls behind needs only the latest view, never the ones between.
    server.hub().add_topic(kFleetTopic, api::TopicKind::sample);
    server.router().add("GET", "/api/fleet",
                        {.summary = "Every cell on the broker: online, link, job, objects per minute, counts",
                         .access = api::Access::public_read,
                         .response_schema = api::schema::ref("Fleet")},
                        api::SyncHandler([current = std::move(current)](api::RequestContext&) {
                            return api::json_response(snapshot_json(current()));
                        }));
}

void publish_fleet(api::Server& server, const Snapshot& snapshot) {
    (void)server.hub().publish(kFleetTopic, snapshot_json(snapshot));
}

}  // namespace armd::fleet
