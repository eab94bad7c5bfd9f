#include "api/http_session.hpp"

#include <boost/asio/as_tuple.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/core/detect_ssl.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <vector>

#include "api/host_policy.hpp"
#include "api/origin_policy.hpp"
#include "api/request_pipeline.hpp"
#include "api/server_state.hpp"
#include "api/websocket_session.hpp"
#include "common/log.hpp"

namespace armd::api {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
constexpr auto use_tuple = net::as_tuple(net::use_awaitable);
using BeastRequest = http::request<http::string_body>;
using BeastResponse = http::response<http::string_body>;
using PlainStream = beast::tcp_stream;
using TlsStream = beast::ssl_stream<beast::tcp_stream>;

constexpr std::size_t kReadChunk = 4096;
// After an error answer the client may still be sending a body we refused; reading (and
// discarding) a bounded amount before closing keeps the kernel from resetting the connection
// before the client has read our answer.
constexpr std::size_t kDrainLimit = 1024 * 1024;
constexpr std::chrono::seconds kDrainTimeout{1};

// Upper bounds in seconds: most answers take well under a millisecond, a history page a second.
const std::vector<double> kRequestSeconds{0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                          0.1,    0.25,  0.5,    1,     2.5,  5,     10};

// A client may send any token as its method; as a label that would let it add series at will.
std::string method_label(const std::string& method) {
    constexpr std::array kKnown{"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"};
    return std::ranges::find(kKnown, method) == kKnown.end() ? "other" : method;
}

bool is_http_parse_error(const boost::system::error_code& ec) {
    return ec.category() == http::make_error_code(http::error::bad_method).category() &&
           ec != http::error::end_of_stream && ec != http::error::partial_message;
}

Request to_request(BeastRequest&& req, const std::string& client_address, bool secure) {
    Request out;
    out.method = std::string(req.method_string());
    out.target = std::string(req.target());
    for (const auto& field : req) {
        std::string name(field.name_string());
        std::ranges::transform(name, name.begin(), [](unsigned char c) { return std::tolower(c); });
        out.headers.emplace_back(std::move(name), std::string(field.value()));
    }
    out.body = std::move(req.body());
    out.client_address = client_address;
    out.secure = secure;
    return out;
}

template <class Body>
void set_head(http::response<Body>& out, const Response& res, bool keep_alive) {
    out.set(http::field::server, "armd");
    if (!res.content_type.empty()) out.set(http::field::content_type, res.content_type);
    for (const auto& [name, value] : res.headers) out.insert(name, value);
    out.keep_alive(keep_alive);
}

BeastResponse to_beast(Response&& res, unsigned version, bool keep_alive, bool head) {
    BeastResponse out{static_cast<http::status>(res.status), version};
    set_head(out, res, keep_alive);
    out.body() = std::move(res.body);
    out.prepare_payload();
    // HEAD keeps the Content-Length of the GET answer but sends no body.
    if (head) out.body().clear();
    return out;
}

// One class for both transports. On a port that speaks TLS every connection starts as a plain
// session that only looks at the first bytes: a TLS hello hands the connection (and the bytes
// read) to a TLS session, anything else is served as plain HTTP, which the pipeline answers
// with a redirect or a refusal. The deadline armed at accept runs on through the hand-over, so
// detection, handshake and first header together get header_timeout.
template <class Stream>
class HttpSession : public Session, public std::enable_shared_from_this<HttpSession<Stream>> {
    static constexpr bool kSecure = std::is_same_v<Stream, TlsStream>;

public:
    HttpSession(std::shared_ptr<ServerState> state, Stream stream, std::string peer,
                beast::flat_buffer buffer = {})
        : state_(std::move(state)),
          stream_(std::move(stream)),
          buffer_(std::move(buffer)),
          client_address_(std::move(peer)) {}

    ~HttpSession() override { state_->remove_session(id_); }

    void begin() {
        id_ = state_->add_session(this->shared_from_this(), client_address_);
        net::co_spawn(stream_.get_executor(), serve(this->shared_from_this()), net::detached);
    }

