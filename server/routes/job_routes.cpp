// POST/GET /api/jobs, GET /api/jobs/{id}, POST /api/jobs/{id}/pause|resume|stop|abort.
#include <charconv>

#include "api/schema.hpp"
#include "store/sort_modes.hpp"

#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

api::BodySpec start_spec() {
    api::Field mode{.name = "mode", .type = api::FieldType::integer, .required = true, .description = "GET /api/modes"};
    for (const auto& m : store::kSortModes) mode.one_of.emplace_back(m.number);
    return {{std::move(mode),
             {.name = "count", .type = api::FieldType::integer, .minimum = 1, .description = "objects to sort"},
             {.name = "until_empty_s", .minimum = 0, .unit = "s",
              .description = "stop once the sorting area stays empty this long"}}};
}
const api::BodySpec kStart = start_spec();

sorting::JobParams job_params(const api::Body& body) {
    sorting::JobParams params;
    params.mode = *sorting::sort_mode_from_int(static_cast<int>(body.number("mode")));
    if (const auto count = body.optional_integer("count")) params.count = static_cast<int>(*count);
    params.until_empty_s = body.optional_number("until_empty_s");
    return params;
}

api::Response start_job(Domain& d, api::RequestContext& ctx) {
    const auto params = job_params(ctx.body_fields());
    auto job = d.sorting->start_job(params);
    if (!job) return domain_error(job.error());
    return api::json_response(job_json(*job), 201);
}

api::Response list_jobs(Domain& d, api::RequestContext& ctx) {
    const auto limit = query_integer(ctx, "limit");
    if (!limit) return bad_request(limit.error());
    const auto offset = query_integer(ctx, "offset");
    if (!offset) return bad_request(offset.error());
    if (auto page = store::validate_page(limit->value_or(50), offset->value_or(0)); !page)
        return bad_request(make_field_error("invalid_request", page.error().field, page.error().message));
    auto page = d.store->list_jobs(limit->value_or(50), offset->value_or(0));
    if (!page) return domain_error(page.error());
    json rows = json::array();
    for (const auto& job : page->rows) rows.push_back(stored_job_json(job));
    return api::json_response({{"total", page->total}, {"rows", rows}});
}

std::optional<std::int64_t> job_id(const api::RequestContext& ctx) {
    const auto text = ctx.param("id");
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return id;
}

api::Response unknown_job(const api::RequestContext& ctx) {
    return api::error_response(404, "unknown_job", "no job " + std::string(ctx.param("id")));
}

// The running job live from the service; any other from the store.
api::Response get_job(Domain& d, api::RequestContext& ctx) {
    const auto id = job_id(ctx);
    if (!id) return unknown_job(ctx);
    if (const auto current = d.sorting->current_job(); current && current->id == *id && d.sorting->busy())
        return api::json_response(job_json(*current));
    auto job = d.store->get_job(*id);
    if (!job) return job.error().code == "not_found" ? unknown_job(ctx) : domain_error(job.error());
    return api::json_response(stored_job_json(*job));
}

// Controls name a job; only the one running can be controlled.
std::optional<api::Response> not_the_running_job(Domain& d, api::RequestContext& ctx) {
    const auto id = job_id(ctx);
    if (!id) return unknown_job(ctx);
    const auto current = d.sorting->current_job();
    if (current && current->id == *id && d.sorting->busy()) return std::nullopt;
    if (auto stored = d.store->get_job(*id); !stored) return unknown_job(ctx);
    return api::error_response(409, "job_not_running", "job " + std::to_string(*id) + " is not running");
}

api::Response control(Domain& d, api::RequestContext& ctx, Result<sorting::JobSnapshot> (sorting::SortingService::*action)()) {
    if (auto refused = not_the_running_job(d, ctx)) return *refused;
    auto job = (d.sorting->*action)();
    if (!job) return domain_error(job.error());
    return api::json_response(job_json(*job));
}

awaitable<api::Response> abort_job(Domain& d, api::RequestContext& ctx) {
    if (auto refused = not_the_running_job(d, ctx)) co_return *refused;
    auto job = co_await d.sorting->abort();
    if (!job) co_return domain_error(job.error());
    co_return api::json_response(job_json(*job));
}

std::vector<api::ErrorSpec> job_control_errors() {
    return {{404, {"unknown_job"}}, {409, {"job_not_running", "invalid_transition", "no_job"}}};
}

void add_control(api::Server& server, Domain& d, const std::string& name,
                 Result<sorting::JobSnapshot> (sorting::SortingService::*action)()) {
    server.router().add("POST", "/api/jobs/{id}/" + name,
                        {.summary = name + " the running job", .access = api::Access::control,
                         .response_schema = api::schema::ref("Job"), .errors = job_control_errors()},
                        api::SyncHandler([&d, action](api::RequestContext& ctx) { return control(d, ctx, action); }));
}

}  // namespace

void add_job_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    r.add("POST", "/api/jobs",
          {.summary = "Start a sort mode; 409 if a job runs", .access = api::Access::control,
           .body = kStart, .response_schema = ref("Job"), .success_status = 201,
           .errors = {{400, {"invalid_parameters"}}, {409, {"job_running", "motion_running"}},
                      {422, {"link_down", "stopped", "keep_out"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return start_job(d, ctx); }));
    r.add("GET", "/api/jobs",
          {.summary = "Jobs, newest first", .access = api::Access::public_read, .response_schema = ref("JobPage"),
           .query = {{.name = "limit", .type = api::FieldType::integer, .minimum = 0, .description = "50 if absent"},
                     {.name = "offset", .type = api::FieldType::integer, .minimum = 0}},
           .errors = {{400, {"invalid_request"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return list_jobs(d, ctx); }));
    r.add("GET", "/api/jobs/{id}",
          {.summary = "One job", .access = api::Access::public_read, .response_schema = ref("Job"),
           .errors = {{404, {"unknown_job"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return get_job(d, ctx); }));
    add_control(server, d, "pause", &sorting::SortingService::pause);
    add_control(server, d, "resume", &sorting::SortingService::resume);
    add_control(server, d, "stop", &sorting::SortingService::stop);
    r.add("POST", "/api/jobs/{id}/abort",
          {.summary = "Abort the running job: the arm holds at once", .access = api::Access::emergency,
           .response_schema = ref("Job"), .errors = job_control_errors()},
          api::Handler([&d](api::RequestContext& ctx) { return abort_job(d, ctx); }));
}

}  // namespace armd::routes
