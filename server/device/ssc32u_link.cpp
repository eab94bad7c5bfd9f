// Finding an SSC-32U and keeping in touch with it. The board never speaks unasked, so the host
// polls: the IR input every sensor period, motion state and pulses between, and a board that
// stops answering is gone whatever the OS says of the port.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <algorithm>

#include "device/ssc32u_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

namespace {

// The Sharp GP2Y0A21 gives a new reading every 38.3 ± 9.6 ms (its datasheet): polling the input
// faster reads the same value again.
constexpr std::chrono::milliseconds kPollPeriod{40};

// How often a cycle also reads Q and the six pulses (2 + 19 bytes out, 1 + 6 back: 29 ms of the
// line at 9600 baud). At 9600 every second cycle while a group runs keeps the line near half
// used (docs/device.md has the sums), with room for the groups themselves; at 38400 and above
// every cycle costs under a fifth of it. Idle, every fifth cycle still tells a reset or a lost
// board within 200 ms.
int status_every(std::uint32_t baud, bool moving) {
    if (!moving) return 5;
    return baud >= 38400 ? 1 : 2;
}

bool looks_like_version(const std::string& reply) {
    if (reply.size() < 4) return false;
    for (const char c : reply)
        if (c < 0x20 || c > 0x7e) return false;
    return reply.find("SSC") != std::string::npos;
}

}  // namespace

Ssc32uCore::Ssc32uCore(asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
                       sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher)
    : BoardCore(executor, std::move(options), std::move(arm), std::move(sensor), std::move(publisher)),
      backoff_timer_(executor) {
    state_.board = BoardKind::ssc32u;
}

void Ssc32uCore::start() {
    if (running_) return;
    running_ = true;
    const auto generation = ++generation_;
    asio::co_spawn(executor_, [self = self(), generation] { return self->run(generation); }, asio::detached);
}

void Ssc32uCore::stop() {
    if (!running_) return;
    running_ = false;
    backoff_timer_.cancel();
    if (session_) link_lost("stopped");
    else set_link(LinkState::disconnected, "stopped");
}

asio::awaitable<void> Ssc32uCore::run(std::uint64_t generation) {
    auto backoff = options_.reconnect_initial;
    while (current(generation)) {
        set_link(LinkState::connecting, "looking for an SSC-32U on " + url_.transport);
        auto version = co_await detect();
        if (!current(generation)) break;
        if (version.ok()) {
            co_await poll(generation);
            backoff = options_.reconnect_initial;
        } else {
            set_link(LinkState::disconnected, version.error().message);
        }
        if (!current(generation)) break;
        backoff_timer_.expires_after(backoff);
        boost::system::error_code ec;
        co_await backoff_timer_.async_wait(asio::redirect_error(asio::use_awaitable, ec));
        backoff = std::min(backoff * 2, options_.reconnect_max);
    }
}

// The rate the URL names, else the board's three, the one that answered last time first.
asio::awaitable<Result<std::string>> Ssc32uCore::detect() {
    std::vector<std::uint32_t> bauds;
    if (url_.baud) bauds.push_back(*url_.baud);
    else if (transport_kind(url_.transport) == TransportKind::tcp) bauds.push_back(kSsc32uBauds.front());
    else {
        if (state_.baud) bauds.push_back(state_.baud);
        for (const auto baud : kSsc32uBauds)
            if (baud != state_.baud) bauds.push_back(baud);
    }
    std::string tried;
    for (const auto baud : bauds) {
        auto version = co_await ask_version(baud);
        if (version.ok() || version.error().code != "no_answer") co_return version;
        tried += (tried.empty() ? "" : ", ") + std::to_string(baud);
    }
    co_return make_error("no_answer", "no SSC-32U answered VER on " + url_.transport + " at " + tried +
                                          " baud: is it powered, on this port, and set to one of these rates?");
}

