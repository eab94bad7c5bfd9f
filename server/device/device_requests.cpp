// Commands one at a time (stop-and-wait, as grbl's simple mode: every line's reply is known to be
// its own), and waiters on conditions of the state.
#include <set>

#include "device/device_core.hpp"
#include "device/move_command.hpp"

namespace armd::device {

namespace asio = boost::asio;

namespace {

// Every line command is idempotent: moves and settings name absolute values, H holds where the
// arm is, Q and VER only read. So a line that got no readable reply can go again whether or not
// the board ran it; at worst a move is re-timed from where it got to. On a line that damages one
// byte in a thousand each way, a 40-byte command and its 15-byte reply fail together about one
// time in ten; a job sends about a thousand lines, so three tries (a failure in 10^4) lost a
// test job in ten. Seven tries make it one in 10^7 per line.
constexpr int kMaxResends = 6;

// Ahead of a line sent again: Ctrl-X drops whatever the board holds of the last one, so a lost
// terminator costs one try, not two (the next line would have been read onto its remains).
constexpr char kCancelLine = '\x18';

}  // namespace

asio::awaitable<CommandResult> DeviceCore::command(std::string text, bool during_handshake) {
    const auto self = shared_from_this();
    if (!session_ || (!during_handshake && state_.link != LinkState::ready))
        co_return make_error(errors::link_down, "not ready: " + std::string(to_string(state_.link)));
    auto done = std::make_shared<Pending<CommandResult>>(executor_);
    queue_.push_back({std::move(text), done});
    pump_commands();
    co_return std::move(*co_await done->wait(Clock::time_point::max()));
}

void DeviceCore::pump_commands() {
    if (in_flight_ || queue_.empty() || !session_) return;
    Request request = std::move(queue_.front());
    queue_.pop_front();
    in_flight_ = InFlight{0, std::move(request.done), {}, std::move(request.text), 0};
    send_in_flight();
}

void DeviceCore::send_in_flight() {
    const std::uint16_t seq = next_seq_++;
    in_flight_->seq = seq;
    const std::string line = frame_command(seq, in_flight_->text);
    write(in_flight_->resends ? kCancelLine + line : line, false);
    reply_timer_.expires_after(options_.command_timeout);
    reply_timer_.async_wait([self = shared_from_this(), seq](boost::system::error_code ec) {
        if (ec || !self->in_flight_ || self->in_flight_->seq != seq) return;
        ++self->state_.counters.timeouts;
        if (self->resend_in_flight()) return;
        self->finish_in_flight(make_error(errors::timeout, "no reply to N" + std::to_string(seq)));
        self->changed(EventKind::counters, "timeout");
    });
}

bool DeviceCore::resend_in_flight() {
    if (in_flight_->resends >= kMaxResends) return false;
    ++in_flight_->resends;
    ++state_.counters.resends;
    in_flight_->output.clear();
    reply_timer_.cancel();
    send_in_flight();
    changed(EventKind::counters, "resend");
    return true;
}

void DeviceCore::finish_in_flight(CommandResult result) {
    auto done = std::move(in_flight_->done);
    in_flight_.reset();
    reply_timer_.cancel();
    done->complete(std::move(result));
    pump_commands();
}

void DeviceCore::fail_requests(const Error& error) {
    if (in_flight_) {
        auto done = std::move(in_flight_->done);
        in_flight_.reset();
        reply_timer_.cancel();
        done->complete(error);
    }
    for (auto& request : std::exchange(queue_, {})) request.done->complete(error);
}

void DeviceCore::changed(EventKind kind, std::string detail) {
    ++state_.version;
    for (auto it = watchers_.begin(); it != watchers_.end();) {
        if (auto outcome = it->check(state_)) {
            it->done->complete(std::move(*outcome));
            it = watchers_.erase(it);
        } else {
            ++it;
        }
    }
    publisher_.publish(state_, {kind, std::move(detail)});
}

asio::awaitable<Status> DeviceCore::wait_for(std::function<std::optional<Status>(const DeviceState&)> check,
                                             std::chrono::milliseconds timeout) {
    const auto self = shared_from_this();
    if (auto now = check(state_)) co_return std::move(*now);
    const auto id = next_watcher_id_++;
    auto done = std::make_shared<Pending<Status>>(executor_);
    watchers_.push_back({id, std::move(check), done});
    auto outcome = co_await done->wait(Clock::now() + timeout);
    std::erase_if(watchers_, [id](const Watcher& w) { return w.id == id; });
    if (!outcome) co_return make_error(errors::timeout, "timed out after " + std::to_string(timeout.count()) + " ms");
    co_return std::move(*outcome);
}

namespace {

std::optional<Status> unless_down(const DeviceState& s, LinkState allowed = LinkState::ready) {
    if (s.link == allowed || (allowed == LinkState::connecting && s.link == LinkState::ready)) return std::nullopt;
    return Status(make_error(errors::link_down, "link " + std::string(to_string(s.link)) + ": " + s.reason));
}

Status check_group(const std::vector<arm::ServoTarget>& group, const BoardSettings& settings) {
    if (group.empty()) return make_error(errors::invalid_argument, "empty move group");
    std::set<int> seen;
    for (const auto& t : group) {
        if (t.channel < 0 || t.channel >= channel_count)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + " out of 0..5");
        if (!seen.insert(t.channel).second)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + " twice in a group");
        const auto& l = settings.limits[static_cast<std::size_t>(t.channel)];
        if (t.pulse_us < l.min_us || t.pulse_us > l.max_us)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + ": pulse " +
                                                            std::to_string(t.pulse_us) + " us outside " +
                                                            std::to_string(l.min_us) + ".." + std::to_string(l.max_us));
        if (t.speed_us_per_s < 0) return make_error(errors::invalid_argument, "speed must not be negative");
    }
    return Ok{};
}

}  // namespace

