// Programs over HTTP against `armd serve --sim`: every save a version, the check's timeline, a
// run the simulator's truth follows and its record, a step into a keep-out zone refused by the
// check and by the run with nothing sent, what a malformed program is told, and deletion.
#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

const json kThreePoses = json::parse(R"([
    {"move_joints": {"angles_deg": [0, 60, -60, -45, 0], "gripper_mm": 30}, "label": "one"},
    {"move_joints": {"angles_deg": [30, 70, -80, -30, 0]}, "label": "two"},
    {"move_joints": {"angles_deg": [-20, 80, -90, -20, 10]}, "label": "three"}])");

class Programs : public ServeSuite {
protected:
    Reply put(const std::string& name, const json& body) {
        return http(server().port(), "PUT", "/api/programs/" + name, server().auth(lease_), body.dump());
    }
    json commanded() {
        json pulses = json::array();
        for (const auto& servo : server().get("/api/sim").json()["servos"]) pulses.push_back(servo["commanded_us"]);
        return pulses;
    }
    // The run once it has ended.
    json ended(std::int64_t id) {
        json run;
        EXPECT_TRUE(eventually([&] {
            run = server().get("/api/program-runs/" + std::to_string(id)).json();
            return run["ended_at"].is_string();
        }));
        return run;
    }
};

TEST_F(Programs, EverySaveIsANewVersionAndEachStaysReadable) {
    const auto first = put("versions", {{"steps", kThreePoses}, {"description", "first"}});
    ASSERT_EQ(first.status, 200) << first.body;
    EXPECT_EQ(first.json()["version"], 1);
    const auto second = put("versions", {{"steps", json::array({kThreePoses[0]})}, {"description", "second"}});
    EXPECT_EQ(second.json()["version"], 2);
    EXPECT_EQ(server().get("/api/programs/versions").json()["steps"].size(), 1u);
    const auto old = server().get("/api/programs/versions?version=1").json();
    EXPECT_EQ(old["description"], "first");
    EXPECT_EQ(old["steps"].size(), 3u);
    const auto versions = server().get("/api/programs/versions/versions").json()["versions"];
    ASSERT_EQ(versions.size(), 2u);
    EXPECT_EQ(versions[0]["version"], 2);
    EXPECT_EQ(versions[1]["step_count"], 3);
    bool listed = false;
    const json all = server().get("/api/programs").json();
    for (const auto& p : all["programs"]) listed = listed || p["name"] == "versions";
    EXPECT_TRUE(listed);
    EXPECT_EQ(server().get("/api/programs/versions?version=9").status, 404);
}

TEST_F(Programs, ARunIsCheckedThenFollowedByTheArmAndRecorded) {
    home();
    ASSERT_EQ(put("three", {{"steps", kThreePoses}}).status, 200);
    const auto check = post("/api/programs/check", {{"steps", kThreePoses}});
    ASSERT_EQ(check.status, 200) << check.body;
    const auto timeline = check.json();
    EXPECT_TRUE(timeline["ok"].get<bool>());
    ASSERT_EQ(timeline["steps"].size(), 3u);
    EXPECT_GT(timeline["duration_s"].get<double>(), 0.2);
    EXPECT_EQ(timeline["steps"][1]["label"], "two");
    EXPECT_FALSE(timeline["steps"][2]["path_mm"].empty());

    const auto started = post("/api/programs/three/run");
    ASSERT_EQ(started.status, 202) << started.body;
    const auto run = ended(started.json()["id"].get<std::int64_t>());
    EXPECT_EQ(run["state"], "completed") << run.dump();
    ASSERT_EQ(run["steps"].size(), 3u);
    for (const auto& step : run["steps"]) EXPECT_EQ(step["outcome"], "done") << step.dump();
    // A loaded servo lags its commanded pulse a little past the board's report that its ramp is done.
    EXPECT_TRUE(eventually([&] {
        const json sim = server().get("/api/sim").json();
        for (const auto& servo : sim["servos"]) {
            if (servo["moving"].get<bool>()) return false;
        }
        return true;
    }));
    const auto truth = server().get("/api/sim").json()["joints_deg"];
    EXPECT_NEAR(truth[0].get<double>(), -20, 1.5);
    EXPECT_NEAR(truth[4].get<double>(), 10, 1.5);
    EXPECT_EQ(server().get("/api/program-runs/current").json()["id"], started.json()["id"]);
    EXPECT_GE(server().get("/api/program-runs").json()["total"].get<int>(), 1);
}