asio::awaitable<Result<std::string>> Ssc32uCore::ask_version(std::uint32_t baud) {
    auto stream = co_await open_transport(url_.transport, baud);
    if (!stream) co_return stream.error();
    session_ = std::make_shared<Session>();
    session_->stream = std::move(stream).value();
    session_->baud = baud;
    session_->opened = session_->last_reply = Clock::now();
    const auto session = session_;
    start_read(session);
    std::string reply;
    {
        co_await take_line(false);
        LineTurn turn(*this);
        // Two tries: the first may land on the remains of whatever the port held.
        for (int attempt = 0; attempt < 2 && session_ == session && !looks_like_version(reply); ++attempt) {
            auto answer = co_await exchange("\x1bVER\r", 0);
            reply = answer ? answer.value() : std::string{};
        }
    }
    if (session_ != session) co_return make_error(errors::link_down, "link lost while asking VER");
    if (!looks_like_version(reply)) {
        session_.reset();
        session->stream->close();
        co_return make_error("no_answer", "no answer at " + std::to_string(baud));
    }
    state_.baud = baud;
    state_.banner = BannerLine{reply, 0, 32, "ssc32u", ""};
    discard_ir_reads_ = 1;
    auto pulses = co_await read_pulses();
    if (!pulses) co_return pulses.error();
    // A board that kept running while armd was away holds its pulses: adopt them, move nothing.
    for (int ch = 0; ch < channel_count; ++ch) {
        const auto us = static_cast<std::uint16_t>(pulses.value()[static_cast<std::size_t>(ch)] * 10);
        plans_[static_cast<std::size_t>(ch)] = ChannelPlan{us, us, Clock::now(), {}, false, 0, 0};
        state_.pulses_us[static_cast<std::size_t>(ch)] = us;
    }
    state_.moving = {};
    update_joint_angles();
    set_link(LinkState::ready, "connected to " + reply + " at " + std::to_string(baud) + " baud on " + url_.transport);
    co_return reply;
}

asio::awaitable<void> Ssc32uCore::poll(std::uint64_t generation) {
    const auto session = session_;
    asio::steady_timer tick(executor_);
    auto next = Clock::now();
    Clock::time_point last_status{};
    for (int cycle = 0; current(generation) && session_ == session; ++cycle) {
        next += wall(kPollPeriod);
        // A missed reply is noise until the board has been silent for the silence timeout.
        (void)co_await poll_ir();
        if (session_ != session) break;
        if (cycle % status_every(session->baud, state_.any_moving()) == 0 || group_ended_since(last_status)) {
            last_status = Clock::now();
            (void)co_await poll_status();
        }
        if (session_ != session) break;
        const auto silent = Clock::now() - session->last_reply;
        if (silent > options_.silence_timeout) {
            const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(silent).count();
            link_lost("no reply from the SSC-32U for " + std::to_string(ms) + " ms");
            break;
        }
        tick.expires_at(std::max(next, Clock::now()));
        boost::system::error_code ec;
        co_await tick.async_wait(asio::redirect_error(asio::use_awaitable, ec));
    }
}

// A group's time ran out since the last status poll: read now, and the planner learns it is done
// (and sends the next) within a cycle, not at the next scheduled poll. At 9600 baud that saves up
// to 80 ms on each of the short segments of a straight-line move.
bool Ssc32uCore::group_ended_since(Clock::time_point last_status) const {
    const auto now = Clock::now();
    return std::ranges::any_of(plans_, [&](const ChannelPlan& plan) {
        const auto end = plan.sent + wall(plan.duration);
        return plan.active && end > last_status && end <= now;
    });
}

asio::awaitable<Status> Ssc32uCore::poll_ir() {
    co_await take_line(false);
    LineTurn turn(*this);
    auto reply = co_await exchange(std::string("V") + url_.ir_input + "\r", 1);
    if (!reply) co_return reply.error();
    // The first read of an input switches it to analog and answers no voltage (its user guide).
    if (discard_ir_reads_ > 0) {
        --discard_ir_reads_;
        co_return Ok{};
    }
    const auto raw = static_cast<std::uint8_t>(reply.value()[0]);
    // volts = value × 5 / 256 (its user guide), 255 from 4.98 V up: a value stands for a count's
    // lower edge, so its centre is half a count higher, as the firmware's 10-bit values are read.
    constexpr double kStep = 5.0 / 256.0;
    const double volts = (raw + 0.5) * kStep;
    state_.ir.push({Clock::now(), board_time_ms(), raw, volts, kStep, sensor_.curve.distance_at(volts)});
    ++state_.counters.ir_samples;
    changed(EventKind::ir_sample);
    co_return Ok{};
}

