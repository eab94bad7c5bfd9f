// The state, its waiters and the pre-wire checks every board kind shares.
#include "device/board_core.hpp"

#include <set>

namespace armd::device {

namespace asio = boost::asio;

BoardCore::BoardCore(asio::any_io_executor executor, DeviceOptions options, arm::ArmConfig arm,
                     sensor::SensorModel sensor, std::shared_ptr<StatePublisher> publisher)
    : executor_(std::move(executor)),
      options_(std::move(options)),
      arm_(std::move(arm)),
      sensor_(std::move(sensor)),
      publisher_(std::move(publisher)) {
    state_.ir = IrRing(options_.ir_capacity);
    state_.reason = "not started";
}

void BoardCore::adopt(const DeviceState& previous) {
    state_.counters = previous.counters;
    state_.ir = previous.ir;
}

void BoardCore::set_arm(arm::ArmConfig arm) {
    options_.settings.limits = board_settings_from_arm(arm).limits;
    arm_ = std::move(arm);
    update_joint_angles();
    changed(EventKind::status);
}

void BoardCore::update_joint_angles() {
    const auto pulse = [&](int ch) { return state_.pulses_us[static_cast<std::size_t>(ch)]; };
    for (std::size_t i = 0; i < arm_.joints.size(); ++i) {
        const auto& joint = arm_.joints[i];
        const auto us = pulse(joint.channel);
        auto angle = us == 0 ? Result<double>(make_error("limp", "")) : arm::angle_for_pulse(joint.calibration, us);
        state_.joint_rad[i] = angle.ok() ? std::optional<double>(angle.value()) : std::nullopt;
    }
    const auto us = pulse(arm_.gripper.channel);
    auto width = us == 0 ? Result<double>(make_error("limp", "")) : arm::width_for_pulse(arm_.gripper.calibration, us);
    state_.gripper_width_m = width.ok() ? std::optional<double>(width.value()) : std::nullopt;
}

StatusLine BoardCore::status_line() const {
    StatusLine status;
    status.state = state_.firmware;
    status.pulses_us = state_.pulses_us;
    status.moving = state_.moving;
    status.now_ms = state_.board_time_ms;
    if (const auto last = state_.ir.latest(1); !last.empty()) {
        status.ir_raw = last.front().raw;
        status.ir_time_ms = last.front().board_time_ms;
    }
    return status;
}

void BoardCore::changed(EventKind kind, std::string detail) {
    ++state_.version;
    for (auto it = watchers_.begin(); it != watchers_.end();) {
        if (auto outcome = it->check(state_)) {
            it->done->complete(std::move(*outcome));
            it = watchers_.erase(it);
        } else {
            ++it;
        }
    }
    publisher_->publish(state_, {kind, std::move(detail)});
}

void BoardCore::set_link(LinkState link, std::string reason) {
    if (state_.link == link && state_.reason == reason) return;
    state_.link = link;
    state_.reason = std::move(reason);
    changed(EventKind::link, std::string(to_string(link)));
}

asio::awaitable<Status> BoardCore::wait_for(Check check, std::chrono::milliseconds timeout) {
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

std::optional<Status> unless_down(const DeviceState& s, LinkState allowed) {
    if (s.link == allowed || (allowed == LinkState::connecting && s.link == LinkState::ready)) return std::nullopt;
    return Status(make_error(errors::link_down, "link " + std::string(to_string(s.link)) + ": " + s.reason));
}

Status BoardCore::check_group(const std::vector<arm::ServoTarget>& group) const {
    if (group.empty()) return make_error(errors::invalid_argument, "empty move group");
    std::set<int> seen;
    for (const auto& t : group) {
        if (t.channel < 0 || t.channel >= channel_count)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + " out of 0..5");
        if (!seen.insert(t.channel).second)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + " twice in a group");
        const auto& l = options_.settings.limits[static_cast<std::size_t>(t.channel)];
        if (t.pulse_us < l.min_us || t.pulse_us > l.max_us)
            return make_error(errors::invalid_argument, "channel " + std::to_string(t.channel) + ": pulse " +
                                                            std::to_string(t.pulse_us) + " us outside " +
                                                            std::to_string(l.min_us) + ".." + std::to_string(l.max_us));
        if (t.speed_us_per_s < 0) return make_error(errors::invalid_argument, "speed must not be negative");
    }
    return Ok{};
}

asio::awaitable<Status> BoardCore::wait_ready(std::chrono::milliseconds timeout) {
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
asio::awaitable<Status> BoardCore::wait_move_finished(std::chrono::milliseconds timeout) {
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

asio::awaitable<Result<std::vector<IrSample>>> BoardCore::wait_ir_samples(std::size_t n,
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
