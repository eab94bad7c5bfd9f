// Reads, validation and the route table: status, ports, arm model, statics, workspace, poses,
// sim, metrics, history errors, openapi.
#include <fstream>

#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

class Routes : public ServeSuite {};

TEST_F(Routes, StatusCarriesEveryPartThePageReads) {
    const auto status = server().get("/api/status").json();
    for (const char* key : {"link", "device", "joints", "gripper", "pose", "ir", "job", "lease", "supply"})
        EXPECT_TRUE(status.contains(key)) << key;
    EXPECT_EQ(status["link"]["state"], "ready");
    ASSERT_EQ(status["joints"].size(), 5u);
    EXPECT_EQ(status["joints"][0]["name"], "base");
    EXPECT_EQ(status["joints"][0]["min_deg"], -90.0);
    EXPECT_TRUE(status["lease"]["held"].get<bool>());
    EXPECT_TRUE(eventually([&] { return server().get("/api/status").json()["ir"].is_object(); }));
    const auto ir = server().get("/api/status").json()["ir"];
    for (const char* key : {"raw", "volts", "distance_mm", "t_ms", "ambiguous", "range"}) EXPECT_TRUE(ir.contains(key)) << key;
}

TEST_F(Routes, PoseFollowsTheJointsThroughForwardKinematics) {
    home();
    const auto pose = server().get("/api/status").json()["pose"];
    ASSERT_TRUE(pose.is_object());
    // Shoulder up, forearm level: the grip point is forearm + tool ahead of the base axis.
    EXPECT_NEAR(pose["x_mm"].get<double>(), 187.325 + 84.5, 0.5);
    EXPECT_NEAR(pose["z_mm"].get<double>(), 67.31 + 146.05, 0.5);
}

TEST_F(Routes, PortsListIsAnArray) { EXPECT_TRUE(server().get("/api/ports").json().is_array()); }

TEST_F(Routes, ArmModelHasTheChainLimitsAndTheScenarioTable) {
    const auto model = server().get("/api/arm/model").json();
    EXPECT_EQ(model["dh"].size(), 5u);
    EXPECT_EQ(model["joints"].size(), 5u);
    EXPECT_NEAR(model["geometry"]["upper_arm_mm"].get<double>(), 146.05, 1e-6);
    EXPECT_EQ(model["layout"]["bins"].size(), 2u);
    EXPECT_NEAR(model["layout"]["sorting_area"]["x_mm"].get<double>(), 200, 1e-6);
    EXPECT_EQ(model["gripper"]["max_mm"], 32.0);
}

TEST_F(Routes, StaticsAtTheStretchedPose) {
    const auto reply = server().post("/api/arm/statics", {{"angles_deg", {0, 0, 0, 0, 0}}, {"payload_g", 50}});
    ASSERT_EQ(reply.status, 200) << reply.body;
    const auto body = reply.json();
    EXPECT_EQ(body["joints"].size(), 5u);
    EXPECT_GT(std::abs(body["joints"][1]["torque_nm"].get<double>()), 0.1);
    EXPECT_EQ(server().post("/api/arm/statics", {{"angles_deg", {0, 0}}}).code(), "invalid_request");
    EXPECT_EQ(server().post("/api/arm/statics", {{"angles_deg", {0, 0, 0, 0, 0}}, {"payload_g", -1}}).status, 400);
}

TEST_F(Routes, WorkspaceIsComputedOnceAndAnsweredAlike) {
    const auto first = server().get("/api/arm/workspace");
    ASSERT_EQ(first.status, 200);
    EXPECT_GT(first.json()["max_radius_mm"].get<double>(), 300);
    EXPECT_EQ(server().get("/api/arm/workspace").body, first.body);
}

TEST_F(Routes, PosesAndThresholds) {
    const auto poses = server().get("/api/poses").json();
    EXPECT_TRUE(poses["poses"].contains("measure"));
    EXPECT_EQ(poses["thresholds"]["baseline_mm"], 138.0);
}

TEST_F(Routes, TeachSavesThePoseIntoTheConfig) {
    home();
    const auto reply = post("/api/poses/start/teach");
    ASSERT_EQ(reply.status, 200) << reply.body;
    std::ifstream in(server().dir() / "al5d.json");
    const auto config = json::parse(in);
    EXPECT_NEAR(config["poses"]["start"]["joints_deg"][1].get<double>(), 90, 0.1);
    EXPECT_EQ(post("/api/poses/nowhere/teach").status, 404);
}

TEST_F(Routes, SimShowsTheWorld) {
    const auto sim = server().get("/api/sim").json();
    EXPECT_TRUE(sim.contains("objects"));
    EXPECT_TRUE(sim.contains("current_ma"));
    EXPECT_EQ(sim["joints_deg"].size(), 5u);
    EXPECT_TRUE(sim["unit"].is_null()) << "without --unit the arm is built to the config";
}

// --unit-seed builds the simulated arm to a varied unit and says which in its truth.
TEST(SimUnit, AServerOnASeededUnitShowsIt) {
    ServeProcess varied({"--unit-seed", "7"});
    const auto sim = varied.get("/api/sim").json();
    ASSERT_TRUE(sim["unit"].is_object()) << sim.dump();
    EXPECT_EQ(sim["unit"]["joints"].size(), 5u);
    EXPECT_NE(sim["unit"]["sensor"]["gain"].get<double>(), 1.0);
}

TEST_F(Routes, MetricsCarryTheAppliancesFigures) {
    const auto text = server().get("/metrics").body;
    EXPECT_NE(text.find("armd_link_up 1"), std::string::npos) << text;
    EXPECT_NE(text.find("armd_job_running"), std::string::npos);
}

