#include "servo_operator.hpp"

#include <algorithm>
#include <cmath>

namespace armd::app::test {
namespace {

using nlohmann::json;

// Angles to check each joint at, spread over its range, and the pose of the others meanwhile:
// upright, except where the joint's range would bring the hand down to the table (the shoulder
// at 50° with the forearm level puts the grip point at the table; the elbow at -150° with the
// upper arm upright, 22 mm under it), which armd's keep-out check rightly refuses.
const std::vector<std::vector<double>> kCheckAngles = {
    {-80, -40, 0, 40, 80}, {50, 90, 120, 160}, {-150, -110, -60, -15}, {-80, -40, 0, 40, 80}, {-80, -40, 0, 40, 80}};
const std::vector<std::vector<double>> kOthers = {
    {0, 90, -90, 0, 0}, {0, 90, -45, 0, 0}, {0, 130, -90, 0, 0}, {0, 90, -90, 0, 0}, {0, 90, -90, 0, 0}};

}  // namespace

double Operator::true_deg(int joint) {
    return server_.get("/api/sim").json()["joints_deg"][static_cast<std::size_t>(joint)].get<double>();
}

void Operator::move_to(const std::vector<double>& angles_deg) {
    const auto reply = post("/api/move/joints", {{"angles_deg", angles_deg}, {"gripper_mm", 30}});
    ASSERT_EQ(reply.status, 200) << reply.body;
    settle();
}

void Operator::settle() {
    // Still, and holding the pulse armd commanded: a servo that has not yet been sent its first
    // pulse (limp after a restart) is still too, until the simulated board's next frame reaches it.
    const auto joints = server_.get("/api/calibration/servos").json()["joints"];
    std::string last;
    EXPECT_TRUE(eventually([&] {
        const auto status = server_.get("/api/status").json()["joints"];
        const auto servos = server_.get("/api/sim").json()["servos"];
        last = "armd: " + status.dump() + "\nsimulator: " + servos.dump();
        for (const auto& servo : servos) {
            if (servo["moving"].get<bool>()) return false;
        }
        for (std::size_t i = 0; i < joints.size(); ++i) {
            const json* held = nullptr;
            for (const auto& servo : servos) {
                if (servo["channel"] == joints[i]["channel"]) held = &servo;
            }
            if (!held || std::abs((*held)["commanded_us"].get<double>() - status[i]["pulse_us"].get<double>()) > 1.0)
                return false;
        }
        return true;
    })) << last;
}

double Operator::worst_error_deg(int joint) {
    double worst = 0;
    const auto reach = server_.get("/api/calibration/servos").json()["joints"][static_cast<std::size_t>(joint)]["reach_deg"];
    for (double angle : kCheckAngles[static_cast<std::size_t>(joint)]) {
        angle = std::clamp(angle, reach[0].get<double>() + 0.5, reach[1].get<double>() - 0.5);
        std::vector<double> pose = kOthers[static_cast<std::size_t>(joint)];
        pose[static_cast<std::size_t>(joint)] = angle;
        move_to(pose);
        worst = std::max(worst, std::abs(true_deg(joint) - angle));
    }
    return worst;
}

void Operator::match_reference(int joint, const json& reference) {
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

void Operator::calibrate(int joint) {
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

void Operator::wait_still(int joint) {
    const auto channel = server_.get("/api/calibration/servos").json()["joints"][static_cast<std::size_t>(joint)]["channel"];
    double last_position = -1;
    std::string last;
    EXPECT_TRUE(eventually([&] {
        const double held = server_.get("/api/status").json()["joints"][static_cast<std::size_t>(joint)]["pulse_us"].get<double>();
        const auto servos = server_.get("/api/sim").json()["servos"];
        for (const auto& servo : servos) {
            if (servo["channel"] != channel) continue;
            const double position = servo["position_us"].get<double>();
            const bool still = std::abs(position - last_position) < 0.01;
            last_position = position;
            last = servo.dump() + ", armd holds " + std::to_string(held);
            return still && std::abs(servo["commanded_us"].get<double>() - held) < 1.0;
        }
        return false;
    })) << last;
}

std::optional<double> Operator::jog_onto_end(int joint, int direction, const std::vector<double>& pose) {
    move_to(pose);
    double step = 5;
    for (int jogs = 0; jogs < 100; ++jogs) {
        const double seen = true_deg(joint);
        const auto jog = post("/api/jog", {{"joint", kJoints[joint]}, {"step_deg", direction * step}});
        if (jog.code() == "joint_limit") return std::nullopt;
        EXPECT_EQ(jog.status, 200) << jog.body;
        if (jog.status != 200) return std::nullopt;
        wait_still(joint);
        const double moved = std::abs(true_deg(joint) - seen);
        if (moved > 0.8 * step) continue;
        if (step == 1) return true_deg(joint);
        // Up to a coarse jog past the stop: back clear of it, then nudge.
        const auto back = post("/api/jog", {{"joint", kJoints[joint]}, {"step_deg", -direction * (step - moved + 1)}});
        EXPECT_EQ(back.status, 200) << back.body;
        wait_still(joint);
        step = 1;
    }
    ADD_FAILURE() << kJoints[joint] << " never reached an end";
    return std::nullopt;
}

}  // namespace armd::app::test
