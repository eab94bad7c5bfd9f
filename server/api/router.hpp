#pragma once
// Method + path pattern → handler, with the metadata the pipeline enforces (access) and the
// OpenAPI document is generated from. Registering a domain route:
//
//   router.add("GET", "/api/jobs/{id}",
//              {.summary = "One job", .access = Access::public_read, .response_schema = job_schema},
//              [&](RequestContext& ctx) { return json_response(jobs.find(ctx.param("id"))); });
//
// A handler that has to wait (a device reply) is a coroutine on the server's io_context:
//
//   [&](RequestContext& ctx) -> boost::asio::awaitable<Response> { co_return ...; }
#include <boost/asio/awaitable.hpp>
#include <nlohmann/json.hpp>

#include <deque>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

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

struct RouteMeta {
    std::string summary = {};
    Access access = Access::token;
    nlohmann::json request_schema = nullptr;   // JSON Schema of the body; null: no body
    bool body_optional = false;
    nlohmann::json response_schema = nullptr;  // of the success body; null: none documented
    unsigned success_status = 200;
    std::vector<std::string> query_params = {};  // names, for the document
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

private:
    std::deque<Route> routes_;  // deque: Match keeps pointers across later additions
};

}  // namespace armd::api
