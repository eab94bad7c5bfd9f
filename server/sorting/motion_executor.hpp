#pragma once
// The one way the arm moves, for jobs and the operator alike: where the arm is (from the device's
// state), the first moves of servos that are limp, running a plan and cancelling it, and the
// continuous jog with its dead-man. One motion at a time: a job (or the baseline calibration)
// claims the arm for its whole life and nothing else moves it meanwhile; an operator's move or
// jog claims it until it ends.
#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/awaitable.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <memory>
#include <optional>

#include "arm/pose.hpp"
#include "common/result.hpp"
#include "device/device.hpp"
#include "motion/arm_state.hpp"
#include "motion/channel_pulses.hpp"
#include "motion/keep_out.hpp"
#include "motion/keep_out_path.hpp"
#include "motion/motion_model.hpp"
#include "motion/motion_plan.hpp"
#include "sorting/cancel_token.hpp"
#include "sorting/plan_runner.hpp"

namespace armd::sorting {

struct ContinuousJogRequest {
    int joint = 0;             // chain order; kJointCount is the gripper
    int direction = 1;         // +1 towards the joint's max (the gripper's open), -1 the other way
    double speed_deg_s = 20;   // the gripper's horn degrees
};

// The right to move the arm. The executor is free again once the last copy is gone.
struct MotionClaim {
    enum class Holder { job, operator_motion };

    MotionClaim(Holder h, boost::asio::any_io_executor executor) : holder(h), token(std::move(executor)) {}

    Holder holder;
    CancelToken token;
};

class MotionExecutor {
public:
    static constexpr std::chrono::milliseconds kDeadman{300};

    MotionExecutor(boost::asio::any_io_executor executor, device::Device& device, motion::MotionModel model,
                   motion::KeepOut keep_out);
    MotionExecutor(const MotionExecutor&) = delete;
    MotionExecutor& operator=(const MotionExecutor&) = delete;

    // The arm for a job, for as long as the claim is kept. Error codes: "job_running",
    // "motion_running" (an operator's move or jog runs: 409).
    Result<std::shared_ptr<MotionClaim>> claim_for_job();

    // A new calibration, for every move planned from now on. Error codes: "job_running",
    // "motion_running" (409): a move planned through the old one is still running.
    Status set_model(motion::MotionModel model);

    // Where no part of the arm may go, for every plan and jog from now on. Error codes:
    // "job_running", "motion_running" (409), validate_keep_out's, "zone_occupied" (409: the arm,
    // where it stands, is inside a zone or too near the table).
    Status set_keep_out(motion::KeepOut keep_out);
    const motion::KeepOut& keep_out() const { return keep_out_; }
    // The planned peak draw of the plan running now, or of the last one (mA); none yet.
    std::optional<int> planned_peak_ma() const { return planned_peak_ma_; }

    // Where the arm is; error "position_unknown" while a servo is limp.
    Result<motion::ArmState> current() const;
    // The pulses last commanded, by channel; 0 for a limp servo.
    motion::ChannelPulses pulses() const;
    // Where the arm is, with what is not known (a limp servo) taken from `fallback`.
    motion::ArmState known_or(const motion::ArmState& fallback) const;

    // Under a claim: a plan, run as plan_runner.hpp prescribes; what the sensor saw meanwhile.
    // Every plan is checked against the keep-out zones first (keep_out_path.hpp), and may run
    // regrouped for it: error "keep_out", nothing sent.
    boost::asio::awaitable<Result<PlanReport>> run(MotionClaim& claim, const motion::MotionPlan& plan);
    // Every limp servo to its place in `target` (motion::first_moves).
    Result<motion::MotionPlan> first_moves(const motion::ArmState& target) const;

    // The operator's motions, each claiming the arm until it ends. Error codes: "job_running",
    // "motion_running" (409), the device's faults, the planner's and the plan runner's.
    boost::asio::awaitable<Status> move_to(motion::ArmState target);
    boost::asio::awaitable<Status> run(motion::MotionPlan plan);
    // The grip point along a straight line from where it is to `target`.
    boost::asio::awaitable<Status> move_straight(arm::Pose target);
    // The gripper alone, whether or not the joints' positions are known.
    boost::asio::awaitable<Status> move_gripper(double width_m);

    // Ramps one channel towards its limit until stop() or until no keepalive came for kDeadman.
    boost::asio::awaitable<Status> start_continuous(ContinuousJogRequest request);
    // False when no continuous jog runs.
    bool keepalive();
    bool continuous_active() const { return jog_ != nullptr; }

    // Ends the operator's motion: cancelled, and every servo holds where it is. Error code
    // "job_running" while a job holds the arm: the job's own stop and abort end it.
    boost::asio::awaitable<Status> stop();
    // Cancels whatever motion runs, a job's too, without a command: an emergency stop or a lost
    // link already halted the board.
    void cancel(const Error& why);

private:
    Result<std::shared_ptr<MotionClaim>> claim(MotionClaim::Holder holder);
    // The plan in the form that keeps clear of the zones however the link times it (guard_plan),
    // its planned peak noted for the supply's figures.
    Result<motion::MotionPlan> guarded_to_run(motion::MotionPlan plan);
    Result<arm::ServoTarget> clear_ramp(arm::ServoTarget ramp, const ContinuousJogRequest& request) const;
    boost::asio::awaitable<Status> run_claimed(std::shared_ptr<MotionClaim> claim, motion::MotionPlan plan);
    void arm_deadman();
    boost::asio::awaitable<void> deadman_expired();

    boost::asio::any_io_executor executor_;
    device::Device& device_;
    motion::MotionModel model_;
    motion::KeepOut keep_out_;
    std::optional<int> planned_peak_ma_;
    std::weak_ptr<MotionClaim> current_;
    std::shared_ptr<MotionClaim> jog_;  // held while a continuous jog runs
    boost::asio::steady_timer deadman_;
};

}  // namespace armd::sorting
