// Programs (docs/programs.md): GET /api/programs, GET/PUT/DELETE /api/programs/{name},
// GET /api/programs/{name}/versions, POST /api/programs/check, POST /api/programs/{name}/run,
// GET /api/program-runs, /api/program-runs/current and /api/program-runs/{id}, and
// POST /api/program-runs/current/pause|resume|stop|abort.
#include <charconv>

#include "api/schema.hpp"
#include "programs/program_service.hpp"
#include "routes/body.hpp"
#include "routes/http_errors.hpp"
#include "routes/program_json.hpp"
#include "routes/route_groups.hpp"

namespace armd::routes {

using boost::asio::awaitable;
using nlohmann::json;

namespace {

const api::BodySpec kDocument{{
    {.name = "steps", .type = api::FieldType::document, .required = true,
     .description = "the steps (docs/programs.md)", .schema = api::schema::array(api::schema::ref("ProgramStep"))},
    {.name = "description", .type = api::FieldType::string},
    {.name = "name", .type = api::FieldType::string, .description = "if given, the program's name (a file's own)"}}};
const api::BodySpec kRun{{{.name = "version", .type = api::FieldType::integer, .minimum = 1, .description = "the latest if absent"},
                          {.name = "step_mode", .type = api::FieldType::boolean,
                           .description = "pause before every step; each resume runs one"}},
                         /*optional=*/true};

json document_of(const api::Body& body) {
    json document = {{"steps", body.document("steps")}};
    if (body.has("description")) document["description"] = body.string("description");
    if (body.has("name")) document["name"] = body.string("name");
    return document;
}

api::Response list_programs(Domain& d) {
    auto all = store::list_programs(d.programs->store().database());
    if (!all) return domain_error(all.error());
    json rows = json::array();
    for (const auto& v : *all) rows.push_back(program_summary_json(v));
    return api::json_response({{"programs", rows}});
}

api::Response get_program(Domain& d, api::RequestContext& ctx) {
    const auto version = query_integer(ctx, "version");
    if (!version) return bad_request(version.error());
    auto found = store::get_program(d.programs->store().database(), ctx.param("name"), *version);
    if (!found) return domain_error(found.error());
    return api::json_response(program_version_json(*found));
}

api::Response versions(Domain& d, api::RequestContext& ctx) {
    auto all = store::program_versions(d.programs->store().database(), ctx.param("name"));
    if (!all) return domain_error(all.error());
    json rows = json::array();
    for (const auto& v : *all) rows.push_back(program_summary_json(v));
    return api::json_response({{"versions", rows}});
}

api::Response save(Domain& d, api::RequestContext& ctx) {
    auto saved = d.programs->save(ctx.param("name"), document_of(ctx.body_fields()));
    if (!saved) return domain_error(saved.error());
    return api::json_response(program_version_json(*saved));
}

api::Response remove(Domain& d, api::RequestContext& ctx) {
    if (auto gone = store::delete_program(d.programs->store().database(), ctx.param("name")); !gone)
        return domain_error(gone.error());
    return api::no_content();
}

api::Response check(Domain& d, api::RequestContext& ctx) {
    const auto& body = ctx.body_fields();
    auto program = programs::parse_program(document_of(body), body.has("name") ? body.string("name") : "unsaved");
    if (!program) return domain_error(program.error());
    return api::json_response(program_check_json(d.programs->check(*program)));
}

api::Response run(Domain& d, api::RequestContext& ctx) {
    const auto& body = ctx.body_fields();
    auto started = d.programs->start(ctx.param("name"), body.optional_integer("version"),
                                     body.optional_boolean("step_mode").value_or(false));
    if (!started) return domain_error(started.error());
    return api::json_response(program_run_json(*started), 202);
}

api::Response list_runs(Domain& d, api::RequestContext& ctx) {
    const auto limit = query_integer(ctx, "limit");
    if (!limit) return bad_request(limit.error());
    const auto offset = query_integer(ctx, "offset");
    if (!offset) return bad_request(offset.error());
    auto& db = d.programs->store().database();
    auto page = store::list_program_runs(db, limit->value_or(50), offset->value_or(0));
    if (!page) return domain_error(page.error());
    json rows = json::array();
    for (const auto& listed : page->rows) {
        auto run = store::get_program_run(db, listed.id);
        if (!run) return domain_error(run.error());
        rows.push_back(stored_run_json(*run, false));
    }
    return api::json_response({{"runs", rows}, {"total", page->total}});
}

api::Response current_run(Domain& d) {
    const auto current = d.programs->current();
    if (!current) return api::error_response(404, "no_run", "no program has run since armd started");
    return api::json_response(program_run_json(*current));
}

api::Response get_run(Domain& d, api::RequestContext& ctx) {
    const auto text = ctx.param("id");
    std::int64_t id = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (ec != std::errc{} || end != text.data() + text.size())
        return api::error_response(404, "unknown_run", "no program run " + std::string(text));
    auto run = store::get_program_run(d.programs->store().database(), id);
    if (!run) return domain_error(run.error());
    json out = stored_run_json(*run, true);
    // The live figures of the run in progress, which the store has only step by step.
    if (const auto live = d.programs->current(); live && live->id == id && !sorting::is_final(live->state)) {
        const json steps = out["steps"];
        out = program_run_json(*live);
        out["steps"] = steps;
    }
    return api::json_response(out);
}

using Control = Result<programs::RunSnapshot> (programs::ProgramService::*)();

api::Response control(Domain& d, Control action) {
    auto run = (d.programs->*action)();
    if (!run) return domain_error(run.error());
    return api::json_response(program_run_json(*run));
}

awaitable<api::Response> abort_run(Domain& d) {
    auto run = co_await d.programs->abort();
    if (!run) co_return domain_error(run.error());
    co_return api::json_response(program_run_json(*run));
}

std::vector<api::ErrorSpec> run_refusals() {
    auto errors = motion_errors();
    errors.push_back({404, {"unknown_program"}});
    errors.push_back({422, {"ir_timeout", "sort_cycle_failed", "keep_out"}});
    errors.push_back({500, {"db_error"}});
    return errors;
}

void add_program_runs(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    r.add("GET", "/api/program-runs",
          {.summary = "Program runs, newest first", .access = api::Access::public_read,
           .response_schema = ref("ProgramRunPage"),
           .query = {{.name = "limit", .type = api::FieldType::integer, .minimum = 0, .description = "50 if absent"},
                     {.name = "offset", .type = api::FieldType::integer, .minimum = 0}},
           .errors = {{400, {"invalid_request"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return list_runs(d, ctx); }));
    r.add("GET", "/api/program-runs/current",
          {.summary = "The program running, else the last one to end since armd started", .access = api::Access::public_read,
           .response_schema = ref("ProgramRun"), .errors = {{404, {"no_run"}}}},
          api::SyncHandler([&d](api::RequestContext&) { return current_run(d); }));
    r.add("GET", "/api/program-runs/{id}",
          {.summary = "One program run with every step it executed", .access = api::Access::public_read,
           .response_schema = ref("ProgramRun"), .errors = {{404, {"unknown_run"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return get_run(d, ctx); }));
    const std::vector<api::ErrorSpec> control_errors = {{409, {"no_run", "invalid_transition"}}};
    const std::pair<const char*, Control> controls[] = {{"pause", &programs::ProgramService::pause},
                                                        {"resume", &programs::ProgramService::resume},
                                                        {"stop", &programs::ProgramService::stop}};
    // A plain loop variable: clang 14 (the fuzz build) cannot capture a structured binding.
    for (const auto& entry : controls) {
        const Control action = entry.second;
        r.add("POST", std::string("/api/program-runs/current/") + entry.first,
              {.summary = std::string(entry.first) + " the running program", .access = api::Access::control,
               .response_schema = ref("ProgramRun"), .errors = control_errors},
              api::SyncHandler([&d, action](api::RequestContext&) { return control(d, action); }));
    }
    r.add("POST", "/api/program-runs/current/abort",
          {.summary = "Hold the arm now and end the running program as aborted", .access = api::Access::control,
           .response_schema = ref("ProgramRun"), .errors = {{409, {"no_run"}}}},
          api::Handler([&d](api::RequestContext&) { return abort_run(d); }));
}

}  // namespace

void add_program_routes(api::Server& server, Domain& d) {
    using namespace api::schema;
    auto& r = server.router();
    const std::vector<api::ErrorSpec> invalid = {{422, {"invalid_program"}}, {500, {"db_error"}}};
    r.add("GET", "/api/programs",
          {.summary = "Every saved program, its latest version", .access = api::Access::public_read,
           .response_schema = ref("ProgramList"), .errors = {{500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext&) { return list_programs(d); }));
    r.add("GET", "/api/programs/{name}",
          {.summary = "A program, its latest version or the one asked for", .access = api::Access::public_read,
           .response_schema = ref("Program"),
           .query = {{.name = "version", .type = api::FieldType::integer, .minimum = 1}},
           .errors = {{400, {"invalid_request"}}, {404, {"unknown_program"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return get_program(d, ctx); }));
    r.add("PUT", "/api/programs/{name}",
          {.summary = "Save a program: a new version each time", .access = api::Access::control, .body = kDocument,
           .response_schema = ref("Program"), .errors = invalid},
          api::SyncHandler([&d](api::RequestContext& ctx) { return save(d, ctx); }));
    r.add("DELETE", "/api/programs/{name}",
          {.summary = "Delete a program and its versions; its runs keep their records", .access = api::Access::control,
           .success_status = 204, .errors = {{404, {"unknown_program"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return remove(d, ctx); }));
    r.add("GET", "/api/programs/{name}/versions",
          {.summary = "Every version of a program, newest first", .access = api::Access::public_read,
           .response_schema = ref("ProgramVersions"), .errors = {{404, {"unknown_program"}}, {500, {"db_error"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return versions(d, ctx); }));
    r.add("POST", "/api/programs/check",
          {.summary = "Check a program against the arm as it stands: its timeline, or the first failing step",
           .access = api::Access::token, .body = kDocument, .response_schema = ref("ProgramCheck"),
           .errors = {{422, {"invalid_program"}}}},
          api::SyncHandler([&d](api::RequestContext& ctx) { return check(d, ctx); }));
    r.add("POST", "/api/programs/{name}/run",
          {.summary = "Check a saved program and run it; 422 naming the step the check refuses",
           .access = api::Access::control, .body = kRun, .response_schema = ref("ProgramRun"), .success_status = 202,
           .errors = run_refusals()},
          api::SyncHandler([&d](api::RequestContext& ctx) { return run(d, ctx); }));
    add_program_runs(server, d);
}

}  // namespace armd::routes
