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

namespace armd::app::test {
namespace {

using nlohmann::json;

constexpr const char* kJoints[] = {"base", "shoulder", "elbow", "wrist", "wrist_rotate"};
// Angles to check each joint at, the others upright: spread over its range, clear of the table.
const std::vector<std::vector<double>> kCheckAngles = {
    {-80, -40, 0, 40, 80}, {50, 90, 120, 160}, {-150, -110, -60, -15}, {-80, -40, 0, 40, 80}, {-80, -40, 0, 40, 80}};
const std::vector<double> kUpright = {0, 90, -90, 0, 0};

class Operator {
public:
    Operator(ServeProcess& server, std::string lease) : server_(server), lease_(std::move(lease)) {}

    Reply post(const std::string& target, const json& body = nullptr) { return server_.post(target, body, lease_); }
    double true_deg(int joint) {
        return server_.get("/api/sim").json()["joints_deg"][static_cast<std::size_t>(joint)].get<double>();
    }
    void move_to(const std::vector<double>& angles_deg) {
        const auto reply = post("/api/move/joints", {{"angles_deg", angles_deg}, {"gripper_mm", 30}});
        ASSERT_EQ(reply.status, 200) << reply.body;
        settle();
    }
    // The eye reads the arm once it has stopped.
    void settle() {
        EXPECT_TRUE(eventually([&] {
            for (const auto& servo : server_.get("/api/sim").json()["servos"]) {
                if (servo["moving"].get<bool>()) return false;
            }
            return true;
        }));
    }
    // The largest difference between where a joint was sent and where it went, over its checks.
    double worst_error_deg(int joint) {
        double worst = 0;
        const auto reach = server_.get("/api/calibration/servos").json()["joints"][static_cast<std::size_t>(joint)]["reach_deg"];
        for (double angle : kCheckAngles[static_cast<std::size_t>(joint)]) {
            angle = std::clamp(angle, reach[0].get<double>() + 0.5, reach[1].get<double>() - 0.5);
            std::vector<double> pose = kUpright;
            pose[static_cast<std::size_t>(joint)] = angle;
            move_to(pose);
            worst = std::max(worst, std::abs(true_deg(joint) - angle));
        }
        return worst;
    }
    // To the drawn pose, then jogged by what the eye sees until the arm matches it to the
    // servo's resolution (1 µs, about 0.1°). Each jog's effect tells how far the next must go,
    // and which way: a reversed servo turns the other way than the config says.
    void match_reference(int joint, const json& reference) {
        std::vector<double> pose = reference["pose_deg"].get<std::vector<double>>();
        move_to(pose);
        const double target = reference["angle_deg"].get<double>();
        double gain = 1.0;  // true degrees per commanded degree, as seen so far
        for (int step = 0; step < 8; ++step) {
            const double seen = true_deg(joint);
            const double off = target - seen;
            if (std::abs(off) < 0.06) break;
            const double jog_deg = std::clamp(off / gain, -30.0, 30.0);
            const auto jog = post("/api/jog", {{"joint", kJoints[joint]}, {"step_deg", jog_deg}});
            ASSERT_EQ(jog.status, 200) << jog.body;
            settle();
            const double moved = true_deg(joint) - seen;
            if (std::abs(jog_deg) > 0.5) gain = moved / jog_deg;
        }
        EXPECT_NEAR(true_deg(joint), target, 0.1) << kJoints[joint] << " could not be jogged onto its reference";
    }
    void calibrate(int joint) {
        const std::string path = std::string("/api/calibration/servos/") + kJoints[joint];
        const auto references = server_.get("/api/calibration/servos").json()["joints"][static_cast<std::size_t>(joint)]["references"];
        for (int n = 0; n < 2; ++n) {
            match_reference(joint, references[static_cast<std::size_t>(n)]);
            const auto recorded = post(path + "/references/" + std::to_string(n + 1));
            ASSERT_EQ(recorded.status, 200) << recorded.body;
            EXPECT_TRUE(recorded.json()["references"][static_cast<std::size_t>(n)]["recorded_us"].is_number());
        }
        const auto saved = post(path);
        ASSERT_EQ(saved.status, 200) << saved.body;
        EXPECT_EQ(saved.json()["record"]["joint"], kJoints[joint]);
        EXPECT_TRUE(saved.json()["joint"]["measured"].get<bool>());
    }

private:
    ServeProcess& server_;
    std::string lease_;
};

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
    EXPECT_TRUE(doctor["checks"].back()["ok"].get<bool>()) << doctor.dump(2);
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
