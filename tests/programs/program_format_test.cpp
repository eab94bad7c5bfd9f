// The program file as users write it: every kind parsed, what is wrong named by its path, the
// file written back as it was read, and repeats unrolled with their addresses.
#include <gtest/gtest.h>

#include "common/units.hpp"
#include "programs/program.hpp"

namespace armd::programs {
namespace {

using nlohmann::json;

const json kEveryKind = json::parse(R"({
  "name": "demo",
  "description": "every kind once",
  "steps": [
    {"move_joints": {"angles_deg": [0, 60, -60, -45, 0], "gripper_mm": 30}, "label": "over the area"},
    {"move_pose": {"x_mm": 200, "y_mm": 0, "z_mm": 120, "pitch_deg": -90, "path": "line"}},
    {"gripper": {"action": "close"}},
    {"gripper": {"opening_mm": 20}},
    {"wait": {"duration_s": 1.5}},
    {"wait_ir": {"below_mm": 100, "timeout_s": 10}},
    {"repeat": {"times": 2, "steps": [{"wait": {"duration_s": 0.2}}, {"speed": {"percent": 50}}]}},
    {"sort_cycle": {"mode": 2}}
  ]})");

Error refusal(const json& document) {
    auto parsed = parse_program(document, "demo");
    EXPECT_FALSE(parsed.ok());
    return parsed ? Error{} : parsed.error();
}

json with_step(const json& step) { return {{"steps", json::array({step})}}; }

TEST(ProgramFormat, EveryKindParsesIntoItsValues) {
    const auto program = parse_program(kEveryKind, "demo");
    ASSERT_TRUE(program.ok()) << program.error().message;
    ASSERT_EQ(program->steps.size(), 8u);
    const auto& joints = std::get<MoveJoints>(program->steps[0].action);
    EXPECT_NEAR(joints.q[1], 60 * kDeg, 1e-12);
    EXPECT_NEAR(*joints.gripper_width_m, 0.030, 1e-12);
    EXPECT_EQ(program->steps[0].label, "over the area");
    const auto& pose = std::get<MovePose>(program->steps[1].action);
    EXPECT_TRUE(pose.line);
    EXPECT_NEAR(pose.pose.position_m.x(), 0.200, 1e-12);
    EXPECT_EQ(std::get<GripperStep>(program->steps[2].action).action, GripperStep::Action::close);
    EXPECT_NEAR(std::get<GripperStep>(program->steps[3].action).width_m, 0.020, 1e-12);
    const auto& ir = std::get<WaitIr>(program->steps[5].action);
    EXPECT_TRUE(ir.below);
    EXPECT_NEAR(ir.distance_m, 0.100, 1e-12);
    EXPECT_EQ(std::get<Repeat>(program->steps[6].action).times, 2);
    EXPECT_EQ(std::get<SortCycleStep>(program->steps[7].action).mode, sorting::SortMode::by_bucket);
}

TEST(ProgramFormat, TheFileWrittenBackReadsAsTheSameProgram) {
    const auto program = parse_program(kEveryKind, "demo");
    ASSERT_TRUE(program.ok());
    const json written = json::parse(program_json(*program).dump());
    const auto again = parse_program(written, "demo");
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(program_json(*again), program_json(*program));
    EXPECT_EQ(written["steps"][0]["label"], "over the area");
    EXPECT_EQ(written["steps"][1]["move_pose"]["path"], "line");
}

TEST(ProgramFormat, WhatIsWrongIsNamedByItsPath) {
    EXPECT_EQ(refusal(with_step({{"move_pose", {{"x_mm", 1}}}})).field, "steps[0].move_pose.y_mm");
    EXPECT_EQ(refusal(with_step({{"move_joints", {{"angles_deg", {0, 1, 2}}}}})).field, "steps[0].move_joints.angles_deg");
    EXPECT_EQ(refusal(with_step({{"move_joints", {{"angles_deg", {0, 90, -90, 0, 0}}, {"gripper", 3}}}})).field,
              "steps[0].move_joints.gripper");
    EXPECT_EQ(refusal(with_step({{"wiat", {{"duration_s", 1}}}})).field, "steps[0].wiat");
    EXPECT_EQ(refusal(with_step({{"wait", {{"duration_s", 1}}}, {"speed", {{"percent", 5}}}})).field, "steps[0]");
    EXPECT_EQ(refusal(with_step({{"gripper", {{"action", "open"}, {"opening_mm", 3}}}})).field, "steps[0].gripper.action");
    EXPECT_EQ(refusal(with_step({{"speed", {{"percent", 150}}}})).field, "steps[0].speed.percent");
    EXPECT_EQ(refusal(with_step({{"sort_cycle", {{"mode", 4}}}})).field, "steps[0].sort_cycle.mode");
    EXPECT_EQ(refusal(with_step({{"wait_ir", {{"below_mm", 100}}}})).field, "steps[0].wait_ir.timeout_s");
    EXPECT_EQ(refusal(with_step({{"repeat", {{"times", 2}, {"steps", json::array({{{"wait", {{"duration_s", -1}}}}})}}}})).field,
              "steps[0].repeat.steps[0].wait.duration_s");
    EXPECT_EQ(refusal({{"steps", json::array()}, {"colour", "red"}}).field, "colour");
    EXPECT_EQ(refusal({{"name", "other"}, {"steps", json::array()}}).field, "name");
    const auto error = refusal(with_step({{"move_pose", {{"x_mm", "far"}}}}));
    EXPECT_EQ(error.code, "invalid_program");
    EXPECT_NE(error.message.find("steps[0].move_pose.x_mm"), std::string::npos) << error.message;
}

TEST(ProgramFormat, NamesAreShortPlainWords) {
    EXPECT_TRUE(validate_name("pick-3.v2_a").ok());
    EXPECT_FALSE(validate_name("").ok());
    EXPECT_FALSE(validate_name("../etc").ok());
    EXPECT_FALSE(validate_name(std::string(65, 'a')).ok());
}

TEST(ProgramFormat, RepeatsUnrollWithTheirAddressesAndPasses) {
    const json nested = {{"steps", json::parse(R"([
        {"wait": {"duration_s": 1}},
        {"repeat": {"times": 2, "steps": [
            {"wait": {"duration_s": 1}},
            {"repeat": {"times": 2, "steps": [{"speed": {"percent": 10}}]}}]}}])")}};
    const auto program = parse_program(nested, "demo");
    ASSERT_TRUE(program.ok()) << program.error().message;
    const auto steps = flatten(*program);
    std::vector<std::pair<std::string, std::vector<int>>> seen;
    for (const auto& s : steps) seen.emplace_back(s.address, s.pass);
    const std::vector<std::pair<std::string, std::vector<int>>> expected = {
        {"1", {}}, {"2.1", {1}}, {"2.2.1", {1, 1}}, {"2.2.1", {1, 2}}, {"2.1", {2}}, {"2.2.1", {2, 1}}, {"2.2.1", {2, 2}}};
    EXPECT_EQ(seen, expected);
}

TEST(ProgramFormat, ARunOfMoreThanTenThousandStepsIsRefused) {
    const json huge = {{"steps", json::parse(R"([{"repeat": {"times": 1000, "steps": [
        {"repeat": {"times": 11, "steps": [{"wait": {"duration_s": 1}}]}}]}}])")}};
    const auto error = refusal(huge);
    EXPECT_EQ(error.code, "invalid_program");
    EXPECT_NE(error.message.find("10000"), std::string::npos) << error.message;
    const json fits = {{"steps", json::parse(R"([{"repeat": {"times": 1000, "steps": [
        {"repeat": {"times": 10, "steps": [{"wait": {"duration_s": 1}}]}}]}}])")}};
    EXPECT_TRUE(parse_program(fits, "demo").ok());
}

}  // namespace
}  // namespace armd::programs
