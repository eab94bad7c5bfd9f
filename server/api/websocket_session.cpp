#include "api/websocket_session.hpp"

#include <boost/asio/as_tuple.hpp>
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <nlohmann/json.hpp>

#include "api/api_token.hpp"
#include "api/server_state.hpp"
#include "common/log.hpp"

namespace armd::api {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
namespace websocket = beast::websocket;
using nlohmann::json;
constexpr auto use_tuple = net::as_tuple(net::use_awaitable);
using SteadyClock = std::chrono::steady_clock;

// Protocol (docs/api.md): the first message authenticates, then the client subscribes; every
// other message type goes to a handler the app registered. The reader and the writer are two
// coroutines; only the writer ever writes or closes, because Beast allows one of each in flight.
// Stream is the connection under the WebSocket: TCP (ws:) or TLS over TCP (wss:).
template <class Stream>
class WsSession : public Session, public std::enable_shared_from_this<WsSession<Stream>> {
public:
    WsSession(std::shared_ptr<ServerState> state, Stream stream, std::string client)
        : state_(std::move(state)),
          ws_(std::move(stream)),
          client_address_(std::move(client)),
          wake_(ws_.get_executor()),
          auth_timer_(ws_.get_executor()),
          close_timer_(ws_.get_executor()) {}

    ~WsSession() override {
        state_->remove_session(id_);
        state_->ws_clients.add(-1);
    }

    void begin(http::request<http::string_body> upgrade) {
        id_ = state_->add_session(this->shared_from_this(), client_address_);
        state_->ws_clients.add(1);
        std::weak_ptr<WsSession> weak = this->weak_from_this();
        outbox_ = std::make_shared<Outbox>(
            state_->config.limits.ws_event_queue, [this] { wake_.cancel(); },
            [weak] {
                if (auto self = weak.lock()) {
                    self->request_close(websocket::close_code::try_again_later,
                                        "too slow: event queue overflow");
                }
            });
        net::co_spawn(ws_.get_executor(), run(this->shared_from_this(), std::move(upgrade)),
                      net::detached);
    }

    void shutdown() override {
        request_close(websocket::close_code::going_away, "server shutting down");
    }

    // Until it presents the token a WebSocket is anyone's; a read-only session (public reads)
    // stays so. The lease can only be bound to a token session.
    Standing standing() override { return with_token_ ? Standing::kept : Standing::anonymous; }

    // No close handshake: the slot is the newcomer's now, and the reader and the writer end on
    // the closed socket.
    void displace() override { beast::get_lowest_layer(ws_).close(); }

private:
    static net::awaitable<void> run(std::shared_ptr<WsSession> self,
                                    http::request<http::string_body> upgrade) {
        const bool accepted = co_await self->accept(std::move(upgrade));
        if (!accepted) co_return;
        net::co_spawn(self->ws_.get_executor(), write_loop(self), net::detached);
        co_await self->read_loop();
        self->reader_done_ = true;
        self->wake_.cancel();
        self->auth_timer_.cancel();
        self->state_->lease.ws_closed(self->id_, SteadyClock::now());
    }

    net::awaitable<bool> accept(http::request<http::string_body> upgrade) {
        const auto& limits = state_->config.limits;
        beast::get_lowest_layer(ws_).expires_never();
        // Beast pings a peer silent for half the idle timeout and closes the socket when nothing
        // at all, the pong included, has arrived for the whole of it. The handshake timeout also
        // bounds the closing handshake.
        websocket::stream_base::timeout timeouts;
        timeouts.handshake_timeout = limits.ws_close_timeout;
        timeouts.idle_timeout = limits.ws_idle_timeout;
        timeouts.keep_alive_pings = true;
        ws_.set_option(timeouts);
        ws_.read_message_max(limits.ws_max_message_bytes);
        auto [ec] = co_await ws_.async_accept(upgrade, use_tuple);
        if (ec) co_return false;
        state_->hub.attach(outbox_);
        arm_auth_deadline();
        co_return true;
    }