    // Idle or mid-read: drop now. Handling: finish the response, then close.
    void shutdown() override {
        stop_requested_ = true;
        if (!handling_) tcp().cancel();
    }

    // A connection proves itself by the token on a request, and the lease holder's by the lease
    // id its latest request carried, as long as that id still holds the lease.
    Standing standing() override {
        if (!lease_id_.empty() &&
            state_->lease.check(lease_id_, ControlLease::Clock::now()) == ControlLease::Verdict::granted) {
            return Standing::kept;
        }
        if (handling_) return authenticated_ ? Standing::kept : Standing::anonymous_busy;
        return authenticated_ ? Standing::idle : Standing::anonymous;
    }

    void displace() override {
        stop_requested_ = true;
        tcp().close();
    }

private:
    beast::tcp_stream& tcp() { return beast::get_lowest_layer(stream_); }

    static net::awaitable<void> serve(std::shared_ptr<HttpSession> self) {
        if (!co_await self->open_transport()) co_return;
        for (bool first = true;; first = false) {
            const bool arrived = co_await self->wait_for_request(first);
            if (!arrived) co_return;
            http::request_parser<http::string_body> parser;
            const bool complete = co_await self->read_request(parser, first);
            if (!complete) co_return;
            BeastRequest req = parser.release();
            if (beast::websocket::is_upgrade(req)) {
                co_await self->upgrade(std::move(req));
                co_return;
            }
            const bool keep_alive = co_await self->respond(std::move(req));
            if (!keep_alive) {
                co_await self->drain_and_close();
                co_return;
            }
        }
    }

    // Plain: on a TLS port, whether the client speaks TLS (then the connection moves to a TLS
    // session and this one ends). TLS: the handshake, over the bytes detection read. False: the
    // connection is done with.
    net::awaitable<bool> open_transport() {
        if constexpr (kSecure) {
            auto [ec, used] = co_await stream_.async_handshake(net::ssl::stream_base::server,
                                                               buffer_.data(), use_tuple);
            if (ec) {
                state_->count_close(ec == beast::error::timeout ? CloseReason::header_timeout
                                                                : CloseReason::tls_failed);
                co_return false;
            }
            buffer_.consume(used);
            co_return true;
        } else {
            if (!state_->tls) co_return true;
            auto [ec, is_tls] = co_await beast::async_detect_ssl(stream_, buffer_, use_tuple);
            if (ec == beast::error::timeout) state_->count_close(CloseReason::header_timeout);
            if (ec || stop_requested_) co_return false;
            if (!is_tls) co_return true;
            // The TLS session takes the slot over, as the WebSocket does on an upgrade.
            state_->remove_session(id_);
            std::make_shared<HttpSession<TlsStream>>(
                state_, TlsStream(std::move(stream_), *state_->tls), std::move(client_address_),
                std::move(buffer_))
                ->begin();
            co_return false;
        }
    }

    // A new connection has header_timeout from its accept (start_http_session arms it) for its
    // whole first header; between later requests the idle timeout applies until a byte arrives.
    net::awaitable<bool> wait_for_request(bool first) {
        const auto& limits = state_->config.limits;
        if (buffer_.size() > 0) co_return !stop_requested_;
        if (!first) tcp().expires_after(limits.idle_timeout);
        auto [ec, n] = co_await stream_.async_read_some(buffer_.prepare(kReadChunk), use_tuple);
        if (ec == beast::error::timeout) state_->count_close(first ? CloseReason::header_timeout : CloseReason::idle_timeout);
        if (ec) co_return false;
        buffer_.commit(n);
        co_return !stop_requested_;
    }

