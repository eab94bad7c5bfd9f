#include "motion/joint_move.hpp"

#include <vector>

#include "motion/channel_pulses.hpp"
#include "motion/group_timing.hpp"

namespace armd::motion {

namespace {

std::vector<ServoJob> servo_jobs(const MotionModel& model, const ChannelPulses& from,
                                 const ChannelPulses& to) {
    std::vector<ServoJob> jobs;
    for (int ch = 0; ch < arm::kChannelCount; ++ch) {
        const auto i = static_cast<std::size_t>(ch);
        if (from[i] == to[i]) continue;
        const ChannelLimits& limits = model.channels[i];
        jobs.push_back({ch, group_ms(ramp_ms(to[i] - from[i], limits.speed_us_per_s)),
                        limits.current_ma});
    }
    return jobs;
}

// What has stopped by the time a job starts: those are the channels its step waits on.
arm::ChannelSet finished_by(const Schedule& schedule, int t_ms) {
    arm::ChannelSet done;
    for (const ScheduledJob& j : schedule) {
        if (j.finish_ms() <= t_ms) done.set(static_cast<std::size_t>(j.job.channel));
    }
    return done;
}

MotionStep servo_step(const MotionModel& model, const ChannelPulses& to, const Schedule& schedule,
                      const ScheduledJob& j) {
    const auto ch = static_cast<std::size_t>(j.job.channel);
    MotionStep step;
    step.targets.push_back({j.job.channel, to[ch], model.channels[ch].speed_us_per_s});
    step.after = finished_by(schedule, j.start_ms);
    step.start_s = j.start_ms / 1000.0;
    step.finish_s = j.finish_ms() / 1000.0;
    return step;
}

}  // namespace

Result<MotionPlan> plan_joint_move(const MotionModel& model, const ArmState& from,
                                   const ArmState& to, Strategy strategy) {
    const auto from_us = channel_pulses(model.arm, from);
    if (!from_us.ok()) return from_us.error();
    const auto to_us = channel_pulses(model.arm, to);
    if (!to_us.ok()) return to_us.error();

    const std::vector<ServoJob> jobs = servo_jobs(model, from_us.value(), to_us.value());
    const auto schedule = schedule_jobs(jobs, model.budget_ma, strategy);
    if (!schedule.ok()) return schedule.error();

    MotionPlan plan = hold_at(to);
    for (const ScheduledJob& j : schedule.value()) {
        plan.steps.push_back(servo_step(model, to_us.value(), schedule.value(), j));
    }
    return plan;
}

Result<MotionPlan> first_moves(const arm::ArmConfig& arm, const ChannelPulses& now, const ArmState& target) {
    const auto pulses = channel_pulses(arm, target);
    if (!pulses) return pulses.error();
    MotionPlan plan;
    plan.end = target;
    int previous = -1;
    for (int ch = 0; ch < arm::kChannelCount; ++ch) {
        if (now[static_cast<std::size_t>(ch)] != 0) continue;
        MotionStep step;
        step.targets.push_back({ch, (*pulses)[static_cast<std::size_t>(ch)], 0});
        if (previous >= 0) step.after.set(static_cast<std::size_t>(previous));
        plan.steps.push_back(step);
        previous = ch;
    }
    return plan;
}

}  // namespace armd::motion
