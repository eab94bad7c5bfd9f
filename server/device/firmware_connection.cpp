// Keeping the link up: open, handshake, stay ready until the link is lost or the board resets,
// back off, reopen. Commands never survive a session: nothing is replayed.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>

#include "device/firmware_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

FirmwareCore::FirmwareCore(asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
                           sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher)
    : BoardCore(executor, std::move(options), std::move(arm), std::move(sensor), std::move(publisher)),
      backoff_timer_(executor),
      reply_timer_(executor) {
    state_.board = BoardKind::botboarduino;
    state_.baud = kFirmwareBaud;
}

void FirmwareCore::start() {
    if (running_) return;
    running_ = true;
    const auto generation = ++generation_;
    asio::co_spawn(executor_, [self = self(), generation] { return self->run(generation); }, asio::detached);
    asio::co_spawn(executor_, [self = self(), generation] { return self->monitor(generation); },
                   asio::detached);
}

void FirmwareCore::stop() {
    if (!running_) return;
    running_ = false;
    backoff_timer_.cancel();
    if (session_) link_lost("stopped");
    else set_link(LinkState::disconnected, "stopped");
}

asio::awaitable<void> FirmwareCore::sleep_for(std::chrono::milliseconds delay) {
    backoff_timer_.expires_after(delay);
    boost::system::error_code ec;
    co_await backoff_timer_.async_wait(asio::redirect_error(asio::use_awaitable, ec));
}

asio::awaitable<void> FirmwareCore::run(std::uint64_t generation) {
    auto backoff = options_.reconnect_initial;
    while (current(generation)) {
        set_link(LinkState::connecting, "opening " + url_.transport);
        auto stream = co_await open_transport(url_.transport, kFirmwareBaud);
        if (!current(generation)) break;
        if (stream.ok()) {
            const bool reached_ready = co_await run_session(std::move(stream.value()));
            if (reached_ready) backoff = options_.reconnect_initial;
            if (state_.link == LinkState::fault && current(generation)) running_ = false;
        } else {
            set_link(LinkState::disconnected, stream.error().message);
        }
        if (!current(generation)) break;
        co_await sleep_for(backoff);
        backoff = std::min(backoff * 2, options_.reconnect_max);
    }
}

asio::awaitable<bool> FirmwareCore::run_session(std::unique_ptr<ByteStream> stream) {
    open_session(std::move(stream));
    const auto session = session_;
    auto result = co_await handshake(true);
    bool reached_ready = false;
    while (result.ok() && session_ == session) {
        set_link(LinkState::ready, "connected to " + session->stream->name());
        reached_ready = true;
        session->interrupt = std::make_shared<Pending<Interrupt>>(executor_);
        const auto interrupt = session->interrupt;
        const auto why = co_await interrupt->wait(Clock::time_point::max());
        session->interrupt.reset();
        if (!why || *why == Interrupt::lost || session_ != session) break;
        set_link(LinkState::connecting, "board reset: resynchronising");
        result = co_await handshake(false);
    }
    if (!result.ok() && session_ == session) {
        const bool fatal = result.error().code == "protocol_mismatch";
        link_lost(result.error().message);
        if (fatal) set_link(LinkState::fault, result.error().message);
    }
    co_return reached_ready;
}

// The heartbeat and the silence check: a board that says nothing for silence_timeout is gone,
// whatever the OS says about the port.
asio::awaitable<void> FirmwareCore::monitor(std::uint64_t generation) {
    asio::steady_timer tick(executor_);
    const auto period = std::min<std::chrono::milliseconds>(options_.heartbeat_interval, 50ms);
    while (current(generation)) {
        tick.expires_after(period);
        boost::system::error_code ec;
        co_await tick.async_wait(asio::redirect_error(asio::use_awaitable, ec));
        if (!current(generation)) break;
        if (!session_ || session_->banner) continue;  // before the banner, the banner timeout rules
        const auto now = Clock::now();
        if (now - session_->last_line > options_.silence_timeout) {
            const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - session_->last_line);
            link_lost("no valid line from the board for " + std::to_string(ms.count()) + " ms");
        } else if (now - session_->last_heartbeat >= options_.heartbeat_interval) {
            session_->last_heartbeat = now;
            write("?", true);
        }
    }
}

void FirmwareCore::open_session(std::unique_ptr<ByteStream> stream) {
    session_ = std::make_shared<Session>();
    session_->stream = std::move(stream);
    session_->last_line = session_->last_heartbeat = Clock::now();
    session_->banner = std::make_shared<Pending<Result<BannerLine>>>(executor_);
    state_.banner.reset();
    set_link(LinkState::connecting, "waiting for the banner of " + session_->stream->name());
    start_read(session_);
}

void FirmwareCore::link_lost(const std::string& reason) {
    if (!session_) return;
    const auto session = std::exchange(session_, nullptr);
    session->stream->close();
    ++state_.counters.disconnects;
    const Error down = make_error(errors::link_down, "link lost: " + reason);
    fail_requests(down);
    if (session->banner) session->banner->complete(down);
    if (session->interrupt) session->interrupt->complete(Interrupt::lost);
    state_.moving = {};
    set_link(LinkState::disconnected, reason);
}

}  // namespace armd::device
