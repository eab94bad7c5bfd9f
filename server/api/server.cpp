#include "api/server.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <utility>

#include "api/builtin_routes.hpp"
#include "api/listener.hpp"
#include "api/process_metrics.hpp"
#include "api/request_pipeline.hpp"
#include "api/server_state.hpp"
#include "api/tls_context.hpp"

namespace armd::api {

using Clock = ControlLease::Clock;

namespace {

constexpr std::array kCloseReasons{
    std::pair{CloseReason::displaced_peer, "displaced_peer"},
    std::pair{CloseReason::displaced_global, "displaced_global"},
    std::pair{CloseReason::refused_peer, "refused_peer"},
    std::pair{CloseReason::refused_full, "refused_full"},
    std::pair{CloseReason::header_timeout, "header_timeout"},
    std::pair{CloseReason::body_timeout, "body_timeout"},
    std::pair{CloseReason::idle_timeout, "idle_timeout"},
    std::pair{CloseReason::ws_auth_timeout, "ws_auth_timeout"},
    std::pair{CloseReason::ws_idle_timeout, "ws_idle_timeout"},
    std::pair{CloseReason::tls_failed, "tls_failed"},
};

}  // namespace

ServerState::ServerState(boost::asio::io_context& io_context, ServerConfig server_config,
                         std::string api_token)
    : io(io_context),
      config(std::move(server_config)),
      token(std::move(api_token)),
      lease(config.lease_timeout),
      throttle(config.auth_throttle),
      lease_timer(io_context),
      connections(metrics.gauge("armd_http_connections", "Open HTTP and WebSocket connections")),
      ws_clients(metrics.gauge("armd_ws_clients", "Open WebSocket sessions")) {
    for (const auto& [reason, name] : kCloseReasons) {
        closed_.push_back(&metrics.counter("armd_connections_closed_total",
                                           "Connections the server ended early, by reason",
                                           {{"reason", name}}));
    }
    add_process_metrics(metrics);
    add_build_info(metrics);
    hub.add_topic("lease", TopicKind::event);
    lease.on_change([this](const std::optional<ControlLease::Holder>&) {
        (void)hub.publish("lease", lease_json());
    });
}

bool ServerState::admit(const std::string& peer) {
    const auto verdict = admission_.admit(peer, config.limits, Clock::now());
    connections.set(static_cast<double>(admission_.size()));
    switch (verdict) {
        case Admission::Verdict::admitted: return true;
        case Admission::Verdict::displaced_peer: count_close(CloseReason::displaced_peer); return true;
        case Admission::Verdict::displaced_global: count_close(CloseReason::displaced_global); return true;
        case Admission::Verdict::refused_peer: count_close(CloseReason::refused_peer); return false;
        case Admission::Verdict::refused_full: count_close(CloseReason::refused_full); return false;
    }
    return false;
}

void ServerState::count_close(CloseReason reason) {
    closed_[static_cast<std::size_t>(reason)]->inc();
}

std::uint64_t ServerState::add_session(const std::shared_ptr<Session>& session, std::string peer) {
    const std::uint64_t id = admission_.add(session, std::move(peer), Clock::now());
    connections.set(static_cast<double>(admission_.size()));
    return id;
}

void ServerState::remove_session(std::uint64_t id) {
    admission_.remove(id);
    ws_authenticated.erase(id);
    connections.set(static_cast<double>(admission_.size()));
}

nlohmann::json ServerState::lease_json() {
    const auto now = Clock::now();
    const auto& holder = lease.current(now);
    nlohmann::json state = {{"held", holder.has_value()},
                            {"timeout_ms", lease.timeout().count()}};
    if (holder) {
        state["holder"] = holder->label;
        state["expires_in_ms"] =
            std::chrono::duration_cast<std::chrono::milliseconds>(holder->expires - now).count();
    }
    return state;
}

void ServerState::watch_lease() {
    if (lease_timer_armed || stopping) return;
    const auto& holder = lease.current(Clock::now());
    if (!holder) return;
    lease_timer_armed = true;
    lease_timer.expires_at(holder->expires);
    lease_timer.async_wait([weak = weak_from_this()](boost::system::error_code ec) {
        auto self = weak.lock();
        if (!self) return;
        self->lease_timer_armed = false;
        // Renewals moved the expiry without re-arming; looking again expires or re-arms.
        if (!ec) self->watch_lease();
    });
}

Server::Server(boost::asio::io_context& io, ServerConfig config, std::string api_token)
    : state_(std::make_shared<ServerState>(io, std::move(config), std::move(api_token))) {
    add_builtin_routes(*state_);
}

Server::~Server() { stop(); }

Router& Server::router() { return state_->router; }
Hub& Server::hub() { return state_->hub; }
Metrics& Server::metrics() { return state_->metrics; }
ControlLease& Server::lease() { return state_->lease; }

void Server::on_ws_message(std::string type, WsHandler handler) {
    state_->ws_handlers.insert_or_assign(std::move(type), std::move(handler));
}

Status Server::start() {
    if (!state_->config.web_root.empty()) {
        auto files = StaticFiles::open(state_->config.web_root);
        if (!files) return files.error();
        state_->static_files = std::move(files).value();
    }
    if (state_->config.tls) {
        auto context = tls_context(*state_->config.tls);
        if (!context) return context.error();
        state_->tls.emplace(std::move(context).value());
    }
    return start_listener(state_);
}

std::uint16_t Server::port() const {
    if (!state_->acceptor || !state_->acceptor->is_open()) return 0;
    boost::system::error_code ec;
    return state_->acceptor->local_endpoint(ec).port();
}

void Server::stop() {
    if (state_->stopping) return;
    state_->stopping = true;
    boost::system::error_code ec;
    if (state_->acceptor) state_->acceptor->close(ec);
    state_->lease_timer.cancel();
    // Copied: a session may remove itself while being shut down.
    for (const auto& session : state_->admission_.sessions()) session->shutdown();
}

boost::asio::awaitable<Response> Server::handle(RequestContext& ctx) {
    Handled handled = co_await handle_request(*state_, ctx);
    co_return std::move(handled.response);
}

nlohmann::json Server::lease_state() const { return state_->lease_json(); }

}  // namespace armd::api
