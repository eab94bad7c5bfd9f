// The servos' guided calibration as an operator does it, on simulated arms built unlike the
// config (--unit-seed): jog each joint through the API until the arm matches the reference pose,
// reading the simulator's true angles as the operator's eye (a protractor on the real arm), record,
// save. Afterwards every joint goes where it is told, within 0.5°, across its range; before, the
// same moves were degrees off.
#include <cmath>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include "fixture.hpp"
#include "servo_operator.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

// The whole procedure on `server`'s unit; `label` names it in the figures.
void calibrate_every_joint(ServeProcess& server, const std::string& label) {
    Operator op(server, server.take_lease());
    std::array<double, 5> before{};
    for (int joint = 0; joint < 5; ++joint) before[static_cast<std::size_t>(joint)] = op.worst_error_deg(joint);
    EXPECT_GT(*std::max_element(before.begin(), before.end()), 2.0) << label << " is built to the config";
    for (int joint = 0; joint < 5; ++joint) op.calibrate(joint);
    for (int joint = 0; joint < 5; ++joint) {
        const double after = op.worst_error_deg(joint);
        std::cout << label << " " << kJoints[joint] << ": " << before[static_cast<std::size_t>(joint)] << "° -> "
                  << after << "°\n";
        EXPECT_LT(after, 0.5) << kJoints[joint] << " on " << label << ", " << before[static_cast<std::size_t>(joint)]
                              << "° off before";
    }
    const auto state = server.get("/api/calibration/servos").json();
    EXPECT_EQ(state["version"], 5);
    ASSERT_EQ(state["history"].size(), 5u);
    EXPECT_EQ(state["history"][4]["joint"], "wrist_rotate");
    const auto doctor = server.get("/api/doctor").json();
    ASSERT_EQ(doctor["checks"].back()["name"], "calibration");
    // The servos pass; the sensor is still to be swept.
    EXPECT_EQ(doctor["checks"].back()["found"].get<std::string>().find("every servo measured on this arm"), 0u)
        << doctor.dump(2);
    EXPECT_FALSE(doctor["checks"].back()["ok"].get<bool>()) << doctor.dump(2);
}

class UnitCalibration : public ::testing::TestWithParam<unsigned> {};

TEST_P(UnitCalibration, EveryJointGoesWhereItIsToldAfterItsCalibrationAndStaysSoAfterARestart) {
    const std::vector<std::string> unit = {"--unit-seed", std::to_string(GetParam())};
    ServeProcess server(unit);
    calibrate_every_joint(server, "unit " + std::to_string(GetParam()));
    // Saved into the config: the next start is calibrated without being told.
    server.keep_dir();
    const auto dir = server.dir();
    ASSERT_EQ(server.terminate(), 0);
    ServeProcess again(unit, dir);
    Operator next(again, again.take_lease());
    EXPECT_EQ(again.get("/api/calibration/servos").json()["version"], 5);
    for (int joint = 0; joint < 5; ++joint) EXPECT_LT(next.worst_error_deg(joint), 0.5) << kJoints[joint];
}

