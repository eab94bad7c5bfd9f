#include "soak_viewers.hpp"

#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/use_awaitable.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <future>
#include <nlohmann/json.hpp>

#include "ws_subscribe.hpp"

namespace bench {

namespace asio = boost::asio;
namespace beast = boost::beast;
using asio::awaitable;
using Clock = std::chrono::steady_clock;

namespace {

// As web/src/ws-stream.js subscribes: every topic, above the sensor's ~26 Hz.
std::string page_subscription() {
    return nlohmann::json{{"type", "subscribe"},
                          {"topics", {"ir", "joints", "link", "job", "object", "lease"}},
                          {"max_rate_hz", 50}}
        .dump();
}

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

}  // namespace

struct ViewerPool::Impl {
    asio::io_context io;
    std::uint16_t port;
    std::string token;
    std::vector<std::shared_ptr<WsStream>> streams;
    std::vector<ViewerStats> stats;
    std::vector<Clock::time_point> last_message;
    std::atomic<int> subscribed{0};
    bool stopping = false;  // only touched on the io thread
    std::future<void> ran;

    // The message is not parsed: counting is all a viewer needs, and 200 parsers would take
    // the CPU the server is measured on.
    awaitable<void> read_until_closed(std::size_t i) {
        beast::flat_buffer buffer;
        for (;;) {
            co_await streams[i]->async_read(buffer, asio::use_awaitable);
            buffer.clear();
            const auto now = Clock::now();
            stats[i].max_gap_s = std::max(stats[i].max_gap_s, seconds_between(last_message[i], now));
            last_message[i] = now;
            ++stats[i].messages;
        }
    }

    awaitable<void> viewer(std::size_t i) {
        try {
            // Named first: GCC 12 mis-handles temporaries in a co_await's full expression.
            std::string subscription = page_subscription();
            const bool ok = co_await connect_and_subscribe(*streams[i], port, token, std::move(subscription));
            if (!ok) {
                stats[i].error = "token refused";
                co_return;
            }
            stats[i].subscribed = true;
            last_message[i] = Clock::now();
            ++subscribed;
            co_await read_until_closed(i);
        } catch (const std::exception& e) {
            if (!stopping) {
                stats[i].lost = stats[i].subscribed;
                stats[i].error = e.what();
            }
        }
    }

    void close_all() {
        const auto now = Clock::now();
        for (std::size_t i = 0; i < streams.size(); ++i) {
            if (stats[i].subscribed && !stats[i].lost)
                stats[i].max_gap_s = std::max(stats[i].max_gap_s, seconds_between(last_message[i], now));
        }
        stopping = true;
        for (auto& ws : streams) beast::get_lowest_layer(*ws).close();
    }
};

ViewerPool::ViewerPool(std::uint16_t port, std::string token, int viewers) : impl_(std::make_unique<Impl>()) {
    impl_->port = port;
    impl_->token = std::move(token);
    const auto n = static_cast<std::size_t>(viewers);
    impl_->stats.resize(n);
    impl_->last_message.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        impl_->streams.push_back(std::make_shared<WsStream>(impl_->io));
        asio::co_spawn(impl_->io, impl_->viewer(i), asio::detached);
    }
    std::promise<void> ran;
    impl_->ran = ran.get_future();
    thread_ = std::thread([this, done = std::move(ran)]() mutable {
        impl_->io.run();
        done.set_value();
    });
}

ViewerPool::~ViewerPool() { stop(); }

bool ViewerPool::wait_subscribed(std::chrono::seconds deadline) const {
    const auto until = Clock::now() + deadline;
    while (impl_->subscribed.load() < static_cast<int>(impl_->streams.size())) {
        if (Clock::now() >= until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return true;
}

std::vector<ViewerStats> ViewerPool::stop() {
    if (!thread_.joinable()) return {};
    asio::post(impl_->io, [this] { impl_->close_all(); });
    // Closed sockets end every read at once; the bound is for a viewer stuck elsewhere.
    if (impl_->ran.wait_for(std::chrono::seconds(5)) != std::future_status::ready) impl_->io.stop();
    thread_.join();
    return std::move(impl_->stats);
}

}  // namespace bench
