#pragma once
// Executes a motion plan on the device as motion_plan.hpp prescribes: steps in order, each issued
// once the channels it waits on have finished, "finished" meaning a status report received after
// the channel's last command shows it still. Driven by the device's events only, never by a
// clock: a slower or faster arm just takes longer or shorter.
#include <boost/asio/awaitable.hpp>
#include <vector>

#include "common/result.hpp"
#include "device/device.hpp"
#include "motion/motion_plan.hpp"
#include "sorting/cancel_token.hpp"

namespace armd::sorting {

// What the sensor saw while the plan ran, for the stuck-sensor watch.
struct PlanReport {
    std::vector<int> ir_raw;
};

// Error codes: those of Device::move, "link_down" (the link left ready, or dropped and came back
// during the plan), "board_reset" (the board restarted during it), "stopped" (the firmware
// went to Estop or Alarm), the token's cancel (its code and message), "timeout" (the plan took
// far longer than planned: a servo or the link is failing). The motion executor is its one
// caller: jobs and the operator's moves go through it.
boost::asio::awaitable<Result<PlanReport>> run_plan(device::Device& device, CancelToken& token,
                                                    const motion::MotionPlan& plan);

// Between plans: an error if the link is down or the firmware stopped, else nothing.
std::optional<Error> device_fault(const device::DeviceState& state);

}  // namespace armd::sorting
