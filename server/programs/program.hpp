#pragma once
// A program as users write it by hand and keep in git (docs/programs.md): a name, a description
// and steps, each step an object with one key naming its kind. Parsed into values here, once; the
// check and the run read only these. Repeats are expanded by flatten() into the steps as they
// execute, each with its address ("3.2") and the passes of the repeats around it.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arm/joint.hpp"
#include "arm/pose.hpp"
#include "common/result.hpp"
#include "sorting/sort_mode.hpp"

namespace armd::programs {

struct MoveJoints {
    arm::JointVector q = arm::JointVector::Zero();
    std::optional<double> gripper_width_m;   // none: as it is
};
struct MovePose {
    arm::Pose pose;
    bool line = false;   // a straight line of the grip point; else joint-interpolated
};
struct GripperStep {
    enum class Action { open, close, width } action = Action::open;
    double width_m = 0.0;   // Action::width
};
struct Wait {
    double duration_s = 0.0;
};
struct WaitIr {
    bool below = true;        // until the reading is below distance_m; else above it
    double distance_m = 0.0;
    double timeout_s = 0.0;   // the run fails with "ir_timeout" after it
};
struct SortCycleStep {
    sorting::SortMode mode = sorting::SortMode::bucket;
    double until_empty_s = 3.0;   // no object: the step ends once the area stayed empty this long
};
struct Speed {
    double fraction = 1.0;   // of the servos' speed caps, for every later move
};
struct Step;
struct Repeat {
    int times = 1;
    std::vector<Step> steps;
};

struct Step {
    std::variant<MoveJoints, MovePose, GripperStep, Wait, WaitIr, Repeat, SortCycleStep, Speed> action;
    std::string label;
};

struct Program {
    std::string name;
    std::string description;
    std::vector<Step> steps;
};

// The file's key for each kind: "move_joints", "move_pose", "gripper", "wait", "wait_ir",
// "repeat", "sort_cycle", "speed".
std::string_view kind_name(const Step& step);

inline constexpr std::size_t kMaxExecutedSteps = 10000;

// Error "invalid_program" with `field` the path of what is wrong ("steps[2].move_pose.x_mm"):
// an unknown or missing member, a wrong type, a value out of range, more than kMaxExecutedSteps
// steps once repeats are expanded. `name` is the program's (a file's own "name", if it has one,
// must equal it).
Result<Program> parse_program(const nlohmann::json& document, std::string_view name);
// Error "invalid_program": names are 1-64 characters of letters, digits, '_', '-' and '.'.
Status validate_name(std::string_view name);
// The steps as the file holds them; parse_program(program_json(p)) gives p back.
nlohmann::ordered_json steps_json(const std::vector<Step>& steps);
nlohmann::ordered_json program_json(const Program& program);

struct FlatStep {
    const Step* step = nullptr;
    std::string address;      // "3", "3.2"
    std::vector<int> pass;    // 1-based, one per enclosing repeat
};

// The steps in the order they execute, repeats unrolled. The program must outlive them.
std::vector<FlatStep> flatten(const Program& program);

}  // namespace armd::programs
