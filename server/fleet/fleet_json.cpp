#include "fleet/fleet_json.hpp"

#include "api/schema.hpp"
#include "common/time_text.hpp"
#include "routes/domain_schemas.hpp"

namespace armd::fleet {

namespace {

using nlohmann::json;
using namespace api::schema;

template <typename T>
json or_null(const std::optional<T>& value) {
    return value ? json(*value) : json(nullptr);
}

json presence_json(Presence presence) {
    if (presence == Presence::unknown) return nullptr;
    return presence == Presence::online;
}

json job_json(const std::optional<JobSummary>& job) {
    if (!job) return nullptr;
    return {{"id", job->id}, {"mode", job->mode}, {"status", job->status}, {"step", or_null(job->step)}};
}

json counts_json(const std::optional<Counts>& counts) {
    if (!counts) return nullptr;
    json out = json::object();
    for (std::size_t i = 0; i < kCountNames.size(); ++i) out[std::string(kCountNames[i])] = (*counts)[i];
    return out;
}

json cell_json(const CellRow& row) {
    return {{"cell", row.cell},
            {"online", presence_json(row.presence)},
            {"link", or_null(row.link)},
            {"job", job_json(row.job)},
            {"objects_per_minute", row.objects_per_minute},
            {"counts", counts_json(row.counts)},
            {"page_url", or_null(row.page_url)},
            {"last_seen", iso_text(std::chrono::time_point_cast<std::chrono::microseconds>(row.last_seen))}};
}

// The cells' own Counts, taken from the one declaration of it rather than written again.
json cell_counts_schema() {
    api::Router declared;
    routes::add_domain_schemas(declared);
    return declared.schemas().at("Counts");
}

}  // namespace

json snapshot_json(const Snapshot& snapshot) {
    json cells = json::array();
    for (const auto& row : snapshot.cells) cells.push_back(cell_json(row));
    return {{"broker", {{"url", snapshot.broker.url},
                        {"connected", snapshot.broker.connected},
                        {"last_error", or_null(snapshot.broker.last_error)}}},
            {"cells", std::move(cells)}};
}

void add_fleet_schemas(api::Router& router) {
    router.add_schema("Counts", cell_counts_schema());
    const json job = object({{"id", integer()},
                             {"mode", integer()},
                             {"status", string()},
                             {"step", with_description(nullable(string()), "live jobs only")}});
    router.add_schema(
        "FleetCell",
        object({{"cell", string()},
                {"online", with_description(nullable(boolean()), "its `online` topic; null until that arrived")},
                {"link", with_description(nullable(string()), "the cell's link to its arm (Link.state); null until its status arrived")},
                {"job", with_description(nullable(job), "the current or last job, from its status and job topics")},
                {"objects_per_minute", with_description(integer(), "distinct objects that arrived in the last 60 s")},
                {"counts", with_description(nullable(ref("Counts")), "the cell's whole history; null until its counts arrived")},
                {"page_url", with_description(nullable(string()), "the cell's own page (MqttState.page_url)")},
                {"last_seen", with_description(string(), "ISO 8601 UTC: when this view last had a message of the cell")}}));
    router.add_schema(
        "Fleet",
        object({{"broker", object({{"url", string()},
                                   {"connected", boolean()},
                                   {"last_error", with_description(nullable(string()), "why the last connection failed or ended")}})},
                {"cells", with_description(array(ref("FleetCell")), "every cell heard of, by name")}}));
}

}  // namespace armd::fleet