    void arm_auth_deadline() {
        auth_timer_.expires_after(state_->config.limits.ws_auth_timeout);
        auth_timer_.async_wait([weak = this->weak_from_this()](boost::system::error_code ec) {
            auto self = weak.lock();
            if (ec || !self || self->authed_) return;
            self->state_->count_close(CloseReason::ws_auth_timeout);
            self->request_close(websocket::close_code::policy_error, "authenticate first");
        });
    }

    net::awaitable<void> read_loop() {
        beast::flat_buffer buffer;
        for (;;) {
            auto [ec, n] = co_await ws_.async_read(buffer, use_tuple);
            if (ec == beast::error::timeout) state_->count_close(CloseReason::ws_idle_timeout);
            if (ec) co_return;
            if (!ws_.got_text()) {
                request_close(websocket::close_code::unknown_data, "text frames only");
            } else {
                on_message(beast::buffers_to_string(buffer.data()));
            }
            buffer.consume(buffer.size());
        }
    }

    static net::awaitable<void> write_loop(std::shared_ptr<WsSession> self) {
        co_await self->drain_outbox();
        if (self->close_ && !self->reader_done_) {
            co_await self->ws_.async_close(*self->close_, use_tuple);
        }
        self->close_timer_.cancel();
        boost::system::error_code ignored;
        // Ends a reader still waiting on a client that never answered the close.
        beast::get_lowest_layer(self->ws_).socket().close(ignored);
    }

    net::awaitable<void> drain_outbox() {
        while (!close_ && !reader_done_) {
            auto next = outbox_->next(Outbox::Clock::now());
            if (auto* frame = std::get_if<Frame>(&next)) {
                ws_.text(true);
                auto [ec, n] = co_await ws_.async_write(net::buffer(**frame), use_tuple);
                if (ec) co_return;
                continue;
            }
            if (auto* due = std::get_if<Outbox::Clock::time_point>(&next)) {
                wake_.expires_at(*due);
            } else {
                wake_.expires_at(SteadyClock::time_point::max());
            }
            co_await wake_.async_wait(use_tuple);
        }
    }

    // Only the writer sends the close frame; the deadline covers a client that stopped reading.
    void request_close(websocket::close_code code, std::string reason) {
        if (close_) return;
        close_ = websocket::close_reason(code, reason);
        log::info("ws.close", {{"session", id_}, {"client", client_address_}, {"reason", reason}});
        wake_.cancel();
        close_timer_.expires_after(state_->config.limits.ws_close_timeout);
        close_timer_.async_wait([weak = this->weak_from_this()](boost::system::error_code ec) {
            auto self = weak.lock();
            if (ec || !self) return;
            boost::system::error_code ignored;
            beast::get_lowest_layer(self->ws_).socket().close(ignored);
        });
    }

    void reply(const json& message) {
        outbox_->push_direct(std::make_shared<const std::string>(message.dump()));
    }

    void reply_error(std::string_view code, std::string_view message) {
        reply({{"type", "error"}, {"code", code}, {"message", message}});
    }

    void on_message(const std::string& text) {
        state_->lease.renew_ws(id_, SteadyClock::now());
        json message = json::parse(text, nullptr, false);
        if (message.is_discarded() || !message.is_object()) {
            reply_error("invalid_json", "messages are JSON objects");
            return;
        }
        const std::string type = message.value("type", "");
        if (!authed_) {
            authenticate(message, type);
        } else if (type == "subscribe") {
            subscribe(message);
        } else if (type == "unsubscribe") {
            unsubscribe(message);
        } else {
            dispatch(message, type);
        }
    }