    net::awaitable<bool> read_request(http::request_parser<http::string_body>& parser, bool first) {
        const auto& limits = state_->config.limits;
        parser.header_limit(static_cast<std::uint32_t>(limits.max_header_bytes));
        parser.body_limit(limits.max_body_bytes);
        if (!first) tcp().expires_after(limits.header_timeout);
        auto [ec, n] = co_await http::async_read_header(stream_, buffer_, parser, use_tuple);
        if (ec == beast::error::timeout) state_->count_close(CloseReason::header_timeout);
        if (!ec && !parser.is_done()) {
            tcp().expires_after(limits.body_timeout);
            auto [body_ec, m] = co_await http::async_read(stream_, buffer_, parser, use_tuple);
            if (body_ec == beast::error::timeout) state_->count_close(CloseReason::body_timeout);
            ec = body_ec;
        }
        if (!ec) co_return true;
        std::optional<Response> answer = read_error_answer(ec);
        if (answer) co_await answer_and_close(*answer);
        co_return false;
    }

    // Network failures and timeouts get no answer: there is nobody left to read it.
    static std::optional<Response> read_error_answer(const boost::system::error_code& ec) {
        if (ec == http::error::header_limit) {
            return error_response(431, "headers_too_large", "the request headers are too large");
        }
        if (ec == http::error::body_limit) {
            return error_response(413, "payload_too_large", "the request body is too large");
        }
        if (is_http_parse_error(ec)) return error_response(400, "bad_request", "malformed request");
        return std::nullopt;
    }

    // Returns whether to keep the connection open for the next request.
    net::awaitable<bool> respond(BeastRequest&& req) {
        handling_ = true;
        const unsigned version = req.version();
        const bool head = req.method() == http::verb::head;
        const bool client_keep_alive = req.keep_alive();
        RequestContext ctx(to_request(std::move(req), client_address_, kSecure));
        // GCC 12 mis-destroys temporaries in full-expressions containing co_await, so every
        // co_await here stands alone in a declaration.
        const auto started = std::chrono::steady_clock::now();
        Handled handled = co_await handle_request(*state_, ctx);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - started;
        authenticated_ = authenticated_ || ctx.authenticated();
        if (ctx.lease_id()) lease_id_ = *ctx.lease_id();
        count(ctx.method(), handled, took.count());
        const bool keep_alive = client_keep_alive && !stop_requested_ && !state_->stopping;
        if (handled.response.chunks) {
            const bool streamed = co_await write_chunked(handled.response, version, keep_alive, head);
            co_return streamed && keep_alive;
        }
        BeastResponse response = to_beast(std::move(handled.response), version, keep_alive, head);
        const bool written = co_await write(response);
        co_return written && keep_alive;
    }

    // A streamed body's time is its head's: the chunks are written after, at the client's pace.
    void count(const std::string& method, const Handled& handled, double seconds) {
        const std::string verb = method_label(method);
        state_->metrics
            .counter("armd_http_requests_total", "HTTP requests by route and status",
                     {{"method", verb},
                      {"route", handled.route},
                      {"status", std::to_string(handled.response.status)}})
            .inc();
        state_->metrics
            .histogram("armd_http_request_duration_seconds", "Time from a request read to its answer ready, by route",
                       kRequestSeconds, {{"method", verb}, {"route", handled.route}})
            .observe(seconds);
        log::debug("http.request", {{"client", client_address_}, {"method", method},
                                    {"route", handled.route},
                                    {"status", handled.response.status}});
    }

    net::awaitable<bool> write(BeastResponse& response) {
        tcp().expires_after(state_->config.limits.write_timeout);
        auto [ec, n] = co_await http::async_write(stream_, response, use_tuple);
        handling_ = false;
        co_return !ec;
    }

