#pragma once
// The operator's own moves, outside any job: joint-space moves through the power-aware planner,
// Cartesian plans, and the continuous jog with its dead-man. One manual move at a time; none
// while a job runs. Servos the board has never been told a pulse for (limp after power-up) go
// to their target one by one before the planned move, as a job's first move does, because the
// planner needs to know where every servo starts.
#include <boost/asio/awaitable.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <memory>

#include "common/result.hpp"
#include "motion/arm_state.hpp"
#include "motion/motion_plan.hpp"
#include "routes/domain.hpp"
#include "sorting/job_signal.hpp"

namespace armd::routes {

struct ContinuousJogRequest {
    int joint = 0;             // chain order; kJointCount is the gripper
    int direction = 1;         // +1 towards the joint's max (the gripper's open), -1 the other way
    double speed_deg_s = 20;   // the gripper's horn degrees
};

class ManualMotion {
public:
    static constexpr std::chrono::milliseconds kDeadman{300};

    explicit ManualMotion(Domain& domain);

    // Where the arm is; error "position_unknown" while a servo is limp.
    Result<motion::ArmState> current() const;
    // Errors: "job_running", "motion_running" (409), the planner's and the plan runner's.
    boost::asio::awaitable<Status> move_to(motion::ArmState target);
    boost::asio::awaitable<Status> run(motion::MotionPlan plan);
    // The gripper alone, whether or not the joints' positions are known.
    boost::asio::awaitable<Status> move_gripper(double width_m);

    // Ramps one channel towards its limit until stop() or until no keepalive came for kDeadman.
    boost::asio::awaitable<Status> start_continuous(ContinuousJogRequest request);
    // False when no continuous jog runs.
    bool keepalive();
    bool continuous_active() const { return continuous_; }
    // Ends any manual motion: the running plan is aborted and every servo holds where it is.
    boost::asio::awaitable<Status> stop();
    // Forgets the running plan (an emergency stop already halted the board).
    void abort(const Error& why);

private:
    Status may_move() const;
    void arm_deadman();
    boost::asio::awaitable<void> deadman_expired();

    Domain& d_;
    std::shared_ptr<sorting::JobSignal> signal_;
    boost::asio::steady_timer deadman_;
    bool continuous_ = false;
};

}  // namespace armd::routes