    void authenticate(const json& message, const std::string& type) {
        if (type != "auth") {
            request_close(websocket::close_code::policy_error, "the first message must be auth");
            return;
        }
        const auto now = SteadyClock::now();
        if (state_->throttle.blocked(client_address_, now)) {
            request_close(websocket::close_code::policy_error, "too many bad tokens");
            return;
        }
        const auto token = message.find("token");
        const bool presented = token != message.end() && token->is_string();
        if (presented && token_equals(token->get<std::string>(), state_->token)) {
            state_->throttle.record_success(client_address_);
            state_->ws_authenticated.insert(id_);
            with_token_ = true;
        } else if (presented || !state_->config.public_reads) {
            state_->throttle.record_failure(client_address_, presented ? token->get<std::string>() : "", now);
            request_close(websocket::close_code::policy_error, "invalid token");
            return;
        }
        authed_ = true;
        auth_timer_.cancel();
        reply({{"type", "auth_ok"}, {"session", id_}, {"access", with_token_ ? "token" : "read"}});
    }

    std::optional<std::vector<std::string>> topic_list(const json& message) {
        const auto topics = message.find("topics");
        if (topics == message.end() || !topics->is_array()) return std::nullopt;
        std::vector<std::string> names;
        for (const auto& topic : *topics) {
            if (!topic.is_string()) return std::nullopt;
            names.push_back(topic.get<std::string>());
        }
        return names;
    }

    void subscribe(const json& message) {
        const auto names = topic_list(message);
        const auto rate = message.find("max_rate_hz");
        const bool rate_ok = rate == message.end() || (rate->is_number() && rate->get<double>() >= 0);
        if (!names || !rate_ok) {
            reply_error("bad_request", "subscribe needs \"topics\": [names], \"max_rate_hz\" >= 0");
            return;
        }
        const double hz = rate == message.end() ? 0.0 : rate->get<double>();
        json accepted = json::array();
        json unknown = json::array();
        for (const auto& name : *names) {
            const auto kind = state_->hub.topic_kind(name);
            if (!kind) {
                unknown.push_back(name);
                continue;
            }
            outbox_->subscribe(name, *kind, hz);
            accepted.push_back(name);
        }
        reply({{"type", "subscribed"}, {"topics", accepted}, {"unknown", unknown}});
    }

    void unsubscribe(const json& message) {
        const auto names = topic_list(message);
        if (!names) {
            reply_error("bad_request", "unsubscribe needs \"topics\": [names]");
            return;
        }
        for (const auto& name : *names) outbox_->unsubscribe(name);
        reply({{"type", "unsubscribed"}, {"topics", *names}});
    }

    void dispatch(const json& message, const std::string& type) {
        const auto handler = state_->ws_handlers.find(type);
        if (handler == state_->ws_handlers.end()) {
            reply_error("unknown_type", "no handler for message type \"" + type + "\"");
            return;
        }
        if (!with_token_) {
            reply_error("unauthorized", "this session authenticated without a token");
            return;
        }
        WsContext context{id_, [weak = this->weak_from_this()](const json& answer) {
                              if (auto self = weak.lock()) self->reply(answer);
                          }};
        handler->second(context, message);
    }

    std::shared_ptr<ServerState> state_;
    websocket::stream<Stream> ws_;
    std::string client_address_;
    std::shared_ptr<Outbox> outbox_;
    net::steady_timer wake_;
    net::steady_timer auth_timer_;
    net::steady_timer close_timer_;
    std::optional<websocket::close_reason> close_;
    std::uint64_t id_ = 0;
    bool authed_ = false;
    bool with_token_ = false;
    bool reader_done_ = false;
};

}  // namespace

void start_websocket_session(const std::shared_ptr<ServerState>& state, beast::tcp_stream stream,
                             UpgradeRequest upgrade, std::string client_address) {
    std::make_shared<WsSession<beast::tcp_stream>>(state, std::move(stream), std::move(client_address))
        ->begin(std::move(upgrade));
}

void start_websocket_session(const std::shared_ptr<ServerState>& state,
                             beast::ssl_stream<beast::tcp_stream> stream, UpgradeRequest upgrade,
                             std::string client_address) {
    std::make_shared<WsSession<beast::ssl_stream<beast::tcp_stream>>>(
        state, std::move(stream), std::move(client_address))
        ->begin(std::move(upgrade));
}

}  // namespace armd::api
