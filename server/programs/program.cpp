#include "programs/program.hpp"

#include <cmath>
#include <set>

#include "common/units.hpp"

namespace armd::programs {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

Error invalid(const std::string& path, const std::string& problem) {
    return make_field_error("invalid_program", path, path + ": " + problem);
}

// One JSON object of the document at `path`: its members read by name, every member it has
// that nothing read refused by finish(), so a misspelt field is an error rather than ignored.
class Members {
public:
    Members(const json& value, std::string path) : value_(value), path_(std::move(path)) {}

    Status is_object() const { return value_.is_object() ? Status{Ok{}} : Status{invalid(path_, "must be an object")}; }
    std::string path(std::string_view member) const { return path_ + "." + std::string(member); }
    const json* find(std::string_view member) {
        read_.insert(std::string(member));
        const auto it = value_.find(member);
        return it == value_.end() || it->is_null() ? nullptr : &*it;
    }
    Result<double> number(std::string_view member, double low, double high) {
        const json* v = find(member);
        if (!v) return invalid(path(member), "is required");
        return in_range(*v, path(member), low, high);
    }
    Result<std::optional<double>> optional_number(std::string_view member, double low, double high) {
        const json* v = find(member);
        if (!v) return std::optional<double>{};
        auto n = in_range(*v, path(member), low, high);
        if (!n) return n.error();
        return std::optional<double>(*n);
    }
    Status finish() const {
        for (const auto& [member, _] : value_.items()) {
            if (!read_.contains(member)) return invalid(path(member), "is not a field here");
        }
        return Ok{};
    }