asio::awaitable<CommandResult> DeviceCore::move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration) {
    if (auto checked = check_group(group, options_.settings); !checked) co_return checked.error();
    co_return co_await command(move_command(group, duration));
}

asio::awaitable<Status> DeviceCore::emergency_stop() {
    const auto self = shared_from_this();
    if (!session_) co_return make_error(errors::link_down, "not connected");
    write("!!", true);
    write("?", true);
    co_return co_await wait_for(
        [](const DeviceState& s) -> std::optional<Status> {
            if (s.firmware == FirmwareState::estop) return Status(Ok{});
            return unless_down(s, LinkState::connecting);
        },
        options_.command_timeout);
}

asio::awaitable<Result<StatusLine>> DeviceCore::query_status() {
    const auto self = shared_from_this();
    if (!session_) co_return make_error(errors::link_down, "not connected");
    const auto start = state_.counters.status_reports;
    write("?", true);
    auto seen = co_await wait_for(
        [start](const DeviceState& s) -> std::optional<Status> {
            if (s.counters.status_reports > start) return Status(Ok{});
            return unless_down(s, LinkState::connecting);
        },
        options_.command_timeout);
    if (!seen) co_return seen.error();
    StatusLine status;
    status.state = state_.firmware;
    status.pulses_us = state_.pulses_us;
    status.moving = state_.moving;
    status.now_ms = state_.board_time_ms;
    if (const auto last = state_.ir.latest(1); !last.empty()) {
        status.ir_raw = last.front().raw;
        status.ir_time_ms = last.front().board_time_ms;
    }
    co_return status;
}

asio::awaitable<Status> DeviceCore::wait_ready(std::chrono::milliseconds timeout) {
    co_return co_await wait_for(
        [](const DeviceState& s) -> std::optional<Status> {
            if (s.link == LinkState::ready) return Status(Ok{});
            if (s.link == LinkState::fault) return Status(make_error("fault", s.reason));
            return std::nullopt;
        },
        timeout);
}

// A board that reset, or a link that dropped, since the wait began forgot the move: it never
// finishes, even if the link is back up and idle by the time the waiter looks (the reset and the
// new handshake can both be handled before the waiter resumes).
asio::awaitable<Status> DeviceCore::wait_move_finished(std::chrono::milliseconds timeout) {
    const auto start = state_.counters.status_reports;
    const auto resets = state_.counters.resets;
    const auto disconnects = state_.counters.disconnects;
    co_return co_await wait_for(
        [start, resets, disconnects](const DeviceState& s) -> std::optional<Status> {
            if (s.counters.resets != resets)
                return Status(make_error(errors::board_reset, "the board reset during the move"));
            if (s.counters.disconnects != disconnects)
                return Status(make_error(errors::link_down, "the link dropped during the move"));
            if (auto down = unless_down(s)) return down;
            if (s.firmware == FirmwareState::estop || s.firmware == FirmwareState::alarm)
                return Status(make_error("stopped", "motion stopped: " + std::string(to_string(s.firmware))));
            if (s.counters.status_reports > start && !s.any_moving()) return Status(Ok{});
            return std::nullopt;
        },
        timeout);
}

asio::awaitable<Result<std::vector<IrSample>>> DeviceCore::wait_ir_samples(std::size_t n,
                                                                          std::chrono::milliseconds timeout) {
    if (n == 0 || n > state_.ir.capacity())
        co_return make_error(errors::invalid_argument, "sample count must be 1.." + std::to_string(state_.ir.capacity()));
    const auto target = state_.ir.total() + n;
    auto seen = co_await wait_for(
        [target](const DeviceState& s) -> std::optional<Status> {
            if (s.ir.total() >= target) return Status(Ok{});
            return unless_down(s);
        },
        timeout);
    if (!seen) co_return seen.error();
    co_return state_.ir.latest(n);
}

}  // namespace armd::device
