// The continuous jog: one ramp towards the channel's limit, ended by a hold when the keepalives
// stop. The firmware's ramp moves the servo; the host only decides when to stop it, so a held
// jog button costs one command, not a stream of them.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "arm/servo_calibration.hpp"
#include "common/log.hpp"
#include "routes/manual_motion.hpp"

namespace armd::routes {

using boost::asio::awaitable;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Ramp {
    int channel = 0;
    int limit_us = 0;
    int speed_us_per_s = 0;
};

Result<Ramp> ramp_for(const Domain& d, const ContinuousJogRequest& r) {
    Ramp ramp;
    const bool up = r.direction > 0;
    if (r.joint == arm::kJointCount) {
        const auto& cal = d.arm.gripper.calibration;
        auto pulse = arm::pulse_for_width(cal, up ? cal.open_width_m : cal.closed_width_m);
        if (!pulse) return pulse.error();
        ramp.limit_us = static_cast<int>(std::lround(*pulse));
        ramp.speed_us_per_s = static_cast<int>(std::lround(r.speed_deg_s * d.motion.settings.gripper_us_per_deg));
    } else {
        const auto& joint = d.arm.joints[static_cast<std::size_t>(r.joint)];
        auto pulse = arm::pulse_for_angle(joint.calibration, up ? joint.limits.max_rad : joint.limits.min_rad);
        if (!pulse) return pulse.error();
        ramp.limit_us = static_cast<int>(std::lround(*pulse));
        ramp.speed_us_per_s = static_cast<int>(std::lround(r.speed_deg_s * kDeg * joint.calibration.us_per_rad));
    }
    ramp.channel = r.joint == arm::kJointCount ? d.arm.gripper.channel : d.arm.joints[static_cast<std::size_t>(r.joint)].channel;
    const int cap = d.motion.channels[static_cast<std::size_t>(ramp.channel)].speed_us_per_s;
    ramp.speed_us_per_s = std::clamp(ramp.speed_us_per_s, 1, cap);
    return ramp;
}

}  // namespace

awaitable<Status> ManualMotion::start_continuous(ContinuousJogRequest request) {
    if (auto allowed = may_move(); !allowed) co_return allowed;
    const auto ramp = ramp_for(d_, request);
    if (!ramp) co_return ramp.error();
    if (d_.device->state().pulses_us[static_cast<std::size_t>(ramp->channel)] == 0)
        co_return make_error("position_unknown", "the servo is limp: move to joint angles or a pose first");
    continuous_ = true;
    arm_deadman();
    // A named group: GCC 12 cannot keep a braced temporary alive across co_await.
    std::vector<device::ServoTarget> group;
    group.push_back({ramp->channel, ramp->limit_us, ramp->speed_us_per_s});
    auto sent = co_await d_.device->move(std::move(group), std::chrono::milliseconds(0));
    if (!sent) {
        continuous_ = false;
        deadman_.cancel();
        co_return sent.error();
    }
    co_return Ok{};
}

bool ManualMotion::keepalive() {
    if (!continuous_) return false;
    arm_deadman();
    return true;
}

void ManualMotion::arm_deadman() {
    deadman_.expires_after(kDeadman);
    deadman_.async_wait([this](boost::system::error_code ec) {
        if (ec || !continuous_) return;
        boost::asio::co_spawn(d_.executor, deadman_expired(), boost::asio::detached);
    });
}

awaitable<void> ManualMotion::deadman_expired() {
    continuous_ = false;
    log::info("jog.deadman", {{"after_ms", static_cast<long long>(kDeadman.count())}});
    if (auto held = co_await d_.device->hold(); !held)
        log::warn("jog.hold_failed", {{"code", held.error().code}, {"message", held.error().message}});
}

}  // namespace armd::routes
