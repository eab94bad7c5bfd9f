#include "motion/motion_plan.hpp"

#include <algorithm>
#include <utility>

namespace armd::motion {

arm::ChannelSet MotionStep::channels() const {
    arm::ChannelSet set;
    for (const arm::ServoTarget& t : targets) set.set(static_cast<std::size_t>(t.channel));
    return set;
}

double MotionPlan::duration_s() const {
    double end_s = 0.0;
    for (const MotionStep& s : steps) end_s = std::max(end_s, s.finish_s);
    return end_s;
}

arm::ChannelSet MotionPlan::channels() const {
    arm::ChannelSet set;
    for (const MotionStep& s : steps) set |= s.channels();
    return set;
}

MotionPlan hold_at(const ArmState& state) { return MotionPlan{{}, state}; }

void append(MotionPlan& plan, MotionPlan next) {
    const double offset_s = plan.duration_s();
    const arm::ChannelSet barrier = plan.channels();
    for (MotionStep& s : next.steps) {
        // A step that waited on nothing started the moment next began, which is now the moment
        // plan has finished; later steps of next follow those in issue order.
        if (s.after.none()) s.after = barrier;
        s.start_s += offset_s;
        s.finish_s += offset_s;
        plan.steps.push_back(std::move(s));
    }
    plan.end = next.end;
}

}  // namespace armd::motion
