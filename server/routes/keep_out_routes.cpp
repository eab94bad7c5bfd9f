// The keep-out zones: GET /api/keep-out (the margin, the body's radii, the table and every zone),
// PUT /api/keep-out/zones/{name} (add or replace one) and DELETE /api/keep-out/zones/{name}, each
// change in effect for the next move and saved into the config.
#include "api/schema.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"
#include "sorting/keep_out_section.hpp"

namespace armd::routes {

using nlohmann::json;

namespace {

api::Response keep_out_response(const Domain& d) {
    return api::json_response(json(sorting::keep_out_json(d.sorting->keep_out())));
}

api::Response put_zone(Domain& d, api::RequestContext& ctx) {
    const auto& body = ctx.body_fields();
    const json written = {{"name", std::string(ctx.param("name"))},
                          {"min_mm", body.numbers("min_mm")},
                          {"max_mm", body.numbers("max_mm")}};
    auto zone = sorting::parse_zone(written, "zone");
    if (!zone) return domain_error(zone.error());
    if (auto set = d.sorting->put_zone(std::move(*zone)); !set) return domain_error(set.error());
    return keep_out_response(d);
}

api::Response remove_zone(Domain& d, api::RequestContext& ctx) {
    if (auto removed = d.sorting->remove_zone(ctx.param("name")); !removed) return domain_error(removed.error());
    return keep_out_response(d);
}

const api::BodySpec kZone{{
    {.name = "min_mm", .type = api::FieldType::numbers, .required = true, .count = 3, .unit = "mm",
     .description = "the box's lowest corner [x, y, z] in base coordinates"},
    {.name = "max_mm", .type = api::FieldType::numbers, .required = true, .count = 3, .unit = "mm",
     .description = "its highest corner; every coordinate above min_mm's"}}};

}  // namespace

void add_keep_out_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const std::vector<api::ErrorSpec> change_errors = {
        {409, {"job_running", "motion_running", "zone_occupied"}},
        {422, {"invalid_keep_out", "invalid_config"}},
        {500, {"config_unwritable", "config_unreadable", "config_syntax"}}};
    r.add("GET", "/api/keep-out",
          {.summary = "The keep-out zones, the margin, the arm's body radii and whether the table counts",
           .access = api::Access::public_read, .response_schema = ref("KeepOut")},
          api::SyncHandler([&d](api::RequestContext&) { return keep_out_response(d); }));
    r.add("PUT", "/api/keep-out/zones/{name}",
          {.summary = "Add a keep-out zone, or replace the one of this name; in effect at once and saved",
           .access = api::Access::control, .body = kZone, .response_schema = ref("KeepOut"), .errors = change_errors},
          api::SyncHandler([&d](api::RequestContext& ctx) { return put_zone(d, ctx); }));
    r.add("DELETE", "/api/keep-out/zones/{name}",
          {.summary = "Remove a keep-out zone; in effect at once and saved", .access = api::Access::control,
           .response_schema = ref("KeepOut"), .errors = with(change_errors, {{404, {"unknown_zone"}}})},
          api::SyncHandler([&d](api::RequestContext& ctx) { return remove_zone(d, ctx); }));
}

}  // namespace armd::routes
