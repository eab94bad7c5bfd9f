#include "motion/keep_out_path.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "arm/servo_calibration.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/group_timing.hpp"

namespace armd::motion {
namespace {

// The firmware's line holds 68 bytes; four channels with their S stay well inside.
constexpr std::size_t kWaveChannels = 4;
// Boxes the proof of a timing-independent plan may split into before it gives up on it.
constexpr int kBoxBudget = 4000;

Error at_step(Error error, std::size_t step, std::size_t steps) {
    error.message = "group " + std::to_string(step + 1) + " of " + std::to_string(steps) + ": " + error.message;
    return error;
}

// A channel's pulse over a plan: each of its steps ramps it linearly from wherever the previous
// one left it to its target, over the step's planned interval.
class ChannelTimeline {
public:
    struct Ramp {
        double start_s;
        double finish_s;
        double pulse_us;
    };

    explicit ChannelTimeline(double start_us) : start_us_(start_us) {}
    void add(Ramp ramp) { ramps_.push_back(ramp); }

    double at(double t) const {
        double pulse = start_us_;
        for (const auto& r : ramps_) {
            if (t <= r.start_s) break;
            if (t >= r.finish_s) {
                pulse = r.pulse_us;
                continue;
            }
            return pulse + (r.pulse_us - pulse) * (t - r.start_s) / (r.finish_s - r.start_s);
        }
        return pulse;
    }

private:
    double start_us_;
    std::vector<Ramp> ramps_;
};

// Where each channel starts: a limp servo at its first target, which it jumps to.
struct Start {
    BoardPulses pulses{};
    bool joints_move = false;
};

Result<Start> resolve(const arm::ArmConfig& arm, const BoardPulses& board, const MotionPlan& plan) {
    Start start{board, false};
    std::array<bool, arm::kChannelCount> moves{};
    for (const auto& step : plan.steps) {
        for (const auto& t : step.targets) {
            auto& pulse = start.pulses[static_cast<std::size_t>(t.channel)];
            if (pulse == 0) pulse = t.pulse_us;
            moves[static_cast<std::size_t>(t.channel)] = true;
        }
    }
    bool limp = false;
    for (const auto& joint : arm.joints) {
        const auto ch = static_cast<std::size_t>(joint.channel);
        start.joints_move = start.joints_move || moves[ch];
        limp = limp || start.pulses[ch] == 0;
    }
    if (start.joints_move && limp) return make_error("position_unknown", "a servo is limp: the path cannot be checked");
    return start;
}

Result<arm::JointVector> joint_angles(const arm::ArmConfig& arm, const std::vector<ChannelTimeline>& channels, double t) {
    arm::JointVector q;
    for (int j = 0; j < arm::kJointCount; ++j) {
        const auto& joint = arm.joints[static_cast<std::size_t>(j)];
        auto angle = arm::angle_for_pulse(joint.calibration, channels[static_cast<std::size_t>(joint.channel)].at(t));
        if (!angle) return angle.error();
        q[j] = *angle;
    }
    return q;
}

// Clear at every configuration of the box, whatever order and timing the joints take through it:
// the body at its centre is clear by more than any point can move within it. The table is held
// to a tighter bound than the zones, since turning the base changes no height. Split along the
// joint that moves the arm most (for what is not yet proved) until that holds, or the box is as
// small as a sample step.
bool box_clear(const arm::Geometry& g, const KeepOut& k, const std::array<double, arm::kJointCount>& levers,
               const arm::JointVector& lo, const arm::JointVector& hi, int& budget) {
    if (budget-- <= 0) return false;
    std::array<double, arm::kJointCount> reach{};
    double spread = 0.0;
    for (int j = 0; j < arm::kJointCount; ++j) {
        reach[static_cast<std::size_t>(j)] = levers[static_cast<std::size_t>(j)] * (hi[j] - lo[j]) / 2;
        spread += reach[static_cast<std::size_t>(j)];
    }
    const double height_spread = spread - reach[0];
    const Clearance c = clearance(g, k, (lo + hi) / 2, spread);
    const bool zones_clear = c.zones_m >= spread - k.margin_m / 2;
    const bool table_clear = c.table_m >= height_spread - k.margin_m / 2;
    if (zones_clear && table_clear) return true;
    if ((zones_clear ? height_spread : spread) <= k.margin_m / 2) return false;
    const auto first = reach.begin() + (zones_clear ? 1 : 0);
    const int split = static_cast<int>(std::max_element(first, reach.end()) - reach.begin());
    arm::JointVector upper_lo = lo, lower_hi = hi;
    lower_hi[split] = upper_lo[split] = (lo[split] + hi[split]) / 2;
    return box_clear(g, k, levers, lo, lower_hi, budget) && box_clear(g, k, levers, upper_lo, hi, budget);
}

bool can_join(const MotionStep& wave, const MotionStep& step, double wave_start_s) {
    return wave.duration_ms == 0 && step.duration_ms == 0 && step.start_s == wave_start_s &&
           wave.targets.size() + step.targets.size() <= kWaveChannels && (step.after & wave.channels()).none() &&
           (step.channels() & wave.channels()).none();
}

}  // namespace

bool lag_free(const MotionPlan& plan) {
    arm::ChannelSet issued;
    for (const auto& step : plan.steps) {
        if ((issued & ~step.after).any()) return false;
        issued |= step.channels();
    }
    return true;
}

MotionPlan in_waves(const MotionPlan& plan, const BoardPulses& start) {
    MotionPlan waves = hold_at(plan.end);
    BoardPulses pulses = start;
    arm::ChannelSet issued;
    double clock_s = 0.0;
    for (std::size_t i = 0; i < plan.steps.size();) {
        MotionStep wave = plan.steps[i];
        const double planned_start_s = wave.start_s;
        std::size_t next = i + 1;
        for (; next < plan.steps.size() && can_join(wave, plan.steps[next], planned_start_s); ++next)
            wave.targets.insert(wave.targets.end(), plan.steps[next].targets.begin(), plan.steps[next].targets.end());
        int longest_ms = wave.duration_ms;
        for (const auto& t : wave.targets) {
            const int now = pulses[static_cast<std::size_t>(t.channel)];
            if (t.speed_us_per_s > 0 && now != 0) longest_ms = std::max(longest_ms, ramp_ms(t.pulse_us - now, t.speed_us_per_s));
            pulses[static_cast<std::size_t>(t.channel)] = t.pulse_us;
        }
        wave.after = issued;
        wave.start_s = clock_s;
        wave.finish_s = clock_s = clock_s + group_ms(longest_ms) / 1000.0;
        issued |= wave.channels();
        waves.steps.push_back(std::move(wave));
        i = next;
    }
    return waves;
}

// The pose the arm starts from is not checked: only where it goes. Between two breakpoints of the
// channels' ramps the joints move linearly, and the samples there are spaced so that no point
// of the arm moves more than the margin from one to the next (lever_arms): the body, grown by
// the margin at every sample, then keeps at least half the margin clear all the way.
Status check_plan(const arm::ArmConfig& arm, const KeepOut& k, const BoardPulses& board, const MotionPlan& plan) {
    const auto start = resolve(arm, board, plan);
    if (!start) return start.error();
    if (!start->joints_move) return Ok{};
    std::vector<ChannelTimeline> channels;
    for (int pulse : start->pulses) channels.emplace_back(pulse);
    std::vector<double> breaks{0.0};
    for (const auto& step : plan.steps) {
        for (const auto& t : step.targets)
            channels[static_cast<std::size_t>(t.channel)].add({step.start_s, step.finish_s, double(t.pulse_us)});
        breaks.push_back(step.start_s);
        breaks.push_back(step.finish_s);
    }
    std::ranges::sort(breaks);
    const auto step_at = [&](double t) {
        std::size_t step = 0;
        while (step + 1 < plan.steps.size() && plan.steps[step + 1].start_s <= t) ++step;
        return step;
    };
    const auto levers = lever_arms(arm.geometry, k.body);
    auto q0 = joint_angles(arm, channels, 0.0);
    if (!q0) return q0.error();
    for (std::size_t i = 1; i < breaks.size(); ++i) {
        auto q1 = joint_angles(arm, channels, breaks[i]);
        if (!q1) return q1.error();
        double travel = 0.0;
        for (int j = 0; j < arm::kJointCount; ++j)
            travel += levers[static_cast<std::size_t>(j)] * std::abs((*q1)[j] - (*q0)[j]);
        const int samples = std::max(1, static_cast<int>(std::ceil(travel / k.margin_m)));
        for (int s = 1; s <= samples; ++s) {
            const double f = double(s) / samples;
            if (auto clear = check_pose(arm.geometry, k, *q0 + f * (*q1 - *q0)); !clear)
                return at_step(clear.error(), step_at(breaks[i - 1] + f * (breaks[i] - breaks[i - 1])), plan.steps.size());
        }
        q0 = std::move(q1);
    }
    return Ok{};
}

Result<MotionPlan> guard_plan(const arm::ArmConfig& arm, const KeepOut& k, const BoardPulses& board, MotionPlan plan) {
    const auto start = resolve(arm, board, plan);
    if (!start) return start.error();
    if (!start->joints_move) return plan;
    if (lag_free(plan)) {
        if (auto clear = check_plan(arm, k, board, plan); !clear) return clear.error();
        return plan;
    }
    arm::JointVector lo = commanded_angles(arm, start->pulses), hi = lo;
    BoardPulses pulses = start->pulses;
    for (const auto& step : plan.steps) {
        for (const auto& t : step.targets) pulses[static_cast<std::size_t>(t.channel)] = t.pulse_us;
        const arm::JointVector q = commanded_angles(arm, pulses);
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    int budget = kBoxBudget;
    if (box_clear(arm.geometry, k, lever_arms(arm.geometry, k.body), lo, hi, budget)) return plan;
    MotionPlan waves = in_waves(plan, start->pulses);
    if (auto clear = check_plan(arm, k, board, waves); !clear) return clear.error();
    return waves;
}

}  // namespace armd::motion
