#include "app/http_client.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>

namespace armd::app {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using asio::ip::tcp;

using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

// Runs one asynchronous operation to its end: the stream's expiry is the deadline, which the
// synchronous calls would not honour.
template <class Start>
beast::error_code run_one(asio::io_context& io, Start&& start) {
    beast::error_code result = asio::error::would_block;
    start([&](beast::error_code ec, auto&&...) { result = ec; });
    io.restart();
    io.run();
    return result;
}

Result<Response> exchange(const std::string& host, const std::string& port, Request& request,
                          std::chrono::seconds timeout) {
    asio::io_context io;
    tcp::resolver resolver(io);
    beast::error_code ec;
    const auto endpoints = resolver.resolve(host, port, ec);
    const std::string where = host + ":" + port;
    if (ec) return make_error("unreachable", where + ": " + ec.message());
    beast::tcp_stream stream(io);
    stream.expires_after(timeout);
    ec = run_one(io, [&](auto handler) { stream.async_connect(endpoints, handler); });
    if (!ec) ec = run_one(io, [&](auto handler) { http::async_write(stream, request, handler); });
    beast::flat_buffer buffer;
    Response response;
    if (!ec) ec = run_one(io, [&](auto handler) { http::async_read(stream, buffer, response, handler); });
    if (ec) return make_error("unreachable", "armd at " + where + " did not answer: " + ec.message());
    return response;
}

Error refusal(const Response& response) {
    const std::string status = std::to_string(response.result_int());
    const auto body = nlohmann::json::parse(response.body(), nullptr, false);
    if (!body.is_object() || !body.contains("error") || !body["error"].is_object())
        return make_error("http_" + status, "HTTP " + status + " without an error body");
    const nlohmann::json& error = body["error"];
    Error out{error.value("code", "http_" + status), error.value("message", ""), error.value("field", "")};
    for (const auto& [member, value] : error.items()) {
        if (member == "code" || member == "message" || member == "field") continue;
        out.context.emplace_back(member, value.is_string() ? value.get<std::string>() : value.dump());
    }
    return out;
}

}  // namespace

Result<ApiClient> ApiClient::open(std::string_view url, std::string token) {
    constexpr std::string_view kScheme = "http://";
    if (!url.starts_with(kScheme))
        return make_error("usage", "--url: '" + std::string(url) + "' is not an http:// address (plain HTTP only)");
    std::string_view authority = url.substr(kScheme.size());
    authority = authority.substr(0, authority.find('/'));
    const auto colon = authority.rfind(':');
    const bool has_port = colon != std::string_view::npos && authority.find(']', colon) == std::string_view::npos;
    std::string host(has_port ? authority.substr(0, colon) : authority);
    if (host.size() > 2 && host.front() == '[') host = host.substr(1, host.size() - 2);
    if (host.empty()) return make_error("usage", "--url: '" + std::string(url) + "' names no host");
    const std::string port(has_port ? authority.substr(colon + 1) : "80");
    return ApiClient(std::string(authority), std::move(host), port, std::move(token));
}

ApiClient::ApiClient(std::string authority, std::string host, std::string port, std::string token)
    : authority_(std::move(authority)), host_(std::move(host)), port_(std::move(port)), token_(std::move(token)) {}

Result<nlohmann::json> ApiClient::request(std::string_view method, const std::string& target,
                                          const nlohmann::json& body) {
    Request request(http::string_to_verb(method), target, 11);
    request.set(http::field::host, authority_);
    request.set(http::field::accept, "application/json");
    request.set(http::field::connection, "close");
    request.set("X-Api-Key", token_);
    if (!lease_id_.empty()) request.set("X-Lease-Id", lease_id_);
    if (!body.is_null()) {
        request.set(http::field::content_type, "application/json");
        request.body() = body.dump();
    }
    request.prepare_payload();
    auto response = exchange(host_, port_, request, timeout_);
    if (!response) return response.error();
    if (response->result_int() / 100 != 2) return refusal(*response);
    if (response->body().empty()) return nlohmann::json();
    auto json = nlohmann::json::parse(response->body(), nullptr, false);
    if (json.is_discarded()) return make_error("bad_answer", target + " answered something other than JSON");
    return json;
}

Status ApiClient::take_lease(std::string_view holder) {
    auto grant = request("POST", "/api/lease", {{"holder", holder}});
    if (!grant) return grant.error();
    lease_id_ = grant->value("lease_id", "");
    return Ok{};
}

Status ApiClient::release_lease() {
    if (lease_id_.empty()) return Ok{};
    auto released = request("DELETE", "/api/lease");
    lease_id_.clear();
    if (!released) return released.error();
    return Ok{};
}

std::string url_segment(std::string_view text) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (std::isalnum(byte) || c == '_' || c == '.' || c == '~' || c == '-') {
            out += c;
        } else {
            out += '%';
            out += kHex[byte >> 4];
            out += kHex[byte & 0xF];
        }
    }
    return out;
}

std::string describe(const Error& error) {
    const bool field_named = error.field.empty() || error.message.find(error.field) != std::string::npos;
    std::string facts = field_named ? "" : "field " + error.field;
    for (const auto& [member, value] : error.context) {
        facts += (facts.empty() ? "" : ", ") + member + " " + value;
    }
    return facts.empty() ? error.message : error.message + " (" + facts + ")";
}

}  // namespace armd::app
