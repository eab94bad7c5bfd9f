#include "jog_latency.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <memory>
#include <thread>
#include <nlohmann/json.hpp>

namespace bench {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using nlohmann::json;

namespace {

class Client {
public:
    Client(std::uint16_t port, std::string token) : socket_(io_), port_(port), token_(std::move(token)) {
        socket_.connect({asio::ip::make_address("127.0.0.1"), port_});
    }

    http::response<http::string_body> post(const std::string& target, const json& body) {
        http::request<http::string_body> req{http::verb::post, target, 11};
        req.set(http::field::host, "127.0.0.1:" + std::to_string(port_));
        req.set(http::field::content_type, "application/json");
        req.set("X-Api-Key", token_);
        if (!lease_.empty()) req.set("X-Lease-Id", lease_);
        req.body() = body.dump();
        req.prepare_payload();
        http::write(socket_, req);
        http::response<http::string_body> res;
        http::read(socket_, buffer_, res);
        return res;
    }

    void set_lease(std::string lease) { lease_ = std::move(lease); }

private:
    asio::io_context io_;
    asio::ip::tcp::socket socket_;
    beast::flat_buffer buffer_;
    std::uint16_t port_;
    std::string token_;
    std::string lease_;
};

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The lease, then the gripper to a known pulse: a continuous jog of a limp servo is refused.
bool prepare(Client& c) {
    const auto lease = c.post("/api/lease", json{{"holder", "bench"}});
    if (lease.result() != http::status::ok && lease.result() != http::status::created) return false;
    c.set_lease(json::parse(lease.body()).at("lease_id").get<std::string>());
    return c.post("/api/gripper", json{{"action", "open"}}).result() == http::status::ok;
}

// The WebSocket clients just cut off still hold connection slots until the server notices:
// the first requests may meet 503 for a moment.
std::unique_ptr<Client> prepared_client(std::uint16_t port, const std::string& token) {
    for (int attempt = 0; attempt < 30; ++attempt) {
        try {
            auto c = std::make_unique<Client>(port, token);
            if (prepare(*c)) return c;
        } catch (const std::exception&) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return nullptr;
}

}  // namespace

std::optional<JogTimes> jog_times(std::uint16_t port, const std::string& token, int count) {
    try {
        auto prepared = prepared_client(port, token);
        if (!prepared) return std::nullopt;
        Client& c = *prepared;
        JogTimes times;
        for (int i = 0; i < count; ++i) {
            const json jog{{"joint", "gripper"}, {"direction", i % 2 ? 1 : -1}};
            const auto start = std::chrono::steady_clock::now();
            const auto res = c.post("/api/jog/continuous", jog);
            const double elapsed = ms_since(start);
            if (res.result() == http::status::ok) {
                times.round_trip_ms.push_back(elapsed);
                times.serial_write_ms.push_back(json::parse(res.body()).at("serial_write_ms").get<double>());
            }
            c.post("/api/jog/stop", json::object());
        }
        return times;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

}  // namespace bench
