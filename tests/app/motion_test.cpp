// Jogs, moves and the gripper against the simulated arm, on armd's firmware and on a stock SSC-32U.
#include <algorithm>

#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

template <typename Board>
class Motion : public BoardSuite<Board> {};

using Boards = ::testing::Types<FirmwareBoard, Ssc32uBoard>;
TYPED_TEST_SUITE(Motion, Boards);

TYPED_TEST(Motion, JogStepChangesStatus) {
    SuiteArm a = this->arm();
    a.home();
    const double before = a.angle(0);
    const auto reply = a.post("/api/jog", {{"joint", "base"}, {"step_deg", 10}});
    ASSERT_EQ(reply.status, 200) << reply.body;
    EXPECT_NEAR(a.angle(0), before + 10, 0.2);
    ASSERT_EQ(a.post("/api/jog", {{"joint", "base"}, {"target_deg", -5}}).status, 200);
    EXPECT_NEAR(a.angle(0), -5, 0.2);
}

TYPED_TEST(Motion, JogBeyondALimitIsRefusedBeforeAnythingMoves) {
    SuiteArm a = this->arm();
    a.home();
    const auto reply = a.post("/api/jog", {{"joint", "base"}, {"target_deg", 120}});
    EXPECT_EQ(reply.status, 422);
    EXPECT_EQ(reply.code(), "joint_limit");
    EXPECT_NEAR(a.angle(0), 0, 0.2);
}

TYPED_TEST(Motion, JogRequestsAreValidated) {
    SuiteArm a = this->arm();
    EXPECT_EQ(a.post("/api/jog", {{"step_deg", 1}}).status, 400);
    EXPECT_EQ(a.post("/api/jog", {{"joint", "knee"}, {"step_deg", 1}}).status, 400);
    a.home();
    EXPECT_EQ(a.post("/api/jog", {{"joint", "base"}}).status, 400);
    EXPECT_EQ(a.post("/api/jog", {{"joint", "base"}, {"step_deg", 1}, {"target_deg", 1}}).status, 400);
    EXPECT_EQ(a.post("/api/jog", {{"joint", "gripper"}, {"target_mm", 50}}).code(), "width_out_of_range");
}

TYPED_TEST(Motion, ContinuousJogStopsOnceKeepalivesStop) {
    SuiteArm a = this->arm();
    a.home();
    WebSocket ws;
    ASSERT_TRUE(ws.connect(a.server.port(), a.server.origin()));
    ws.send({{"type", "auth"}, {"token", a.server.token()}});
    ASSERT_TRUE(ws.read_topic("auth_ok"));
    const auto start = a.post("/api/jog/continuous", {{"joint", "base"}, {"direction", 1}, {"speed_deg_s", 5}});
    ASSERT_EQ(start.status, 200) << start.body;
    // Its move line reached the port after the request arrived and before the answer left.
    const double to_wire_ms = start.json()["serial_write_ms"].get<double>();
    EXPECT_GE(to_wire_ms, 0.0);
    EXPECT_LT(to_wire_ms, 5000.0);
    // One motion at a time: no job starts under a running jog.
    ws.send({{"type", "jog_keepalive"}, {"lease_id", a.lease}});
    EXPECT_EQ(a.post("/api/jobs", {{"mode", 1}, {"count", 1}}).code(), "motion_running");
    ASSERT_TRUE(ws.read_topic("jog_keepalive"));
    // Keepalives over both paths keep it going while the base turns; each WebSocket one is
    // answered with the dead-man's window.
    EXPECT_TRUE(eventually([&] {
        ws.send({{"type", "jog_keepalive"}, {"lease_id", a.lease}});
        const auto answer = ws.read_topic("jog_keepalive");
        if (!answer || !answer->value("active", false) || answer->value("deadman_ms", 0) <= 0) return false;
        return a.post("/api/jog/keepalive").status == 200 && a.angle(0) > 2;
    }, std::chrono::seconds(20)));
    // Then silence (a keepalive probe would itself keep it going): the dead-man holds the arm
    // well before the base reaches its limit, and the jog is over.
    EXPECT_TRUE(eventually([&] { return !a.server.get("/api/status").json()["joints"][0]["moving"].get<bool>(); }));
    EXPECT_EQ(a.post("/api/jog/keepalive").code(), "no_jog");
    ws.send({{"type", "jog_keepalive"}, {"lease_id", a.lease}});
    const auto over = ws.read_topic("jog_keepalive");
    ASSERT_TRUE(over);
    EXPECT_FALSE(over->value("active", true));
    const double stopped = a.angle(0);
    EXPECT_LT(stopped, 90);
    EXPECT_NEAR(a.angle(0), stopped, 0.01);
}

