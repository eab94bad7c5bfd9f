// The continuous jog: one ramp towards the channel's limit, ended by a hold when the keepalives
// stop. The firmware's ramp moves the servo; the host only decides when to stop it, so a held
// jog button costs one command, not a stream of them.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <algorithm>
#include <cmath>

#include "arm/servo_calibration.hpp"
#include "common/log.hpp"
#include "common/units.hpp"
#include "sorting/motion_executor.hpp"

namespace armd::sorting {

using boost::asio::awaitable;

namespace {

Result<arm::ServoTarget> ramp_for(const motion::MotionModel& m, const ContinuousJogRequest& r) {
    arm::ServoTarget ramp;
    const bool up = r.direction > 0;
    if (r.joint == arm::kJointCount) {
        const auto& cal = m.arm.gripper.calibration;
        auto pulse = arm::pulse_for_width(cal, up ? cal.open_width_m : cal.closed_width_m);
        if (!pulse) return pulse.error();
        ramp.pulse_us = static_cast<int>(std::lround(*pulse));
        ramp.speed_us_per_s = static_cast<int>(std::lround(r.speed_deg_s * m.settings.gripper_us_per_deg));
    } else {
        const auto& joint = m.arm.joints[static_cast<std::size_t>(r.joint)];
        auto pulse = arm::pulse_for_angle(joint.calibration, up ? joint.limits.max_rad : joint.limits.min_rad);
        if (!pulse) return pulse.error();
        ramp.pulse_us = static_cast<int>(std::lround(*pulse));
        ramp.speed_us_per_s = static_cast<int>(std::lround(r.speed_deg_s * kDeg * joint.calibration.us_per_rad));
    }
    ramp.channel = r.joint == arm::kJointCount ? m.arm.gripper.channel : m.arm.joints[static_cast<std::size_t>(r.joint)].channel;
    const int cap = m.channels[static_cast<std::size_t>(ramp.channel)].speed_us_per_s;
    ramp.speed_us_per_s = std::clamp(ramp.speed_us_per_s, 1, cap);
    return ramp;
}

}  // namespace

// The ramp ends where the joint, turning alone, would first bring the arm into a keep-out zone.
// The pulse is rounded towards where the servo is, so it stops short of that angle, not past it.
Result<arm::ServoTarget> MotionExecutor::clear_ramp(arm::ServoTarget ramp, const ContinuousJogRequest& r) const {
    if (r.joint == arm::kJointCount) return ramp;
    arm::JointVector q;
    for (int i = 0; i < arm::kJointCount; ++i) {
        const auto& angle = device_.state().joint_rad[static_cast<std::size_t>(i)];
        if (!angle) return make_error("position_unknown", "the " + model_.arm.joints[static_cast<std::size_t>(i)].name +
                                                              " servo is limp, so the jog's path cannot be checked");
        q[i] = *angle;
    }
    const auto& cal = model_.arm.joints[static_cast<std::size_t>(r.joint)].calibration;
    auto end = arm::angle_for_pulse(cal, ramp.pulse_us);
    if (!end) return end.error();
    auto clear = motion::clear_until(model_.arm.geometry, keep_out_, q, r.joint, *end);
    if (!clear) return clear.error();
    if (*clear == *end) return ramp;
    const auto pulse = arm::pulse_for_angle(cal, *clear);
    if (!pulse) return pulse.error();
    const int now = device_.state().pulses_us[static_cast<std::size_t>(ramp.channel)];
    ramp.pulse_us = static_cast<int>(*pulse > now ? std::floor(*pulse) : std::ceil(*pulse));
    return ramp;
}

awaitable<Status> MotionExecutor::start_continuous(ContinuousJogRequest request) {
    auto claimed = claim(MotionClaim::Holder::operator_motion);
    if (!claimed) co_return claimed.error();
    if (auto fault = device_fault(device_.state())) co_return *fault;
    const auto ramp = ramp_for(model_, request);
    if (!ramp) co_return ramp.error();
    if (device_.state().pulses_us[static_cast<std::size_t>(ramp->channel)] == 0)
        co_return make_error("position_unknown", "the servo is limp: move to joint angles or a pose first");
    const auto clear = clear_ramp(*ramp, request);
    if (!clear) co_return clear.error();
    jog_ = std::move(*claimed);
    arm_deadman();
    // A named group: GCC 12 cannot keep a braced temporary alive across co_await.
    std::vector<arm::ServoTarget> group;
    group.push_back(*clear);
    auto sent = co_await device_.move(std::move(group), std::chrono::milliseconds(0));
    if (!sent) {
        jog_.reset();
        deadman_.cancel();
        co_return sent.error();
    }
    co_return Ok{};
}

bool MotionExecutor::keepalive() {
    if (!jog_) return false;
    arm_deadman();
    return true;
}

void MotionExecutor::arm_deadman() {
    deadman_.expires_after(kDeadman);
    deadman_.async_wait([this](boost::system::error_code ec) {
        if (ec || !jog_) return;
        boost::asio::co_spawn(executor_, deadman_expired(), boost::asio::detached);
    });
}

awaitable<void> MotionExecutor::deadman_expired() {
    jog_.reset();
    log::info("jog.deadman", {{"after_ms", static_cast<long long>(kDeadman.count())}});
    if (auto held = co_await device_.hold(); !held)
        log::warn("jog.hold_failed", {{"code", held.error().code}, {"message", held.error().message}});
}

}  // namespace armd::sorting