TEST_F(Routes, HistoryRefusesBadFiltersNamingTheField) {
    for (const char* query : {"?class=huge", "?from=yesterday", "?min_height_mm=x", "?order=sideways", "?limit=-1"}) {
        const auto reply = server().get(std::string("/api/objects") + query);
        EXPECT_EQ(reply.status, 400) << query << ' ' << reply.body;
        EXPECT_TRUE(reply.json()["error"].contains("field")) << reply.body;
    }
    EXPECT_EQ(server().get("/api/objects/stats?bin_mm=0").status, 400);
    const auto empty = server().get("/api/objects?class=&mode=&from=").json();
    EXPECT_TRUE(empty.contains("total"));
}

TEST_F(Routes, UnknownJobIs404) {
    EXPECT_EQ(server().get("/api/jobs/999999").status, 404);
    EXPECT_EQ(server().get("/api/jobs/abc").status, 404);
    EXPECT_EQ(post("/api/jobs/999999/pause").status, 404);
}

TEST_F(Routes, JobParametersAreValidated) {
    EXPECT_EQ(post("/api/jobs", {{"mode", 4}}).status, 400);
    EXPECT_EQ(post("/api/jobs", {{"mode", 2}, {"count", 0}}).status, 400);
    EXPECT_EQ(post("/api/jobs", {{"count", 1}}).status, 400);
    EXPECT_EQ(post("/api/jobs").code(), "invalid_json");
}

TEST_F(Routes, ModesComeFromOneTable) {
    const auto modes = server().get("/api/modes").json()["modes"];
    ASSERT_EQ(modes.size(), 3u) << modes;
    EXPECT_EQ(modes[1]["number"], 2);
    EXPECT_EQ(modes[1]["destinations"]["short"], "bucket_left");
    EXPECT_EQ(modes[1]["destinations"]["tall"], "bucket_right");
    EXPECT_EQ(modes[2]["placement"], "slot");
    const auto refused = post("/api/jobs", {{"mode", 4}}).json()["error"];
    EXPECT_EQ(refused["field"], "mode");
    EXPECT_EQ(refused["message"], "mode: must be 1, 2 or 3");
}

TEST_F(Routes, BodyErrorsNameTheFieldAsAMember) {
    const auto wrong_type = post("/api/move/pose", {{"x_mm", "far"}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", 0}});
    EXPECT_EQ(wrong_type.status, 400);
    EXPECT_EQ(wrong_type.json()["error"]["field"], "x_mm") << wrong_type.body;
    const auto missing = post("/api/move/pose", {{"x_mm", 100}, {"y_mm", 0}, {"z_mm", 100}});
    EXPECT_EQ(missing.json()["error"]["field"], "pitch_deg") << missing.body;
    const auto unknown = post("/api/jog", {{"joint", "base"}, {"step_deg", 1}, {"speed", 2}});
    EXPECT_EQ(unknown.status, 400);
    EXPECT_EQ(unknown.json()["error"]["field"], "speed") << unknown.body;
    const auto angles = post("/api/move/joints", {{"angles_deg", {0, 90, -90}}});
    EXPECT_EQ(angles.json()["error"]["field"], "angles_deg") << angles.body;
    const auto filter = server().get("/api/objects?min_height_mm=50&max_height_mm=10").json()["error"];
    EXPECT_EQ(filter["field"], "min_height_mm") << filter;
}

TEST_F(Routes, ConnectionNeedsAUrl) {
    EXPECT_EQ(post("/api/connection", json::object()).status, 400);
    EXPECT_EQ(post("/api/connection", {{"url", ""}}).status, 400);
}

TEST_F(Routes, OpenApiListsEveryRoute) {
    const auto doc = server().get("/api/openapi.json").json();
    const std::vector<std::pair<std::string, std::string>> routes = {
        {"get", "/api/status"}, {"get", "/api/ports"}, {"post", "/api/connection"}, {"delete", "/api/connection"},
        {"post", "/api/lease"}, {"delete", "/api/lease"}, {"post", "/api/jog"}, {"post", "/api/jog/continuous"},
        {"post", "/api/jog/keepalive"}, {"post", "/api/jog/stop"}, {"post", "/api/jog/cartesian"},
        {"post", "/api/move/joints"}, {"post", "/api/move/pose"}, {"post", "/api/gripper"}, {"post", "/api/estop"},
        {"post", "/api/estop/reset"}, {"post", "/api/jobs"}, {"get", "/api/jobs"}, {"get", "/api/jobs/{id}"},
        {"post", "/api/jobs/{id}/pause"}, {"post", "/api/jobs/{id}/resume"}, {"post", "/api/jobs/{id}/stop"},
        {"post", "/api/jobs/{id}/abort"}, {"get", "/api/objects"}, {"get", "/api/objects/stats"},
        {"get", "/api/objects.csv"}, {"get", "/api/arm/model"}, {"post", "/api/arm/statics"},
        {"get", "/api/arm/workspace"}, {"get", "/api/poses"}, {"post", "/api/poses/{name}/teach"},
        {"post", "/api/calibration/baseline"}, {"get", "/api/sim"}, {"get", "/metrics"}, {"get", "/api/openapi.json"},
        {"get", "/api/modes"}};
    for (const auto& [method, path] : routes)
        EXPECT_TRUE(doc["paths"].contains(path) && doc["paths"][path].contains(method)) << method << ' ' << path;
}

}  // namespace
}  // namespace armd::app::test