// A wrist-rotate servo fitted the other way round, and a shoulder 10 % slow: the fit finds the
// direction and the scale as well as the offset.
TEST(UnitCalibrationReversed, AReversedServoIsFoundAndCalibrated) {
    const auto file = std::filesystem::temp_directory_path() / ("armd-unit-reversed-" + std::to_string(::getpid()) + ".json");
    std::ofstream(file) << json{{"joints", {{{"offset_deg", 3}}, {{"offset_deg", -5}, {"scale", 0.9}}, json::object(),
                                            json::object(), {{"offset_deg", 4}, {"reversed", true}}}}}.dump();
    ServeProcess server({"--unit", file.string()});
    calibrate_every_joint(server, "reversed unit");
    EXPECT_EQ(server.get("/api/calibration/servos").json()["joints"][4]["calibration"]["direction"], -1);
    std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(SeededUnits, UnitCalibration, ::testing::Values(3u, 11u, 27u));

// One end stop as the operator finds it: the pose it is approached from, and where the unit's
// bracket really stops the joint.
struct EndStop {
    int joint;
    int direction;
    std::vector<double> from_deg;
    double stop_deg;
};

const char* end_of(int direction) { return direction < 0 ? "min" : "max"; }

// A shoulder and an elbow whose travel ends inside the config's limits (0..180, -165..0), on
// servos off their nominal offset and scale: each end jogged onto, marked and backed off; the
// range in effect at once, refused beyond, in the board's EEPROM, and kept over a restart.
TEST(EndStops, EachEndIsJoggedOntoMarkedAndBackedOffAndTheBoardHoldsTheRange) {
    const auto file = std::filesystem::temp_directory_path() / ("armd-unit-stops-" + std::to_string(::getpid()) + ".json");
    std::ofstream(file) << json{{"joints", {json::object(),
                                            {{"offset_deg", -4}, {"scale", 1.03}, {"stops_deg", {14, 168}}},
                                            {{"offset_deg", 3}, {"scale", 0.97}, {"stops_deg", {-148, -8}}},
                                            json::object(), json::object()}}}.dump();
    const std::vector<std::string> unit = {"--unit", file.string()};
    ServeProcess server(unit);
    Operator op(server, server.take_lease());
    op.calibrate(1);
    op.calibrate(2);
    const std::vector<EndStop> ends = {{1, -1, {0, 40, -20, 0, 0}, 14},
                                       {1, +1, {0, 140, -20, 0, 0}, 168},
                                       {2, -1, {0, 150, -120, 0, 0}, -148},
                                       {2, +1, {0, 90, -40, 0, 0}, -8}};
    for (const auto& end : ends) {
        const std::string what = std::string(kJoints[end.joint]) + "'s " + end_of(end.direction) + " end";
        const auto stopped = op.jog_onto_end(end.joint, end.direction, end.from_deg);
        ASSERT_TRUE(stopped.has_value()) << what << ": armd's limit came before the stop";
        EXPECT_NEAR(*stopped, end.stop_deg, 0.3) << what;
        const auto marked = op.post(std::string("/api/calibration/servos/") + kJoints[end.joint] + "/ends");
        ASSERT_EQ(marked.status, 200) << what << ": " << marked.body;
        EXPECT_EQ(marked.json()["record"]["end"], end_of(end.direction));
        EXPECT_EQ(marked.json()["eeprom"], "written");
        // Backed off: clear of the stop by the margin less what the last nudge overshot.
        op.wait_still(end.joint);
        const double clear = -end.direction * (op.true_deg(end.joint) - end.stop_deg);
        std::cout << what << ": stopped at " << *stopped << "° (stop " << end.stop_deg << "°), backed off " << clear
                  << "°, range " << marked.json()["record"]["after"].dump() << "\n";
        EXPECT_GT(clear, 1.9) << what;
        EXPECT_LT(clear, 3.2) << what;
        // In effect at once: a jog back towards the stop is refused.
        EXPECT_EQ(op.post("/api/jog", {{"joint", kJoints[end.joint]}, {"step_deg", end.direction * 2.0}}).code(),
                  "joint_limit") << what;
    }
    const auto state = server.get("/api/calibration/servos").json();
    EXPECT_EQ(state["version"], 6);
    ASSERT_EQ(state["end_history"].size(), 4u);
    for (int joint : {1, 2}) {
        const auto& j = state["joints"][static_cast<std::size_t>(joint)];
        ASSERT_TRUE(j["range"].is_object()) << j.dump();
        EXPECT_DOUBLE_EQ(j["calibration"]["min_us"].get<double>(), j["range"]["min_us"].get<double>());
        EXPECT_DOUBLE_EQ(j["calibration"]["max_us"].get<double>(), j["range"]["max_us"].get<double>());
    }
    EXPECT_TRUE(state["joints"][0]["range"].is_null());
    // The board holds the range in EEPROM: the doctor reads its settings and finds the config's.
    const auto settings = [](ServeProcess& s) {
        const auto checks = s.get("/api/doctor").json()["checks"];
        for (const auto& check : checks) {
            if (check["name"] == "settings") return check;
        }
        return json();
    };
    EXPECT_TRUE(settings(server)["ok"].get<bool>()) << settings(server).dump();
    server.keep_dir();
    const auto dir = server.dir();
    ASSERT_EQ(server.terminate(), 0);
    // A new board (the simulator starts afresh) gets the range at the handshake.
    ServeProcess again(unit, dir);
    EXPECT_EQ(again.get("/api/calibration/servos").json()["joints"][1]["range"], state["joints"][1]["range"]);
    EXPECT_TRUE(settings(again)["ok"].get<bool>()) << settings(again).dump();
    std::filesystem::remove(file);
}

class CalibrationRefusals : public ServeSuite {};

TEST_F(CalibrationRefusals, BadRequestsAreRefusedWithTheirReasonAndNothingIsSaved) {
    EXPECT_EQ(post("/api/calibration/servos/knee/references/1").code(), "unknown_joint");
    EXPECT_EQ(post("/api/calibration/servos/base/references/3").code(), "unknown_reference");
    home();
    EXPECT_EQ(post("/api/calibration/servos/base").code(), "references_missing");
    // Both references at the same pose: no angle between them to fit a scale to.
    ASSERT_EQ(post("/api/calibration/servos/base/references/1").status, 200);
    ASSERT_EQ(post("/api/calibration/servos/base/references/2").status, 200);
    const auto same = post("/api/calibration/servos/base");
    EXPECT_EQ(same.status, 422);
    EXPECT_EQ(same.code(), "implausible_fit");
    const auto discarded = http(server().port(), "DELETE", "/api/calibration/servos/base/references", server().auth(lease_));
    ASSERT_EQ(discarded.status, 200) << discarded.body;
    EXPECT_TRUE(discarded.json()["references"][0]["recorded_us"].is_null());
    EXPECT_EQ(server().get("/api/calibration/servos").json()["version"], 0);
    // Without the lease, nothing is recorded.
    const auto other = server().post("/api/calibration/servos/base/references/1");
    EXPECT_EQ(other.status, 409) << other.body;
    EXPECT_EQ(other.code(), "lease_held");
}

// Ends marked ever nearer the middle of the elbow's travel (-165..0): which end each is follows
// from the side of the middle it stands on, and the one that would leave less than 30 degrees
// of travel is refused with nothing saved.
TEST_F(CalibrationRefusals, AnEndThatWouldLeaveTooLittleTravelIsRefused) {
    home();
    const auto mark = [&](double at_deg) {
        EXPECT_EQ(post("/api/jog", {{"joint", "elbow"}, {"target_deg", at_deg}}).status, 200);
        return post("/api/calibration/servos/elbow/ends");
    };
    const std::vector<std::pair<double, std::string>> accepted = {{-90, "min"}, {-20, "max"}, {-30, "max"}};
    for (const auto& [at, end] : accepted) {
        const auto marked = mark(at);
        ASSERT_EQ(marked.status, 200) << marked.body;
        EXPECT_EQ(marked.json()["record"]["end"], end) << at;
    }
    // The travel is about -87..-33 now: -58 is a max end, and -61 would be 26 degrees from -87.
    const auto refused = mark(-58);
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_EQ(refused.code(), "range_too_narrow");
    const auto state = server().get("/api/calibration/servos").json();
    EXPECT_EQ(state["end_history"].size(), 3u);
    // Within the whole microseconds the board holds (0.1 degree each).
    EXPECT_NEAR(state["joints"][2]["reach_deg"][0].get<double>(), -87, 0.1);
    EXPECT_NEAR(state["joints"][2]["reach_deg"][1].get<double>(), -33, 0.1);
}

}  // namespace
}  // namespace armd::app::test
