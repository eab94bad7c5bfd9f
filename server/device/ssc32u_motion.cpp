// Groups on an SSC-32U, and what stands in for the checksum the line lacks: every channel's pulse
// is read back and compared with where its group should have it by then. A group damaged on the
// way (a digit changed, a channel number changed, a line run into the next) shows as a pulse off
// its course within two polls, and is sent again from where the channel is; a group that went
// right is done only once every pulse reads back at its target.
#include <algorithm>
#include <cmath>

#include "device/move_command.hpp"
#include "device/ssc32u_core.hpp"

namespace armd::device {

namespace asio = boost::asio;

namespace {

// As the firmware core's resends: a channel that still reads wrong after this many corrections
// is not noise, and the arm is held (docs/device.md).
constexpr int kMaxCorrections = 6;

// Read-backs in a row that must disagree before a correction: one reply byte damaged on the way
// back is no reason to move.
constexpr int kSuspectReads = 2;

// Room around a read-back: QP's 10 µs steps, and the board's pulse generator, which follows a
// group in 20 ms servo frames, so its pulse lags the straight line by up to a frame. The host's
// own clock is only as good as its scheduling: a few ms of wall time, which a simulated board's
// faster clock does not shrink.
constexpr int kQuantumUs = 10;
constexpr std::chrono::milliseconds kFrameLag{25};
constexpr std::chrono::milliseconds kHostJitter{10};

// How recent a read-back of every pulse, none reading as a reset, stands for the check before a
// group: the poll period.
constexpr std::chrono::milliseconds kFreshRead{40};

// The fastest a channel put off course is taken back at: about 90° a second, within every AL5D
// servo's rating (docs/device.md).
constexpr int kCorrectionSpeedUsPerS = 1000;

// A correction is never faster than its group was planned, nor than kCorrectionSpeedUsPerS: a
// pulse that outran its servo would read at its target while the servo is still on its way, and
// the channel would count as done with the arm elsewhere.
int correction_speed_us_per_s(std::uint16_t from_us, std::uint16_t to_us, std::chrono::milliseconds duration) {
    if (duration.count() <= 0 || from_us == to_us) return kCorrectionSpeedUsPerS;
    const auto planned = static_cast<int>(std::abs(to_us - from_us) * 1000 / duration.count());
    return std::clamp(planned, 1, kCorrectionSpeedUsPerS);
}

}  // namespace

asio::awaitable<Status> Ssc32uCore::save_settings() {
    co_return make_error(errors::unsupported,
                         "the SSC-32U keeps no settings of armd's: armd enforces the limits and the current "
                         "budget itself, from the calibration in effect");
}

asio::awaitable<CommandResult> Ssc32uCore::command(std::string) {
    co_return make_error(errors::unsupported, "the SSC-32U does not speak armd's firmware protocol");
}

Status Ssc32uCore::check_budget(const std::vector<arm::ServoTarget>& group) const {
    int total = 0;
    for (int ch = 0; ch < channel_count; ++ch) {
        const auto& plan = plans_[static_cast<std::size_t>(ch)];
        const auto in_group = std::ranges::find(group, ch, &arm::ServoTarget::channel);
        const bool moving = in_group == group.end()
                                ? plan.active && plan.to_us != 0
                                : in_group->pulse_us != 0 && in_group->pulse_us != state_.pulses_us[static_cast<std::size_t>(ch)];
        if (moving) total += options_.settings.current_ma[static_cast<std::size_t>(ch)];
    }
    if (total <= options_.settings.budget_ma) return Ok{};
    return errors::firmware_error(FW_ERR_BUDGET, "the group would draw " + std::to_string(total) + " mA of a " +
                                                     std::to_string(options_.settings.budget_ma) + " mA budget");
}

asio::awaitable<CommandResult> Ssc32uCore::move(std::vector<arm::ServoTarget> group, std::chrono::milliseconds duration) {
    const auto keep = self();
    if (auto checked = check_group(group); !checked) co_return checked.error();
    if (state_.link != LinkState::ready) co_return make_error(errors::link_down, "not ready: " + std::string(to_string(state_.link)));
    if (state_.firmware == FirmwareState::estop || state_.firmware == FirmwareState::alarm)
        co_return errors::firmware_error(FW_ERR_LOCKED, "stopped (" + std::string(to_string(state_.firmware)) +
                                                            "): clear it before moving");
    if (auto budget = check_budget(group); !budget) co_return budget.error();
    co_return co_await send_group(group, duration);
}

asio::awaitable<CommandResult> Ssc32uCore::limp(int channel) {
    const auto keep = self();
    if (state_.link != LinkState::ready) co_return make_error(errors::link_down, "not ready: " + std::string(to_string(state_.link)));
    const std::vector<arm::ServoTarget> off{arm::ServoTarget{channel, 0, 0}};
    co_return co_await send_group(off, std::chrono::milliseconds{0});
}

// The group's length as the board will run it: the longest of T and each channel's distance
// over its S (a channel that was off jumps).
asio::awaitable<CommandResult> Ssc32uCore::send_group(const std::vector<arm::ServoTarget>& group,
                                                      std::chrono::milliseconds duration) {
    co_await take_line(false);
    LineTurn turn(*this);
    if (!session_) co_return make_error(errors::link_down, "link lost");
    // An emergency stop that overtook this group while it waited for the line.
    if (state_.firmware == FirmwareState::estop || state_.firmware == FirmwareState::alarm)
        co_return errors::firmware_error(FW_ERR_LOCKED, "stopped while the group waited for the line");
    if (auto live = co_await check_not_reset(group); !live) co_return live.error();
    if (!session_) co_return make_error(errors::link_down, "link lost before the group was sent");
    write(move_command(group, duration) + "\r");
    // The board starts the group when its CR arrives, a line's time from now at 9600 baud.
    const auto starts = session_->line_clear;
    auto length = duration;
    for (const auto& t : group) {
        const auto from = expected_us(plans_[static_cast<std::size_t>(t.channel)], starts);
        if (t.speed_us_per_s > 0 && from != 0 && t.pulse_us != 0)
            length = std::max(length, std::chrono::milliseconds(
                                          (std::abs(t.pulse_us - from) * 1000 + t.speed_us_per_s - 1) / t.speed_us_per_s));
    }
    for (const auto& t : group) {
        auto& plan = plans_[static_cast<std::size_t>(t.channel)];
        const auto from = expected_us(plan, starts);
        plan = ChannelPlan{from, static_cast<std::uint16_t>(t.pulse_us), starts,
                           from == 0 ? std::chrono::milliseconds{} : length, true, 0, 0};
        state_.moving[static_cast<std::size_t>(t.channel)] = true;
    }
    changed(EventKind::status, "group sent");
    // Sent once the port has the line, as armd's firmware's group is once it answers `ok`.
    if (auto taken = co_await drain_writes(); !taken) co_return taken.error();
    co_return CommandReply{};
}

// A board that restarted since the last poll would take this group as servos switched on, each
// jumping at full speed from wherever it sagged to its target. So before a group one channel that
// should be on is read (5 bytes, 5 ms at 9600 baud); only if it reads zero are all six read, and
// a reset there refuses the group. A poll that read every pulse within the last poll period (the
// one that saw the previous segment done, typically) already tells as much: a reset since then
// would slip through this read too, in the time the group spends on the wire after it.
asio::awaitable<Status> Ssc32uCore::check_not_reset(const std::vector<arm::ServoTarget>& group) {
    const auto on = std::ranges::find_if(group, [&](const arm::ServoTarget& t) {
        return plans_[static_cast<std::size_t>(t.channel)].to_us != 0;
    });
    if (on == group.end() || Clock::now() - live_read_at_ <= wall(kFreshRead)) co_return Ok{};
    auto one = co_await exchange("QP" + std::to_string(on->channel) + "\r", 1);
    if (!one || one.value()[0] != 0) co_return Ok{};
    auto all = co_await read_pulses();
    if (!all || !reads_as_reset(all.value())) co_return Ok{};
    board_reset_seen(all.value());
    co_return make_error(errors::board_reset, "the SSC-32U restarted: every pulse read back as zero");
}

std::uint16_t Ssc32uCore::expected_us(const ChannelPlan& plan, Clock::time_point at) const {
    if (plan.duration.count() <= 0 || plan.from_us == 0 || plan.to_us == 0) return plan.to_us;
    const double board_ms = std::chrono::duration<double, std::milli>(at - plan.sent).count() * time_factor();
    const double f = std::clamp(board_ms / static_cast<double>(plan.duration.count()), 0.0, 1.0);
    return static_cast<std::uint16_t>(std::lround(plan.from_us + (plan.to_us - plan.from_us) * f));
}

// The board sampled the pulse somewhere between the query and its answer; the plan allows a
// range over that span, widened by a frame's lag and QP's step.
bool Ssc32uCore::agrees(const ChannelPlan& plan, std::uint8_t read, Clock::time_point asked,
                        Clock::time_point answered) const {
    const auto lag = wall(kFrameLag) + kHostJitter;
    const int a = expected_us(plan, asked - lag);
    const int b = expected_us(plan, answered + lag);
    const int value = read * kQuantumUs;  // the pulse is in value .. value + 9
    return value + kQuantumUs >= std::min(a, b) - kQuantumUs && value <= std::max(a, b) + kQuantumUs;
}

void Ssc32uCore::check_readback(const std::array<std::uint8_t, channel_count>& read, bool done,
                                Clock::time_point asked, Clock::time_point answered) {
    for (int ch = 0; ch < channel_count; ++ch) {
        auto& plan = plans_[static_cast<std::size_t>(ch)];
        const auto r = read[static_cast<std::size_t>(ch)];
        const bool at_target = std::abs(r * kQuantumUs - plan.to_us) < kQuantumUs;
        const bool on_course = agrees(plan, r, asked, answered);
        const bool due = expected_us(plan, asked) == plan.to_us;
        // A board gone idle with this channel short of its target lost the group: a move of a few
        // µs (the planner's short segments) lies within the course's tolerance all the same.
        const bool fell_short = plan.active && due && done && !at_target;
        if (plan.active && at_target && (done || due)) {
            plan.active = false;
            plan.suspect = 0;
        } else if (on_course && !fell_short) {
            plan.suspect = 0;
        } else if (++plan.suspect >= kSuspectReads) {
            to_correct_.push_back(ch);
        }
        read_us_[static_cast<std::size_t>(ch)] = static_cast<std::uint16_t>(r * kQuantumUs);
        state_.moving[static_cast<std::size_t>(ch)] = plan.active;
        state_.pulses_us[static_cast<std::size_t>(ch)] = plan.active ? read_us_[static_cast<std::size_t>(ch)] : plan.to_us;
    }
}

// Each channel off course goes again to its target from where it reads now, in the time its group
// has left (or at the correction speed), all in one group.
asio::awaitable<void> Ssc32uCore::correct(std::vector<int> channels) {
    co_await take_line(false);
    LineTurn turn(*this);
    if (!session_ || state_.firmware == FirmwareState::estop || state_.firmware == FirmwareState::alarm) co_return;
    const auto now = Clock::now();
    std::vector<arm::ServoTarget> group;
    std::chrono::milliseconds length{0};
    for (const int ch : channels) {
        auto& plan = plans_[static_cast<std::size_t>(ch)];
        if (++plan.resends > kMaxCorrections) {
            state_.firmware = FirmwareState::alarm;
            state_.last_alarm = AlarmLine{0, "channel " + std::to_string(ch) + ": pulse read back other than sent, " +
                                                 std::to_string(kMaxCorrections) + " corrections running"};
            // Whatever the board is doing is not what armd sent: every channel stops where it is.
            (void)co_await stop_every_channel();
            changed(EventKind::alarm, state_.last_alarm->text);
            co_return;
        }
        ++state_.counters.resends;
        const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>((now - plan.sent) * time_factor());
        const auto from = read_us_[static_cast<std::size_t>(ch)];
        const auto speed = correction_speed_us_per_s(plan.from_us, plan.to_us, plan.duration);
        const auto by_speed = std::chrono::milliseconds(std::abs(plan.to_us - from) * 1000 / speed);
        length = std::max({length, plan.duration - elapsed, plan.to_us == 0 || from == 0 ? length : by_speed});
        group.push_back({ch, plan.to_us, 0});
    }
    write(move_command(group, length) + "\r");
    for (const auto& t : group) {
        auto& plan = plans_[static_cast<std::size_t>(t.channel)];
        const auto resends = plan.resends;
        plan = ChannelPlan{read_us_[static_cast<std::size_t>(t.channel)], plan.to_us, session_->line_clear, length, true, 0,
                           resends};
    }
    changed(EventKind::counters, "resend");
}

asio::awaitable<Result<std::array<std::uint8_t, channel_count>>> Ssc32uCore::read_pulses() {
    auto reply = co_await exchange("QP0QP1QP2QP3QP4QP5\r", channel_count);
    if (!reply) co_return reply.error();
    std::array<std::uint8_t, channel_count> read{};
    for (std::size_t i = 0; i < read.size(); ++i) read[i] = static_cast<std::uint8_t>(reply.value()[i]);
    co_return read;
}

// Every channel that has a pulse is sent, at once, to where it reads: the group under way ends
// there. Two read-backs that agree, so that a damaged reply is not where the arm is sent.
asio::awaitable<Status> Ssc32uCore::hold_where_read() {
    std::array<std::uint8_t, channel_count> read{};
    for (int attempt = 0;; ++attempt) {
        auto first = co_await read_pulses();
        if (!first) co_return first.error();
        auto second = co_await read_pulses();
        if (!second) co_return second.error();
        read = second.value();
        if (first.value() == second.value()) break;
        if (attempt >= kMaxCorrections) co_return make_error(errors::readback_mismatch, "pulses would not read back still");
    }
    std::vector<arm::ServoTarget> group;
    const auto now = Clock::now();
    for (int ch = 0; ch < channel_count; ++ch) {
        const auto us = static_cast<std::uint16_t>(read[static_cast<std::size_t>(ch)] * kQuantumUs);
        plans_[static_cast<std::size_t>(ch)] = ChannelPlan{us, us, now, {}, us != 0, 0, 0};
        state_.pulses_us[static_cast<std::size_t>(ch)] = us;
        state_.moving[static_cast<std::size_t>(ch)] = us != 0;
        if (us != 0) group.push_back({ch, us, 0});
    }
    if (!group.empty()) write(move_command(group, {}) + "\r");
    update_joint_angles();
    co_return Ok{};
}

// The arm stopped where it is (the jog's dead-man): as the emergency stop, ahead of the polls
// waiting, but with no alarm. The read-back alone would not do: its two reads never agree while a
// channel still turns.
asio::awaitable<CommandResult> Ssc32uCore::hold() {
    const auto keep = self();
    if (!session_) co_return make_error(errors::link_down, "not connected");
    co_await take_line(true);
    LineTurn turn(*this);
    if (auto held = co_await stop_every_channel(); !held) co_return held.error();
    changed(EventKind::status, "hold");
    co_return CommandReply{};
}

asio::awaitable<CommandResult> Ssc32uCore::clear_alarm() {
    if (state_.firmware == FirmwareState::estop || state_.firmware == FirmwareState::alarm) {
        state_.firmware = FirmwareState::idle;
        for (auto& plan : plans_) plan.resends = 0;
        changed(EventKind::alarm, "cleared");
    }
    co_return CommandReply{};
}

// ESC first drops whatever part of a line the board holds; the hold then also stops a channel
// whose STOP the line damaged. The caller holds the line.
asio::awaitable<Status> Ssc32uCore::stop_every_channel() {
    std::string stops = "\x1b";
    for (int ch = 0; ch < channel_count; ++ch) stops += "STOP " + std::to_string(ch) + "\r";
    write(std::move(stops));
    co_return co_await hold_where_read();
}

// Every channel stopped where it is, ahead of every exchange still waiting for the line. Moves
// are refused until clear_alarm().
asio::awaitable<Status> Ssc32uCore::emergency_stop() {
    const auto keep = self();
    if (!session_) co_return make_error(errors::link_down, "not connected");
    state_.firmware = FirmwareState::estop;
    state_.last_alarm = AlarmLine{FW_ALARM_ESTOP, "emergency stop"};
    co_await take_line(true);
    LineTurn turn(*this);
    auto held = co_await stop_every_channel();
    changed(EventKind::alarm, "ALARM:" + std::to_string(FW_ALARM_ESTOP) + " emergency stop");
    co_return held;
}

asio::awaitable<Result<StatusLine>> Ssc32uCore::query_status() {
    const auto keep = self();
    if (!session_) co_return make_error(errors::link_down, "not connected");
    if (auto polled = co_await poll_status(); !polled) co_return polled.error();
    co_return status_line();
}

}  // namespace armd::device