    // The head, then each piece of the body as one chunk. Every write completes through the
    // executor, so other sessions run between the pieces of a long body. A shutdown cuts it short.
    net::awaitable<bool> write_chunked(Response& res, unsigned version, bool keep_alive, bool head) {
        http::response<http::empty_body> out{static_cast<http::status>(res.status), version};
        set_head(out, res, keep_alive);
        out.chunked(true);
        http::response_serializer<http::empty_body> serializer{out};
        tcp().expires_after(state_->config.limits.write_timeout);
        auto [ec, n] = co_await http::async_write_header(stream_, serializer, use_tuple);
        bool sent = !ec && head;
        while (!ec && !head && !stop_requested_) {
            const Result<std::string> piece = co_await res.chunks();
            if (!piece) {
                log::warn("http.stream_failed", {{"code", piece.error().code}, {"message", piece.error().message}});
                break;
            }
            sent = piece->empty();
            tcp().expires_after(state_->config.limits.write_timeout);
            if (sent) {
                const auto last = http::make_chunk_last();
                auto [last_ec, m] = co_await net::async_write(stream_, last, use_tuple);
                sent = !last_ec;
                break;
            }
            const auto chunk = http::make_chunk(net::buffer(*piece));
            auto [chunk_ec, m] = co_await net::async_write(stream_, chunk, use_tuple);
            ec = chunk_ec;
        }
        handling_ = false;
        co_return sent;
    }

    net::awaitable<void> answer_and_close(Response& response) {
        handling_ = true;
        BeastResponse out = to_beast(std::move(response), 11, false, false);
        const bool written = co_await write(out);
        if (written) co_await drain_and_close();
    }

    // TLS: our close_notify and the peer's, the record layer's own way of saying "all read".
    // Plain: the write side shut and the read side drained. Either within the drain timeout.
    net::awaitable<void> drain_and_close() {
        tcp().expires_after(kDrainTimeout);
        if constexpr (kSecure) {
            co_await stream_.async_shutdown(use_tuple);  // a peer that never answers: the timeout
        } else {
            boost::system::error_code ec;
            tcp().socket().shutdown(net::ip::tcp::socket::shutdown_send, ec);
            std::size_t drained = 0;
            char scratch[kReadChunk];
            while (drained < kDrainLimit) {
                auto [read_ec, n] = co_await stream_.async_read_some(net::buffer(scratch), use_tuple);
                if (read_ec) break;
                drained += n;
            }
        }
        tcp().close();
    }

    net::awaitable<void> upgrade(BeastRequest&& req) {
        const std::string_view target = req.target();
        if (target.substr(0, target.find('?')) != "/ws") {
            Response missing = error_response(404, "not_found", "WebSocket is at /ws");
            co_await answer_and_close(missing);
            co_return;
        }
        if (const auto host = req.find(http::field::host);
            host != req.end() && !host_allowed(host->value(), state_->config.allowed_hosts)) {
            Response refused = error_response(421, "unknown_host", "WebSocket to an unknown Host refused");
            co_await answer_and_close(refused);
            co_return;
        }
        const auto origin = req.find(http::field::origin);
        const std::optional<std::string_view> origin_value =
            origin == req.end() ? std::nullopt : std::optional<std::string_view>(origin->value());
        if (state_->tls && !kSecure) {
            Response refused = error_response(400, "https_required", "this server speaks wss: only");
            co_await answer_and_close(refused);
            co_return;
        }
        if (!origin_allowed(origin_value, req[http::field::host], kSecure, state_->config.allowed_origins)) {
            Response refused =
                error_response(403, "forbidden_origin", "WebSocket from this Origin refused");
            co_await answer_and_close(refused);
            co_return;
        }
        // The WebSocket session takes the slot over: this one leaves the table before its
        // stream moves, so nobody shuts down or displaces a moved-from stream.
        state_->remove_session(id_);
        start_websocket_session(state_, std::move(stream_), std::move(req), client_address_);
    }

    std::shared_ptr<ServerState> state_;
    Stream stream_;
    beast::flat_buffer buffer_;
    std::string client_address_;
    std::string lease_id_;  // the latest valid X-Lease-Id a request here carried
    std::uint64_t id_ = 0;
    bool handling_ = false;
    bool authenticated_ = false;
    bool stop_requested_ = false;
};

}  // namespace

void start_http_session(const std::shared_ptr<ServerState>& state, net::ip::tcp::socket socket,
                        std::string peer) {
    PlainStream stream(std::move(socket));
    stream.expires_after(state->config.limits.header_timeout);
    std::make_shared<HttpSession<PlainStream>>(state, std::move(stream), std::move(peer))->begin();
}

}  // namespace armd::api
