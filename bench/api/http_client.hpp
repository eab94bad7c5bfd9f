#pragma once
// A kept-alive HTTP/1.1 connection to armd for JSON requests, with the token and (once set) the
// control lease on every request. Every request has a deadline; a failed connection is opened
// again on the next request, so one timeout does not end a ten-minute run.
#include <boost/asio/io_context.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/verb.hpp>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace bench {

struct HttpReply {
    int status = 0;        // 0: no answer (connect, write or read failed or timed out)
    nlohmann::json body;   // discarded when the body is not JSON
    std::string text;      // the body as sent
    double ms = 0;         // request written to answer read

    std::string error_code() const;  // body.error.code, else ""
};

class HttpClient {
public:
    HttpClient(std::uint16_t port, std::string token, std::chrono::milliseconds timeout = std::chrono::seconds(5));

    HttpReply get(const std::string& target);
    HttpReply post(const std::string& target, const nlohmann::json& body = nlohmann::json::object());
    void set_lease(std::string lease_id) { lease_ = std::move(lease_id); }
    // An empty token sends none, as a browser loading the page does.
    void set_token(std::string token) { token_ = std::move(token); }

private:
    HttpReply send(boost::beast::http::verb verb, const std::string& target, const std::string& body);
    bool connected();
    template <class Start>
    bool run_with_deadline(Start&& start);

    boost::asio::io_context io_;
    std::optional<boost::beast::tcp_stream> stream_;
    boost::beast::flat_buffer buffer_;
    std::uint16_t port_;
    std::string token_;
    std::string lease_;
    std::chrono::milliseconds timeout_;
};

}  // namespace bench
