#include "test_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <stdexcept>

#include "reply_from_beast.hpp"

namespace armd::api::test {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

// Runs `io` until `done` or the deadline. On deadline the socket is closed so the pending
// operation completes (with an error) before its buffers go away.
bool run_until(net::io_context& io, const bool& done, std::chrono::milliseconds timeout,
               tcp::socket& socket) {
    io.restart();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) break;
        io.run_one_for(deadline - now);
    }
    if (!done) {
        boost::system::error_code ignored;
        socket.close(ignored);
        io.restart();
        io.run();
    }
    return done;
}

tcp::endpoint loopback(std::uint16_t port) { return {net::ip::make_address("127.0.0.1"), port}; }

}  // namespace

std::string HttpReply::header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? std::string{} : it->second;
}

nlohmann::json HttpReply::json() const { return nlohmann::json::parse(body, nullptr, false); }

std::string HttpReply::error_code() const {
    const auto parsed = json();
    if (!parsed.is_object() || !parsed.contains("error")) return {};
    return parsed["error"].value("code", "");
}

struct RawConnection::Impl {
    net::io_context io;
    tcp::socket socket{io};
    beast::flat_buffer buffer;
};

RawConnection::RawConnection(std::uint16_t port, const std::string& bind_address)
    : impl_(std::make_unique<Impl>()) {
    impl_->socket.open(tcp::v4());
    impl_->socket.bind({net::ip::make_address(bind_address), 0});
    impl_->socket.connect(loopback(port));
}

RawConnection::~RawConnection() = default;

void RawConnection::send(const std::string& bytes) {
    boost::system::error_code ec;
    net::write(impl_->socket, net::buffer(bytes), ec);
}

HttpReply RawConnection::read_reply(std::chrono::milliseconds timeout, bool to_head) {
    http::response_parser<http::string_body> parser;
    parser.body_limit(16 * 1024 * 1024);
    parser.skip(to_head);
    bool done = false;
    boost::system::error_code result;
    http::async_read(impl_->socket, impl_->buffer, parser,
                     [&](boost::system::error_code ec, std::size_t) {
                         result = ec;
                         done = true;
                     });
    if (!run_until(impl_->io, done, timeout, impl_->socket) || result) return {};
    auto res = parser.release();
    return from_beast(res);
}

bool RawConnection::closed_within(std::chrono::milliseconds timeout) {
    bool done = false;
    bool closed = false;
    char scratch[4096];
    std::function<void()> read_more = [&] {
        impl_->socket.async_read_some(net::buffer(scratch),
                                      [&](boost::system::error_code ec, std::size_t) {
                                          if (ec) {
                                              closed = true;
                                              done = true;
                                          } else {
                                              read_more();
                                          }
                                      });
    };
    read_more();
    run_until(impl_->io, done, timeout, impl_->socket);
    return closed;
}

HttpReply http_request(std::uint16_t port, const std::string& method, const std::string& target,
                       const Headers& headers, const std::string& body,
                       const std::string& bind_address) {
    net::io_context io;
    tcp::socket socket(io);
    socket.open(tcp::v4());
    socket.bind({net::ip::make_address(bind_address), 0});
    socket.connect(loopback(port));
    http::request<http::string_body> req{http::string_to_verb(method), target, 11};
    req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    req.set(http::field::connection, "close");
    for (const auto& [name, value] : headers) req.set(name, value);
    req.body() = body;
    if (!body.empty()) req.set(http::field::content_type, "application/json");
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(16 * 1024 * 1024);
    if (method == "HEAD") parser.skip(true);
    bool done = false;
    boost::system::error_code result;
    http::async_read(socket, buffer, parser, [&](boost::system::error_code ec, std::size_t) {
        result = ec;
        done = true;
    });
    if (!run_until(io, done, 10s, socket) || result) return {};
    auto res = parser.release();
    return from_beast(res);
}

struct WsClient::Impl {
    net::io_context io;
    websocket::stream<tcp::socket> ws{io};
    beast::flat_buffer buffer;
    bool closed = false;
};

WsClient::WsClient() : impl_(std::make_unique<Impl>()) {}
WsClient::~WsClient() = default;

int WsClient::connect(std::uint16_t port, const std::optional<std::string>& origin,
                      const std::optional<std::string>& host) {
    impl_->ws.next_layer().connect(loopback(port));
    impl_->ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
        if (origin) req.set(http::field::origin, *origin);
    }));
    websocket::response_type response;
    boost::system::error_code ec;
    impl_->ws.handshake(response, host.value_or("127.0.0.1:" + std::to_string(port)), "/ws", ec);
    return static_cast<int>(response.result_int());
}

void WsClient::send(const nlohmann::json& message) { send_text(message.dump()); }

void WsClient::send_text(const std::string& text) {
    boost::system::error_code ec;
    impl_->ws.text(true);
    impl_->ws.write(net::buffer(text), ec);
}

std::optional<nlohmann::json> WsClient::read(std::chrono::milliseconds timeout) {
    if (impl_->closed) return std::nullopt;
    bool done = false;
    boost::system::error_code result;
    impl_->buffer.clear();
    impl_->ws.async_read(impl_->buffer, [&](boost::system::error_code ec, std::size_t) {
        result = ec;
        done = true;
    });
    if (!run_until(impl_->io, done, timeout, impl_->ws.next_layer()) || result) {
        impl_->closed = true;
        return std::nullopt;
    }
    return nlohmann::json::parse(beast::buffers_to_string(impl_->buffer.data()), nullptr, false);
}

std::optional<nlohmann::json> WsClient::read_type(const std::string& type,
                                                  std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        auto message = read(std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now()));
        if (!message) return std::nullopt;
        if (message->value("type", "") == type || message->value("topic", "") == type) {
            return message;
        }
    }
    return std::nullopt;
}

bool WsClient::closed() const { return impl_->closed; }

int WsClient::close_code() const { return static_cast<int>(impl_->ws.reason().code); }

nlohmann::json WsClient::authenticate(std::uint16_t port, const std::string& token) {
    if (connect(port) != 101) throw std::runtime_error("WebSocket handshake failed");
    send({{"type", "auth"}, {"token", token}});
    auto reply = read();
    if (!reply || reply->value("type", "") != "auth_ok") {
        throw std::runtime_error("WebSocket auth failed");
    }
    return *reply;
}

}  // namespace armd::api::test