asio::awaitable<Status> Ssc32uCore::poll_status() {
    std::array<std::uint8_t, channel_count> read{};
    bool done = false;
    Clock::time_point asked, answered;
    {
        co_await take_line(false);
        LineTurn turn(*this);
        auto q = co_await exchange("Q\r", 1);
        if (!q) co_return q.error();
        asked = Clock::now();
        auto pulses = co_await read_pulses();
        if (!pulses) co_return pulses.error();
        answered = Clock::now();
        if (q.value() != "." && q.value() != "+") {
            ++state_.counters.bad_crc;
            changed(EventKind::counters, "unreadable reply to Q");
            co_return Ok{};
        }
        done = q.value() == ".";
        read = pulses.value();
    }
    zero_polls_ = reads_as_reset(read) ? zero_polls_ + 1 : 0;
    // Two polls in a row, so that one reply damaged on the line is not a reset; the first is
    // left out of the state until the second tells which it was.
    if (zero_polls_ >= 2) board_reset_seen(read);
    if (zero_polls_ > 0) co_return Ok{};
    live_read_at_ = answered;
    check_readback(read, done, asked, answered);
    state_.board_time_ms = board_time_ms();
    ++state_.counters.status_reports;
    update_joint_angles();
    changed(EventKind::status);
    if (!to_correct_.empty()) co_await correct(std::exchange(to_correct_, {}));
    co_return Ok{};
}

// Channels that were on before their latest group reading zero: nothing armd sends turns two off
// at once behind its back, but a reset turns every one off. (A group sent since goes on
// regardless, from off at once, so the others tell.)
bool Ssc32uCore::reads_as_reset(const std::array<std::uint8_t, channel_count>& read) const {
    int on = 0, zero = 0;
    for (std::size_t ch = 0; ch < plans_.size(); ++ch) {
        const auto& plan = plans_[ch];
        if (plan.to_us == 0 || (plan.active && plan.from_us == 0)) continue;
        ++on;
        if (read[ch] == 0) ++zero;
    }
    return on > 0 && zero >= std::min(on, 2);
}

// A power dip on the board's logic supply: it starts again with every pulse off and every input
// digital, and says nothing. Whatever was moving stopped; the session goes on, as after the
// firmware's banner, with nothing moved until a caller says so. A group sent between the reset
// and this poll has put its channels on where it sent them: what reads now is what the board holds.
void Ssc32uCore::board_reset_seen(const std::array<std::uint8_t, channel_count>& read) {
    zero_polls_ = 0;
    ++state_.counters.resets;
    const auto now = Clock::now();
    for (std::size_t ch = 0; ch < plans_.size(); ++ch) {
        const auto us = static_cast<std::uint16_t>(read[ch] * 10);
        plans_[ch] = ChannelPlan{us, us, now, {}, false, 0, 0};
        state_.pulses_us[ch] = us;
    }
    state_.moving = {};
    discard_ir_reads_ = 1;
    update_joint_angles();
    changed(EventKind::board_reset, "every pulse read back as zero: the SSC-32U restarted");
}

void Ssc32uCore::link_lost(const std::string& reason) {
    if (!session_) return;
    const auto session = std::exchange(session_, nullptr);
    session->stream->close();
    if (session->reply) session->reply->complete(Ok{});
    if (session->drained) session->drained->complete(Ok{});
    ++state_.counters.disconnects;
    state_.moving = {};
    for (auto& plan : plans_) plan.active = false;
    live_read_at_ = {};
    set_link(LinkState::disconnected, reason);
}

std::uint32_t Ssc32uCore::board_time_ms() const {
    if (!session_) return state_.board_time_ms;
    const auto since = std::chrono::duration<double, std::milli>(Clock::now() - session_->opened).count();
    return static_cast<std::uint32_t>(since * time_factor());
}

}  // namespace armd::device
