#include "api/listener.hpp"

#include <boost/asio/as_tuple.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/use_awaitable.hpp>

#include <string>

#include "api/http_session.hpp"
#include "api/server_state.hpp"
#include "common/log.hpp"

namespace armd::api {
namespace {

namespace net = boost::asio;
using net::ip::tcp;

Error listen_error(const ServerState& state, const boost::system::error_code& ec) {
    return make_error("listen_failed", "cannot listen on " + state.config.address + ":" +
                                           std::to_string(state.config.port) + ": " +
                                           ec.message());
}

// A peer already gone, or one nobody can make room for: closed unanswered, and the loop goes on
// accepting (a listener that pauses at the limit locks everyone out).
void take(const std::shared_ptr<ServerState>& state, tcp::socket socket) {
    boost::system::error_code ec;
    std::string peer = socket.remote_endpoint(ec).address().to_string();
    if (ec || !state->admit(peer)) {
        socket.close(ec);
        return;
    }
    start_http_session(state, std::move(socket), std::move(peer));
}

// Under a flood the kernel's queue is long and a page's new connection waits behind every one
// queued before it: each wake-up takes up to this many more that are already waiting, without a
// round trip through the scheduler for each, yet leaves the other sessions their turn.
constexpr int kAcceptBatch = 16;

net::awaitable<void> accept_loop(std::shared_ptr<ServerState> state) {
    // A failing accept (out of file descriptors) must not spin the one thread.
    net::steady_timer backoff(state->io);
    state->acceptor->non_blocking(true);
    while (state->acceptor->is_open()) {
        auto [ec, socket] = co_await state->acceptor->async_accept(net::as_tuple(net::use_awaitable));
        if (ec) {
            if (state->stopping || ec == net::error::operation_aborted) co_return;
            log::warn("http.accept_failed", {{"error", ec.message()}});
            backoff.expires_after(std::chrono::milliseconds(50));
            co_await backoff.async_wait(net::as_tuple(net::use_awaitable));
            continue;
        }
        take(state, std::move(socket));
        for (int more = 0; more < kAcceptBatch; ++more) {
            tcp::socket next(state->io);
            if (state->acceptor->accept(next, ec); ec) break;
            take(state, std::move(next));
        }
    }
}

}  // namespace

Status start_listener(const std::shared_ptr<ServerState>& state) {
    boost::system::error_code ec;
    const auto address = net::ip::make_address(state->config.address, ec);
    if (ec) return listen_error(*state, ec);
    tcp::acceptor acceptor(state->io);
    const tcp::endpoint endpoint(address, state->config.port);
    if (acceptor.open(endpoint.protocol(), ec); ec) return listen_error(*state, ec);
    if (acceptor.set_option(net::socket_base::reuse_address(true), ec); ec) {
        return listen_error(*state, ec);
    }
    if (acceptor.bind(endpoint, ec); ec) return listen_error(*state, ec);
    if (acceptor.listen(net::socket_base::max_listen_connections, ec); ec) {
        return listen_error(*state, ec);
    }
    state->acceptor.emplace(std::move(acceptor));
    log::info("http.listen", {{"address", state->config.address},
                              {"port", state->acceptor->local_endpoint(ec).port()}});
    net::co_spawn(state->io, accept_loop(state), net::detached);
    return Ok{};
}

}  // namespace armd::api
