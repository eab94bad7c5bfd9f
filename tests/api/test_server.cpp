#include "test_server.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/asio/as_tuple.hpp>
#include <nlohmann/json.hpp>

#include <stdexcept>

namespace armd::api::test {

using nlohmann::json;

ServerConfig test_config() {
    ServerConfig config;
    config.port = 0;
    config.lease_timeout = std::chrono::milliseconds(400);
    config.limits.header_timeout = std::chrono::milliseconds(300);
    config.limits.body_timeout = std::chrono::milliseconds(300);
    config.limits.idle_timeout = std::chrono::milliseconds(2000);
    config.limits.ws_auth_timeout = std::chrono::milliseconds(300);
    config.limits.ws_close_timeout = std::chrono::milliseconds(300);
    config.auth_throttle.block_after = 1000;
    return config;
}

TestServer::TestServer(ServerConfig config, const std::function<void(Server&)>& extra_setup)
    : server_(std::make_unique<Server>(io_, std::move(config), kToken)),
      finished_future_(finished_.get_future().share()),
      slow_gate_(std::make_unique<boost::asio::steady_timer>(io_)) {
    add_demo_routes();
    if (extra_setup) extra_setup(*server_);
    if (auto started = server_->start(); !started) {
        throw std::runtime_error(started.error().message);
    }
    port_ = server_->port();
    thread_ = std::thread([this] {
        io_.run();
        finished_.set_value();
    });
}

TestServer::~TestServer() {
    stop();
    // Parked handlers must not keep run() alive.
    release_slow();
    thread_.join();
    server_.reset();
}

void TestServer::post(std::function<void()> f) { boost::asio::post(io_, std::move(f)); }

void TestServer::stop() { on_io([this] { server_->stop(); }); }

bool TestServer::io_finished_within(std::chrono::milliseconds timeout) {
    return finished_future_.wait_for(timeout) == std::future_status::ready;
}

std::future<void> TestServer::slow_entered() { return slow_entered_.get_future(); }

void TestServer::release_slow() { on_io([this] { slow_gate_->cancel(); }); }

void TestServer::add_demo_routes() {
    Router& router = server_->router();
    router.add("GET", "/api/echo/{id}",
               {.summary = "Echo a path parameter", .access = Access::public_read,
                .response_schema = {{"type", "object"}}, .query = {{.name = "q", .type = FieldType::string}}},
               SyncHandler([](RequestContext& ctx) {
                   return json_response({{"id", ctx.param("id")},
                                         {"q", ctx.query("q").value_or("")},
                                         {"authenticated", ctx.authenticated()}});
               }));
    router.add("GET", "/api/echo/stats",
               {.summary = "A literal sibling of /api/echo/{id}", .access = Access::public_read},
               SyncHandler([](RequestContext&) { return json_response({{"stats", true}}); }));
    router.add("POST", "/api/echo",
               {.summary = "Echo a JSON body", .access = Access::token},
               SyncHandler([](RequestContext& ctx) {
                   auto body = ctx.json();
                   if (!body) return error_response(body.error());
                   return json_response({{"body", *body.value()}});
               }));
    router.add("POST", "/api/move",
               {.summary = "Needs the lease", .access = Access::control},
               SyncHandler([](RequestContext& ctx) {
                   return json_response({{"moved", true}, {"lease", *ctx.lease_id()}});
               }));
    router.add("POST", "/api/estop",
               {.summary = "Emergency: any authenticated client", .access = Access::emergency},
               SyncHandler([](RequestContext&) { return json_response({{"stopped", true}}); }));
    router.add("GET", "/api/throw", {.summary = "Fails", .access = Access::open},
               SyncHandler([](RequestContext&) -> Response {
                   throw std::runtime_error("handler bug");
               }));
    router.add("GET", "/api/slow", {.summary = "Completes later", .access = Access::open},
               [this](RequestContext&) -> boost::asio::awaitable<Response> {
                   slow_gate_->expires_at(boost::asio::steady_timer::time_point::max());
                   slow_entered_.set_value();
                   co_await slow_gate_->async_wait(
                       boost::asio::as_tuple(boost::asio::use_awaitable));
                   co_return json_response({{"slow", "done"}});
               });
}

}  // namespace armd::api::test
