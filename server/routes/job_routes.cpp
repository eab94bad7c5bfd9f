// POST/GET /api/jobs, GET /api/jobs/{id}, POST /api/jobs/{id}/pause|resume|stop|abort.
#include <charconv>

#include "routes/body.hpp"
#include "routes/domain_json.hpp"
#include "routes/http_errors.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

const json kJobSchema = {{"type", "object"},
                         {"properties",
                          {{"id", {{"type", "integer"}}},
                           {"mode", {{"type", "integer"}}},
                           {"status", {{"type", "string"}}},
                           {"step", {{"type", "string"}}},
                           {"counts", {{"type", "object"}}}}}};
const json kStartSchema = {{"type", "object"},
                           {"required", {"mode"}},
                           {"properties",
                            {{"mode", {{"enum", {1, 2, 3}}}},
                             {"count", {{"type", "integer"}, {"minimum", 1}}},
                             {"until_empty_s", {{"type", "number"}, {"minimum", 0}}}}}};
const json kPageSchema = {{"type", "object"},
                          {"properties", {{"total", {{"type", "integer"}}}, {"rows", {{"type", "array"}}}}}};

Result<sorting::JobParams> job_params(const json& body) {
    sorting::JobParams params;
    const auto mode = body.find("mode");
    if (mode == body.end() || !mode->is_number_integer()) return field_error("mode", "must be 1, 2 or 3");
    const auto sort_mode = sorting::sort_mode_from_int(mode->get<int>());
    if (!sort_mode) return field_error("mode", "must be 1, 2 or 3");
    params.mode = *sort_mode;
    if (const auto count = body.find("count"); count != body.end() && !count->is_null()) {
        if (!count->is_number_integer()) return field_error("count", "must be an integer");
        params.count = count->get<int>();
    }
    Error error;
    params.until_empty_s = optional_number(body, "until_empty_s", error);
    if (!error.code.empty()) return error;
    if (auto valid = sorting::validate(params); !valid) return field_error("count", valid.error().message);
    return params;
}

api::Response start_job(Domain& d, api::RequestContext& ctx) {
    auto body = body_object(ctx);
    if (!body) return domain_error(body.error());
    const auto params = job_params(**body);
    if (!params) return bad_request(params.error());
    auto job = d.sorting->start_job(*params);
    if (!job) return domain_error(job.error());
    return api::json_response(job_json(*job), 201);
}

api::Response list_jobs(Domain& d, api::RequestContext& ctx) {
    const auto limit = query_integer(ctx, "limit");
    if (!limit) return bad_request(limit.error());
    const auto offset = query_integer(ctx, "offset");
    if (!offset) return bad_request(offset.error());
    if (auto page = store::validate_page(limit->value_or(50), offset->value_or(0)); !page)
        return bad_request(field_error("limit", page.error().message));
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

void add_control(api::Server& server, Domain& d, const std::string& name,
                 Result<sorting::JobSnapshot> (sorting::SortingService::*action)()) {
    server.router().add("POST", "/api/jobs/{id}/" + name,
                        {.summary = name + " the running job", .access = api::Access::control,
                         .response_schema = kJobSchema},
                        api::SyncHandler([&d, action](api::RequestContext& ctx) { return control(d, ctx, action); }));
}

}  // namespace

void add_job_routes(api::Server& server, Domain& d) {
    auto& r = server.router();
    r.add("POST", "/api/jobs",
          {.summary = "Start a sort mode; 409 if a job runs", .access = api::Access::control,
           .request_schema = kStartSchema, .response_schema = kJobSchema, .success_status = 201},
          api::SyncHandler([&d](api::RequestContext& ctx) { return start_job(d, ctx); }));
    r.add("GET", "/api/jobs",
          {.summary = "Jobs, newest first", .access = api::Access::public_read, .response_schema = kPageSchema,
           .query_params = {"limit", "offset"}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return list_jobs(d, ctx); }));
    r.add("GET", "/api/jobs/{id}", {.summary = "One job", .access = api::Access::public_read, .response_schema = kJobSchema},
          api::SyncHandler([&d](api::RequestContext& ctx) { return get_job(d, ctx); }));
    add_control(server, d, "pause", &sorting::SortingService::pause);
    add_control(server, d, "resume", &sorting::SortingService::resume);
    add_control(server, d, "stop", &sorting::SortingService::stop);
    r.add("POST", "/api/jobs/{id}/abort",
          {.summary = "Abort the running job: the arm holds at once", .access = api::Access::emergency,
           .response_schema = kJobSchema},
          api::Handler([&d](api::RequestContext& ctx) { return abort_job(d, ctx); }));
}

}  // namespace armd::routes
