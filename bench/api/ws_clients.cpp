#include "ws_clients.hpp"

#include "ws_subscribe.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <memory>
#include <string>
#include <nlohmann/json.hpp>

namespace bench {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using asio::awaitable;
using asio::use_awaitable;
using Stream = WsStream;

namespace {

double unix_now_s() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

awaitable<nlohmann::json> read_json(Stream& ws) {
    beast::flat_buffer buffer;
    co_await ws.async_read(buffer, use_awaitable);
    const std::string text = beast::buffers_to_string(buffer.data());
    co_return nlohmann::json::parse(text);
}

std::string auth_message(const std::string& token) { return nlohmann::json{{"type", "auth"}, {"token", token}}.dump(); }

std::string subscribe_message() {
    return nlohmann::json{{"type", "subscribe"}, {"topics", {"ir"}}, {"max_rate_hz", 0}}.dump();
}

// Pushes may already interleave with the answer: skip to it.
awaitable<bool> until_subscribed(Stream& ws) {
    for (;;) {
        const auto answer = co_await read_json(ws);
        if (answer.value("type", std::string()) == "subscribed") co_return true;
    }
}

awaitable<bool> authenticate_and_subscribe(Stream& ws, std::uint16_t port, const std::string& token) {
    std::string subscribe = subscribe_message();
    co_return co_await connect_and_subscribe(ws, port, token, std::move(subscribe));
}

// Reads until the socket is closed under it by the deadline timer.
awaitable<void> client(std::shared_ptr<Stream> ws, std::uint16_t port, std::string token, WsResult& result) {
    try {
        const bool subscribed = co_await authenticate_and_subscribe(*ws, port, token);
        if (!subscribed) co_return;
        ++result.subscribed;
        for (;;) {
            const auto message = co_await read_json(*ws);
            const double received = unix_now_s();
            if (message.value("topic", std::string()) == "ir")
                result.latency_ms.push_back((received - message.at("t").get<double>()) * 1e3);
        }
    } catch (const std::exception&) {
        // Refused (e.g. the connection limit) or closed at the deadline: what was read counts.
    }
}

}  // namespace

// GCC 12 mis-handles temporaries in a co_await's full expression: every message is named first.
awaitable<bool> connect_and_subscribe(Stream& ws, std::uint16_t port, std::string token, std::string subscribe) {
    const asio::ip::tcp::endpoint server(asio::ip::make_address("127.0.0.1"), port);
    co_await beast::get_lowest_layer(ws).async_connect(server, use_awaitable);
    const std::string host = "127.0.0.1:" + std::to_string(port);
    co_await ws.async_handshake(host, "/ws", use_awaitable);
    const std::string auth = auth_message(token);
    co_await ws.async_write(asio::buffer(auth), use_awaitable);
    const auto answer = co_await read_json(ws);
    if (answer.value("type", std::string()) != "auth_ok") co_return false;
    co_await ws.async_write(asio::buffer(subscribe), use_awaitable);
    co_return co_await until_subscribed(ws);
}

WsResult run_ws_clients(std::uint16_t port, const std::string& token, int clients, std::chrono::seconds duration) {
    asio::io_context io;
    WsResult result;
    result.requested = clients;
    std::vector<std::shared_ptr<Stream>> streams;
    for (int i = 0; i < clients; ++i) {
        streams.push_back(std::make_shared<Stream>(io));
        asio::co_spawn(io, client(streams.back(), port, token, result), asio::detached);
    }
    asio::steady_timer deadline(io, duration);
    deadline.async_wait([&](beast::error_code) {
        for (auto& ws : streams) beast::get_lowest_layer(*ws).close();
    });
    io.run();
    return result;
}

}  // namespace bench
