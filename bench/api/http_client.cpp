#include "http_client.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>

namespace bench {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;

std::string HttpReply::error_code() const {
    if (!body.is_object() || !body.contains("error") || !body["error"].is_object()) return "";
    return body["error"].value("code", std::string());
}

HttpClient::HttpClient(std::uint16_t port, std::string token, std::chrono::milliseconds timeout)
    : port_(port), token_(std::move(token)), timeout_(timeout) {}

// The stream's own expiry is the deadline: an operation past it completes with `timeout`.
template <class Start>
bool HttpClient::run_with_deadline(Start&& start) {
    beast::error_code result = asio::error::would_block;
    stream_->expires_after(timeout_);
    start([&](beast::error_code ec, auto&&...) { result = ec; });
    io_.restart();
    io_.run();
    if (result) stream_.reset();
    return !result;
}

bool HttpClient::connected() {
    if (stream_) return true;
    stream_.emplace(io_);
    buffer_.clear();
    const asio::ip::tcp::endpoint server(asio::ip::make_address("127.0.0.1"), port_);
    return run_with_deadline([&](auto handler) { stream_->async_connect(server, handler); });
}

HttpReply HttpClient::send(http::verb verb, const std::string& target, const std::string& body) {
    HttpReply reply;
    if (!connected()) return reply;
    http::request<http::string_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1:" + std::to_string(port_));
    if (!token_.empty()) req.set("X-Api-Key", token_);
    if (!lease_.empty()) req.set("X-Lease-Id", lease_);
    if (verb != http::verb::get) {
        req.set(http::field::content_type, "application/json");
        req.body() = body;
    }
    req.prepare_payload();
    http::response<http::string_body> res;
    const auto start = std::chrono::steady_clock::now();
    if (!run_with_deadline([&](auto handler) { http::async_write(*stream_, req, handler); })) return reply;
    if (!run_with_deadline([&](auto handler) { http::async_read(*stream_, buffer_, res, handler); })) return reply;
    reply.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    reply.status = static_cast<int>(res.result_int());
    reply.body = nlohmann::json::parse(res.body(), nullptr, false);
    reply.text = std::move(res.body());
    if (!res.keep_alive()) stream_.reset();
    return reply;
}

HttpReply HttpClient::get(const std::string& target) { return send(http::verb::get, target, ""); }

HttpReply HttpClient::post(const std::string& target, const nlohmann::json& body) {
    return send(http::verb::post, target, body.dump());
}

}  // namespace bench
