// Commands one at a time (stop-and-wait, as grbl's simple mode: every line's reply is known to be
// its own), and waiters on conditions of the state.
#include "device/firmware_core.hpp"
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

asio::awaitable<CommandResult> FirmwareCore::line(std::string text, bool during_handshake) {
    const auto keep = self();
    if (!session_ || (!during_handshake && state_.link != LinkState::ready))
        co_return make_error(errors::link_down, "not ready: " + std::string(to_string(state_.link)));
    auto done = std::make_shared<Pending<CommandResult>>(executor_);
    queue_.push_back({std::move(text), done});
    pump_commands();
    co_return std::move(*co_await done->wait(Clock::time_point::max()));
}

void FirmwareCore::pump_commands() {
    if (in_flight_ || queue_.empty() || !session_) return;
    Request request = std::move(queue_.front());
    queue_.pop_front();
    in_flight_ = InFlight{0, std::move(request.done), {}, std::move(request.text), 0};
    send_in_flight();
}

void FirmwareCore::send_in_flight() {
    const std::uint16_t seq = next_seq_++;
    in_flight_->seq = seq;
    const std::string line = frame_command(seq, in_flight_->text);
    write(in_flight_->resends ? kCancelLine + line : line, false);
    reply_timer_.expires_after(options_.command_timeout);
    reply_timer_.async_wait([self = self(), seq](boost::system::error_code ec) {
        if (ec || !self->in_flight_ || self->in_flight_->seq != seq) return;
        ++self->state_.counters.timeouts;
        if (self->resend_in_flight()) return;
        self->finish_in_flight(make_error(errors::timeout, "no reply to N" + std::to_string(seq)));
        self->changed(EventKind::counters, "timeout");
    });
}

bool FirmwareCore::resend_in_flight() {
    if (in_flight_->resends >= kMaxResends) return false;
    ++in_flight_->resends;
    ++state_.counters.resends;
    in_flight_->output.clear();
    reply_timer_.cancel();
    send_in_flight();
    changed(EventKind::counters, "resend");
    return true;
}

void FirmwareCore::finish_in_flight(CommandResult result) {
    auto done = std::move(in_flight_->done);
    in_flight_.reset();
    reply_timer_.cancel();
    done->complete(std::move(result));
    pump_commands();
}

void FirmwareCore::fail_requests(const Error& error) {
    if (in_flight_) {
        auto done = std::move(in_flight_->done);
        in_flight_.reset();
        reply_timer_.cancel();
        done->complete(error);
    }
    for (auto& request : std::exchange(queue_, {})) request.done->complete(error);
}

asio::awaitable<CommandResult> FirmwareCore::move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration) {
    if (auto checked = check_group(group); !checked) co_return checked.error();
    co_return co_await line(move_command(group, duration));
}

asio::awaitable<CommandResult> FirmwareCore::limp(int channel) {
    co_return co_await line("#" + std::to_string(channel) + "P0");
}

asio::awaitable<Status> FirmwareCore::emergency_stop() {
    const auto keep = self();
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

asio::awaitable<Result<StatusLine>> FirmwareCore::query_status() {
    const auto keep = self();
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
    co_return status_line();
}

}  // namespace armd::device
