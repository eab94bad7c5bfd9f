#include "client.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace armd::app::test {

namespace {

// The first port the kernel hands out for outgoing connections.
int ephemeral_low() {
    std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
    int low = 0;
    return range >> low && low > 2048 ? low : 32768;
}

bool bindable(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(port);
    const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    ::close(fd);
    return free;
}

// With ARMD_CONTRACT_LOG set (ctest sets it), every exchange goes to that file as one JSON line,
// for the contract test that validates them all against the served OpenAPI document. Lines are
// appended whole, so the serial test processes of a run add to one file.
void record(const nlohmann::json& exchange) {
    const char* path = std::getenv("ARMD_CONTRACT_LOG");
    if (!path || !*path) return;
    std::ofstream(path, std::ios::app) << exchange.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

void record_reply(const std::string& method, const std::string& target, const Reply& reply) {
    nlohmann::json exchange = {{"method", method}, {"target", target}, {"status", reply.status},
                               {"content_type", reply.content_type}};
    if (reply.content_type.starts_with("application/json")) exchange["body"] = reply.json();
    record(exchange);
}

}  // namespace

// Below the ephemeral range: a port from bind(0) comes from that range, so between its check and
// the server's bind any outgoing connection could take it, a poll of the port itself included
// (TCP lets a connect to a closed loopback port from that same port succeed, as a simultaneous
// open). The crash test restarts armd on a fresh port 50 times and once lost that race.
std::uint16_t free_loopback_port() {
    const int low = ephemeral_low();
    std::mt19937 pick{std::random_device{}()};
    std::uniform_int_distribution<int> ports(std::max(1025, low - 12000), low - 1);
    for (int attempt = 0; attempt < 1000; ++attempt) {
        const auto port = static_cast<std::uint16_t>(ports(pick));
        if (bindable(port)) return port;
    }
    throw std::runtime_error("no free loopback port below " + std::to_string(low));
}

namespace asio = boost::asio;
namespace beast = boost::beast;
using asio::ip::tcp;

nlohmann::json Reply::json() const { return nlohmann::json::parse(body, nullptr, false); }

std::string Reply::code() const {
    const auto j = json();
    if (j.is_object() && j.contains("error") && j["error"].contains("code")) return j["error"]["code"];
    return "";
}

Reply http(std::uint16_t port, const std::string& method, const std::string& target, const Headers& headers,
           const std::string& body, const std::string& source) {
    asio::io_context io;
    beast::tcp_stream stream(io);
    stream.expires_after(60s);
    beast::error_code ec;
    stream.socket().open(tcp::v4(), ec);
    stream.socket().bind({asio::ip::make_address(source), 0}, ec);
    stream.socket().connect({asio::ip::make_address("127.0.0.1"), port}, ec);
    if (ec) return {};
    beast::http::request<beast::http::string_body> request(beast::http::string_to_verb(method), target, 11);
    request.set(beast::http::field::host, "127.0.0.1:" + std::to_string(port));
    request.set(beast::http::field::connection, "close");
    for (const auto& [name, value] : headers) request.set(name, value);
    if (!body.empty()) request.set(beast::http::field::content_type, "application/json");
    request.body() = body;
    request.prepare_payload();
    beast::http::write(stream, request, ec);
    if (ec) return {};
    beast::flat_buffer buffer;
    beast::http::response_parser<beast::http::string_body> parser;
    parser.body_limit(64 * 1024 * 1024);
    beast::http::read(stream, buffer, parser, ec);
    if (ec) return {};
    const auto& response = parser.get();
    Reply reply{static_cast<int>(response.result_int()), std::string(response[beast::http::field::content_type]),
                response.body()};
    record_reply(method, target, reply);
    return reply;
}

struct WebSocket::Impl {
    asio::io_context io;
    beast::websocket::stream<beast::tcp_stream> ws{io};
    beast::flat_buffer buffer;
};

WebSocket::WebSocket() : impl_(std::make_unique<Impl>()) {}
WebSocket::~WebSocket() {
    beast::error_code ec;
    impl_->ws.next_layer().socket().close(ec);
}

bool WebSocket::connect(std::uint16_t port, const std::string& origin) {
    beast::error_code ec;
    auto& layer = impl_->ws.next_layer();
    layer.expires_after(10s);
    layer.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
    if (ec) return false;
    impl_->ws.set_option(beast::websocket::stream_base::decorator(
        [origin](beast::websocket::request_type& r) { r.set(beast::http::field::origin, origin); }));
    impl_->ws.handshake("127.0.0.1:" + std::to_string(port), "/ws", ec);
    layer.expires_never();
    return !ec;
}

void WebSocket::send(const nlohmann::json& message) {
    record({{"ws_sent", message}});
    beast::error_code ec;
    impl_->ws.text(true);
    impl_->ws.write(asio::buffer(message.dump()), ec);
}

std::optional<nlohmann::json> WebSocket::read(std::chrono::milliseconds timeout) {
    std::optional<nlohmann::json> out;
    impl_->buffer.clear();
    impl_->ws.async_read(impl_->buffer, [&](beast::error_code ec, std::size_t) {
        if (ec) return;
        out = nlohmann::json::parse(beast::buffers_to_string(impl_->buffer.data()), nullptr, false);
        record({{"ws_received", *out}});
    });
    impl_->io.restart();
    impl_->io.run_for(timeout);
    if (!impl_->io.stopped()) {
        beast::get_lowest_layer(impl_->ws).cancel();
        impl_->io.restart();
        impl_->io.run_for(1s);
        return std::nullopt;
    }
    return out;
}

std::optional<nlohmann::json> WebSocket::read_topic(const std::string& topic, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        auto message = read(left);
        if (!message) return std::nullopt;
        if (message->value("topic", "") == topic || message->value("type", "") == topic) return message;
    }
    return std::nullopt;
}

}  // namespace armd::app::test
