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

}  // namespace
}  // namespace armd::app::test
