#pragma once
// Method + path pattern → handler, with the one declaration of the route that the pipeline
// enforces (access, body) and the OpenAPI document is generated from: its body's fields, the
// schema of its answer, and the errors it answers with besides the pipeline's own. Registering:
//
//   router.add("POST", "/api/jobs",
//              {.summary = "Start a sort mode", .access = Access::control, .body = kStartJob,
//               .response_schema = schema::ref("Job"), .success_status = 201,
//               .errors = {{409, {"job_running"}}}},
//              [&](RequestContext& ctx) { return start(ctx.body_fields()); });
//
// A handler that has to wait (a device reply) is a coroutine on the server's io_context:
//
//   [&](RequestContext& ctx) -> boost::asio::awaitable<Response> { co_return ...; }
#include <boost/asio/awaitable.hpp>
#include <nlohmann/json.hpp>

#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/body_spec.hpp"
#include "api/request_context.hpp"
#include "api/response.hpp"

namespace armd::api {

// Checked by the server before the handler runs, in this order: Origin (state-changing methods),
// token, lease. Handlers never repeat these checks.
enum class Access {
    open,         // anyone, always (the OpenAPI document)
    public_read,  // anyone if config.public_reads, else a token
    token,        // a valid token
    control,      // a token and the control lease (X-Lease-Id); may move the arm
    emergency,    // a token, lease or not: emergency stop must work for everyone
};

std::string_view access_name(Access access);

// An answer a route gives besides success, with the error codes it carries.
struct ErrorSpec {
    unsigned status;
    std::vector<std::string> codes;
};

struct RouteMeta {
    std::string summary = {};
    Access access = Access::token;
    std::optional<BodySpec> body = {};  // none: the route takes no body
    nlohmann::json response_schema = nullptr;  // of the success body; null: no body (204)
    unsigned success_status = 200;
    std::string content_type = "application/json";  // of the success body
    std::vector<Field> query = {};  // parameters, for the document; the handler reads them
    std::vector<ErrorSpec> errors = {};  // the pipeline adds its own (400 body, 401, 403, 409 lease, 429)
};

using Handler = std::function<boost::asio::awaitable<Response>(RequestContext&)>;
using SyncHandler = std::function<Response(RequestContext&)>;

struct Route {
    std::string method;
    std::string pattern;
    RouteMeta meta;
    Handler handler;
    std::vector<std::string> segments;  // pattern split at '/', "{name}" kept as is
};

class Router {
public:
    struct Match {
        const Route* route = nullptr;  // null: see `allowed`
        std::map<std::string, std::string, std::less<>> params;
        std::vector<std::string> allowed;  // methods the path supports, when route is null
    };

    // Throws std::invalid_argument on a malformed pattern or a duplicate method + pattern:
    // routes are registered at start-up, so these are programming errors.
    void add(std::string method, std::string pattern, RouteMeta meta, Handler handler);
    void add(std::string method, std::string pattern, RouteMeta meta, SyncHandler handler);

    // HEAD is answered by GET routes. No route and empty `allowed`: 404; else 405.
    Match match(std::string_view method, std::string_view path) const;

    const std::deque<Route>& routes() const { return routes_; }

    // A named schema for the document's components (shared shapes, WebSocket messages). Throws
    // std::invalid_argument on a name given twice with another schema.
    void add_schema(const std::string& name, nlohmann::json schema);
    const std::map<std::string, nlohmann::json, std::less<>>& schemas() const { return schemas_; }

private:
    std::deque<Route> routes_;  // deque: Match keeps pointers across later additions
    std::map<std::string, nlohmann::json, std::less<>> schemas_;
};

}  // namespace armd::api