    static Result<double> in_range(const json& v, const std::string& at, double low, double high) {
        if (!v.is_number() || !std::isfinite(v.get<double>())) return invalid(at, "must be a finite number");
        const double n = v.get<double>();
        if (n < low || n > high) return invalid(at, "must be between " + json(low).dump() + " and " + json(high).dump());
        return n;
    }

private:
    const json& value_;
    std::string path_;
    std::set<std::string, std::less<>> read_;
};

constexpr double kFar = 1e6;   // mm or deg: no bound but finiteness

Result<Step> parse_step(const json& value, const std::string& path, std::size_t& executed, std::size_t multiplier);

Result<std::vector<Step>> parse_steps(const json& value, const std::string& path, std::size_t& executed,
                                      std::size_t multiplier) {
    if (!value.is_array()) return invalid(path, "must be an array of steps");
    std::vector<Step> steps;
    for (std::size_t i = 0; i < value.size(); ++i) {
        auto step = parse_step(value[i], path + "[" + std::to_string(i) + "]", executed, multiplier);
        if (!step) return step.error();
        steps.push_back(std::move(*step));
    }
    return steps;
}

Result<MoveJoints> parse_move_joints(Members& m) {
    MoveJoints move;
    const json* angles = m.find("angles_deg");
    if (!angles || !angles->is_array() || angles->size() != arm::kJointCount)
        return invalid(m.path("angles_deg"), "must be 5 numbers: base, shoulder, elbow, wrist, wrist_rotate (deg)");
    for (int i = 0; i < arm::kJointCount; ++i) {
        auto a = Members::in_range((*angles)[static_cast<std::size_t>(i)], m.path("angles_deg") + "[" + std::to_string(i) + "]",
                                   -360, 360);
        if (!a) return a.error();
        move.q[i] = *a * kDeg;
    }
    auto gripper = m.optional_number("gripper_mm", 0, 200);
    if (!gripper) return gripper.error();
    if (*gripper) move.gripper_width_m = **gripper / 1000;
    return move;
}

Result<MovePose> parse_move_pose(Members& m) {
    MovePose move;
    double mm[3];
    const char* names[3] = {"x_mm", "y_mm", "z_mm"};
    for (int i = 0; i < 3; ++i) {
        auto v = m.number(names[i], -kFar, kFar);
        if (!v) return v.error();
        mm[i] = *v;
    }
    move.pose.position_m = Eigen::Vector3d(mm[0], mm[1], mm[2]) / 1000;
    auto pitch = m.number("pitch_deg", -360, 360);
    if (!pitch) return pitch.error();
    auto roll = m.optional_number("roll_deg", -360, 360);
    if (!roll) return roll.error();
    move.pose.pitch_rad = *pitch * kDeg;
    move.pose.roll_rad = roll->value_or(0) * kDeg;
    if (const json* path = m.find("path")) {
        if (*path != "joint" && *path != "line") return invalid(m.path("path"), "must be \"joint\" or \"line\"");
        move.line = *path == "line";
    }
    return move;
}

Result<GripperStep> parse_gripper(Members& m) {
    const json* action = m.find("action");
    auto opening = m.optional_number("opening_mm", 0, 200);
    if (!opening) return opening.error();
    if ((action != nullptr) == opening->has_value())
        return invalid(m.path("action"), "give exactly one of action (open, close) and opening_mm");
    if (*opening) return GripperStep{GripperStep::Action::width, **opening / 1000};
    if (*action != "open" && *action != "close") return invalid(m.path("action"), "must be \"open\" or \"close\"");
    return GripperStep{*action == "open" ? GripperStep::Action::open : GripperStep::Action::close, 0.0};
}

Result<Wait> parse_wait(Members& m) {
    auto s = m.number("duration_s", 0.001, 3600);
    if (!s) return s.error();
    return Wait{*s};
}

Result<WaitIr> parse_wait_ir(Members& m) {
    auto below = m.optional_number("below_mm", 1, 2000);
    if (!below) return below.error();
    auto above = m.optional_number("above_mm", 1, 2000);
    if (!above) return above.error();
    if (below->has_value() == above->has_value())
        return invalid(m.path("below_mm"), "give exactly one of below_mm and above_mm");
    auto timeout = m.number("timeout_s", 0.001, 3600);
    if (!timeout) return timeout.error();
    return WaitIr{below->has_value(), below->value_or(above->value_or(0)) / 1000, *timeout};
}

Result<SortCycleStep> parse_sort_cycle(Members& m) {
    auto mode = m.number("mode", 1, 3);
    if (!mode) return mode.error();
    if (*mode != std::floor(*mode)) return invalid(m.path("mode"), "must be 1, 2 or 3");
    auto until = m.optional_number("until_empty_s", 0.1, 600);
    if (!until) return until.error();
    return SortCycleStep{*sorting::sort_mode_from_int(static_cast<int>(*mode)), until->value_or(3.0)};
}

Result<Speed> parse_speed(Members& m) {
    auto percent = m.number("percent", 1, 100);
    if (!percent) return percent.error();
    return Speed{*percent / 100};
}

Result<Repeat> parse_repeat(Members& m, std::size_t& executed, std::size_t multiplier) {
    auto times = m.number("times", 1, 1000);
    if (!times) return times.error();
    if (*times != std::floor(*times)) return invalid(m.path("times"), "must be a whole number");
    const json* body = m.find("steps");
    if (!body || !body->is_array() || body->empty()) return invalid(m.path("steps"), "must be a non-empty array of steps");
    auto steps = parse_steps(*body, m.path("steps"), executed, multiplier * static_cast<std::size_t>(*times));
    if (!steps) return steps.error();
    return Repeat{static_cast<int>(*times), std::move(*steps)};
}

constexpr std::string_view kKinds[] = {"move_joints", "move_pose", "gripper", "wait", "wait_ir", "repeat", "sort_cycle", "speed"};

std::string kinds_text() {
    std::string out;
    for (const auto kind : kKinds) out += (out.empty() ? "" : ", ") + std::string(kind);
    return out;
}

// The step's one kind key, or an error naming what is wrong with its members.
Result<std::string> step_kind(const json& value, const std::string& path) {
    std::optional<std::string> kind;
    for (const auto& [member, _] : value.items()) {
        if (member == "label") continue;
        bool known = false;
        for (const auto k : kKinds) known = known || member == k;
        if (!known) return invalid(path + "." + member, "is not a step kind (" + kinds_text() + ") nor label");
        if (kind) return invalid(path, "has two kinds, " + *kind + " and " + member + ": one step, one kind");
        kind = member;
    }
    if (!kind) return invalid(path, "needs one of " + kinds_text());
    return *kind;
}

template <typename T>
Result<decltype(Step::action)> as_action(Result<T> parsed) {
    if (!parsed) return parsed.error();
    return decltype(Step::action){std::move(*parsed)};
}

Result<decltype(Step::action)> parse_action(const std::string& kind, Members& m, std::size_t& executed,
                                            std::size_t multiplier) {
    if (kind == "move_joints") return as_action(parse_move_joints(m));
    if (kind == "move_pose") return as_action(parse_move_pose(m));
    if (kind == "gripper") return as_action(parse_gripper(m));
    if (kind == "wait") return as_action(parse_wait(m));
    if (kind == "wait_ir") return as_action(parse_wait_ir(m));
    if (kind == "repeat") return as_action(parse_repeat(m, executed, multiplier));
    if (kind == "sort_cycle") return as_action(parse_sort_cycle(m));
    return as_action(parse_speed(m));
}

Result<Step> parse_step(const json& value, const std::string& path, std::size_t& executed, std::size_t multiplier) {
    if (!value.is_object()) return invalid(path, "must be an object with one step kind");
    auto kind = step_kind(value, path);
    if (!kind) return kind.error();
    Step step;
    if (const auto label = value.find("label"); label != value.end()) {
        if (!label->is_string()) return invalid(path + ".label", "must be a string");
        step.label = label->get<std::string>();
    }
    Members members(value.at(*kind), path + "." + *kind);
    if (auto object = members.is_object(); !object) return object.error();
    auto action = parse_action(*kind, members, executed, multiplier);
    if (!action) return action.error();
    if (auto unknown = members.finish(); !unknown) return unknown.error();
    step.action = std::move(*action);
    if (!std::holds_alternative<Repeat>(step.action)) executed += multiplier;
    if (executed > kMaxExecutedSteps)
        return invalid(path, "the program runs more than " + std::to_string(kMaxExecutedSteps) + " steps once its repeats are unrolled");
    return step;
}

double rounded(double value) { return std::round(value * 1e6) / 1e6; }

ordered_json action_json(const MoveJoints& a) {
    ordered_json angles = ordered_json::array();
    for (int i = 0; i < arm::kJointCount; ++i) angles.push_back(rounded(a.q[i] / kDeg));
    ordered_json out = {{"angles_deg", angles}};
    if (a.gripper_width_m) out["gripper_mm"] = rounded(*a.gripper_width_m * 1000);
    return out;
}
ordered_json action_json(const MovePose& a) {
    const Eigen::Vector3d mm = a.pose.position_m * 1000;
    return {{"x_mm", rounded(mm.x())}, {"y_mm", rounded(mm.y())}, {"z_mm", rounded(mm.z())},
            {"pitch_deg", rounded(a.pose.pitch_rad / kDeg)}, {"roll_deg", rounded(a.pose.roll_rad / kDeg)},
            {"path", a.line ? "line" : "joint"}};
}
ordered_json action_json(const GripperStep& a) {
    if (a.action == GripperStep::Action::width) return {{"opening_mm", rounded(a.width_m * 1000)}};
    return {{"action", a.action == GripperStep::Action::open ? "open" : "close"}};
}
ordered_json action_json(const Wait& a) { return {{"duration_s", a.duration_s}}; }
ordered_json action_json(const WaitIr& a) {
    return {{a.below ? "below_mm" : "above_mm", rounded(a.distance_m * 1000)}, {"timeout_s", a.timeout_s}};
}
ordered_json action_json(const Repeat& a) { return {{"times", a.times}, {"steps", steps_json(a.steps)}}; }
ordered_json action_json(const SortCycleStep& a) {
    return {{"mode", sorting::to_int(a.mode)}, {"until_empty_s", a.until_empty_s}};
}
ordered_json action_json(const Speed& a) { return {{"percent", rounded(a.fraction * 100)}}; }

void flatten_into(const std::vector<Step>& steps, const std::string& prefix, std::vector<int>& pass,
                  std::vector<FlatStep>& out) {
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const std::string address = prefix + std::to_string(i + 1);
        if (const auto* repeat = std::get_if<Repeat>(&steps[i].action)) {
            for (int n = 1; n <= repeat->times; ++n) {
                pass.push_back(n);
                flatten_into(repeat->steps, address + ".", pass, out);
                pass.pop_back();
            }
        } else {
            out.push_back({&steps[i], address, pass});
        }
    }
}

}  // namespace