TYPED_TEST(Motion, MoveToAPoseAndBack) {
    SuiteArm a = this->arm();
    a.home();
    const auto reply = a.post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", -90}});
    ASSERT_EQ(reply.status, 200) << reply.body;
    const auto pose = a.server.get("/api/status").json()["pose"];
    EXPECT_NEAR(pose["x_mm"].get<double>(), 200, 1.5);
    EXPECT_NEAR(pose["z_mm"].get<double>(), 100, 1.5);
    EXPECT_NEAR(pose["pitch_deg"].get<double>(), -90, 0.5);
}

TYPED_TEST(Motion, UnreachablePosesAreRefusedWithTheReason) {
    SuiteArm a = this->arm();
    a.home();
    const auto far = a.post("/api/move/pose", {{"x_mm", 900}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", 0}});
    EXPECT_EQ(far.status, 422);
    EXPECT_EQ(far.code(), "out_of_reach");
    const auto low = a.post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", -50}, {"pitch_deg", -90}});
    EXPECT_EQ(low.status, 422);
    EXPECT_EQ(low.code(), "below_table");
    EXPECT_EQ(a.post("/api/move/pose", {{"x_mm", 200}}).status, 400);
    EXPECT_EQ(a.post("/api/move/joints", {{"angles_deg", {0, 200, 0, 0, 0}}}).code(), "joint_limit");
}

TYPED_TEST(Motion, CartesianJogMovesTheGripPoint) {
    SuiteArm a = this->arm();
    ASSERT_EQ(a.post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", -90}}).status, 200);
    const auto reply = a.post("/api/jog/cartesian", {{"dz_mm", 20}});
    ASSERT_EQ(reply.status, 200) << reply.body;
    EXPECT_NEAR(a.server.get("/api/status").json()["pose"]["z_mm"].get<double>(), 120, 1.5);
    const auto far = a.post("/api/jog/cartesian", {{"dx_mm", 600}});
    // The target's own reason, not whatever limit a waypoint on the way hits first.
    EXPECT_EQ(far.status, 422);
    EXPECT_EQ(far.code(), "out_of_reach") << far.body;
}

TYPED_TEST(Motion, GripperOpensAndCloses) {
    SuiteArm a = this->arm();
    a.home();
    ASSERT_EQ(a.post("/api/gripper", {{"action", "close"}}).status, 200);
    EXPECT_NEAR(a.server.get("/api/status").json()["gripper"]["opening_mm"].get<double>(), 0, 0.5);
    ASSERT_EQ(a.post("/api/gripper", {{"opening_mm", 20}}).status, 200);
    EXPECT_NEAR(a.server.get("/api/status").json()["gripper"]["opening_mm"].get<double>(), 20, 0.5);
    EXPECT_EQ(a.post("/api/gripper", {{"action", "wave"}}).status, 400);
}

// The supply's figures: the budget, what the simulator measures while the servos turn, what the
// planner reckons for those reported moving, and the planned peak of the move, within the budget.
TYPED_TEST(Motion, TheSupplyTopicFollowsAMoveWithItsPlannedPeak) {
    SuiteArm a = this->arm();
    a.home();
    WebSocket ws;
    ASSERT_TRUE(ws.connect(a.server.port(), a.server.origin()));
    ws.send({{"type", "auth"}, {"token", a.server.token()}});
    ASSERT_TRUE(ws.read_topic("auth_ok"));
    ws.send({{"type", "subscribe"}, {"topics", {"supply"}}});
    const auto status = a.server.get("/api/status").json()["supply"];
    EXPECT_EQ(status["budget_ma"], 2250);
    EXPECT_TRUE(status["planned_peak_ma"].is_number()) << "a.home() was planned";
    ASSERT_EQ(a.post("/api/move/joints", {{"angles_deg", {60, 120, -60, 30, 0}}, {"gripper_mm", 10}}).status, 200);
    double most_measured = 0;
    int most_moving = 0;
    for (int i = 0; i < 200; ++i) {
        const auto message = ws.read_topic("supply", std::chrono::seconds(2));
        if (!message) break;
        const auto& supply = (*message)["data"];
        most_measured = std::max(most_measured, supply["measured_ma"].get<double>());
        most_moving = std::max(most_moving, supply["moving_ma"].get<int>());
        if (most_measured > 0 && most_moving > 0 && supply["moving_ma"] == 0) break;
    }
    EXPECT_GT(most_measured, 100) << "the simulated servos drew current while they turned";
    EXPECT_GT(most_moving, 0);
    const auto after = a.server.get("/api/status").json()["supply"];
    const int peak = after["planned_peak_ma"].get<int>();
    EXPECT_GT(peak, 0);
    EXPECT_LE(peak, after["budget_ma"].get<int>());
    EXPECT_GE(peak, most_moving) << "what was reported moving never drew more than the plan allowed";
}

}  // namespace
}  // namespace armd::app::test
