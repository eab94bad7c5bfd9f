#pragma once
// A program checked before it moves the arm: every step planned from where the previous one left
// the arm, as the run will plan it (step_plan.hpp), against reach, the joints' limits, the table,
// the keep-out zones (every form a plan may run in: keep_out_path.hpp) and the supply's budget.
// The answer is the timeline up to the first step that fails, and that step's reason. Pure.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "motion/channel_pulses.hpp"
#include "motion/keep_out.hpp"
#include "motion/motion_model.hpp"
#include "programs/program.hpp"
#include "sorting/sorting_config.hpp"

namespace armd::programs {

struct CheckStart {
    motion::ArmState state;          // where the arm is; a limp servo's joint taken from the start pose
    motion::ChannelPulses pulses{};  // as commanded now, 0 for a limp servo
};

struct CheckedStep {
    std::string address;
    std::vector<int> pass;
    std::string kind;
    std::string label;
    double start_s = 0.0;
    double duration_s = 0.0;
    bool exact = true;       // false: a wait on the sensor (at most its timeout), a sort cycle (its move to the measure pose), a first move of limp servos
    int peak_ma = 0;
    // The most any servo holds along the step, unloaded, as a share of its rating (the paper's
    // torque table along the path), and which joint that is.
    double torque_share = 0.0;
    int torque_joint = 0;
    std::vector<Eigen::Vector3d> path_m;   // the grip point along the step, in base coordinates
    motion::ArmState end;
};

struct StepFailure {
    std::string address;
    std::vector<int> pass;
    Error error;
};

struct ProgramCheck {
    std::vector<CheckedStep> steps;   // up to and including the failing one
    std::optional<StepFailure> failure;
    double duration_s = 0.0;
    int peak_ma = 0;
    int budget_ma = 0;
    double torque_share = 0.0;   // the most of any step, and its joint
    int torque_joint = 0;
};

ProgramCheck check_program(const motion::MotionModel& model, const sorting::SortingConfig& config,
                           const CheckStart& start, std::span<const FlatStep> steps);

}  // namespace armd::programs