std::string_view kind_name(const Step& step) { return kKinds[step.action.index()]; }

Status validate_name(std::string_view name) {
    const bool ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok) return invalid("name", "'" + std::string(name) + "' must be 1 to 64 letters, digits, '_', '-' or '.'");
    return Ok{};
}

Result<Program> parse_program(const json& document, std::string_view name) {
    if (!document.is_object()) return invalid("program", "must be a JSON object with steps");
    if (auto valid = validate_name(name); !valid) return valid.error();
    Members m(document, "");
    Program program;
    program.name = std::string(name);
    if (const json* own = m.find("name"); own && *own != name)
        return invalid("name", "the document names '" + own->dump() + "', not '" + std::string(name) + "'");
    if (const json* description = m.find("description")) {
        if (!description->is_string()) return invalid("description", "must be a string");
        program.description = description->get<std::string>();
    }
    const json* steps = m.find("steps");
    if (!steps) return invalid("steps", "is required");
    std::size_t executed = 0;
    auto parsed = parse_steps(*steps, "steps", executed, 1);
    if (!parsed) return parsed.error();
    program.steps = std::move(*parsed);
    for (const auto& [member, _] : document.items()) {
        if (member != "name" && member != "description" && member != "steps")
            return invalid(member, "is not a field of a program (name, description, steps)");
    }
    return program;
}

ordered_json steps_json(const std::vector<Step>& steps) {
    ordered_json out = ordered_json::array();
    for (const auto& step : steps) {
        ordered_json item;
        item[std::string(kind_name(step))] = std::visit([](const auto& a) { return action_json(a); }, step.action);
        if (!step.label.empty()) item["label"] = step.label;
        out.push_back(std::move(item));
    }
    return out;
}

ordered_json program_json(const Program& program) {
    return {{"name", program.name}, {"description", program.description}, {"steps", steps_json(program.steps)}};
}

std::vector<FlatStep> flatten(const Program& program) {
    std::vector<FlatStep> out;
    std::vector<int> pass;
    flatten_into(program.steps, "", pass, out);
    return out;
}

}  // namespace armd::programs