TEST_F(Programs, AStepIntoAZoneIsMarkedByTheCheckAndRefusedByTheRun) {
    home();
    ASSERT_EQ(put("into-zone", {{"steps", kThreePoses}}).status, 200);
    // Around where the second pose puts the hand.
    const auto zone = http(server().port(), "PUT", "/api/keep-out/zones/shelf", server().auth(lease_),
                           json{{"min_mm", {150, 60, 100}}, {"max_mm", {260, 180, 260}}}.dump());
    ASSERT_EQ(zone.status, 200) << zone.body;
    const auto check = post("/api/programs/check", {{"steps", kThreePoses}}).json();
    EXPECT_FALSE(check["ok"].get<bool>());
    EXPECT_EQ(check["failure"]["step"], "2");
    EXPECT_EQ(check["failure"]["code"], "keep_out");
    EXPECT_EQ(check["failure"]["zone"], "shelf");
    EXPECT_EQ(check["steps"].size(), 2u) << "the timeline up to the failing step";

    const auto before = commanded();
    const auto refused = post("/api/programs/into-zone/run");
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_EQ(refused.code(), "keep_out");
    EXPECT_EQ(refused.json()["error"]["step"], "2");
    EXPECT_EQ(commanded(), before) << "nothing was sent";
    EXPECT_EQ(http(server().port(), "DELETE", "/api/keep-out/zones/shelf", server().auth(lease_)).status, 200);
}

TEST_F(Programs, AMalformedProgramIsToldWhereAndAnUnknownOneIsNotFound) {
    const auto missing = put("bad", {{"steps", json::parse(R"([{"move_pose": {"x_mm": 200}}])")}});
    EXPECT_EQ(missing.status, 422) << missing.body;
    EXPECT_EQ(missing.code(), "invalid_program");
    EXPECT_EQ(missing.json()["error"]["field"], "steps[0].move_pose.y_mm");
    const auto kind = post("/api/programs/check", {{"steps", json::parse(R"([{"jump": {}}])")}});
    EXPECT_EQ(kind.status, 422);
    EXPECT_EQ(kind.json()["error"]["field"], "steps[0].jump");
    EXPECT_EQ(put("bad~name", {{"steps", json::array()}}).json()["error"]["field"], "name");
    EXPECT_EQ(put("other", {{"name", "not-other"}, {"steps", json::array()}}).json()["error"]["field"], "name");
    EXPECT_EQ(server().get("/api/programs/nothing-here").status, 404);
    EXPECT_EQ(post("/api/programs/nothing-here/run").code(), "unknown_program");
    EXPECT_EQ(server().get("/api/program-runs/999999").code(), "unknown_run");
}

TEST_F(Programs, ADeletedProgramIsGoneButItsRunsStay) {
    home();
    ASSERT_EQ(put("short-lived", {{"steps", json::array({kThreePoses[0]})}}).status, 200);
    const auto started = post("/api/programs/short-lived/run");
    ASSERT_EQ(started.status, 202) << started.body;
    const auto run = ended(started.json()["id"].get<std::int64_t>());
    EXPECT_EQ(run["state"], "completed");
    EXPECT_EQ(http(server().port(), "DELETE", "/api/programs/short-lived", server().auth(lease_)).status, 204);
    EXPECT_EQ(server().get("/api/programs/short-lived").status, 404);
    const auto kept = server().get("/api/program-runs/" + std::to_string(run["id"].get<std::int64_t>())).json();
    EXPECT_EQ(kept["program"], "short-lived");
    EXPECT_EQ(kept["version"], 1);
}

}  // namespace
}  // namespace armd::app::test
