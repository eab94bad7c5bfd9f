// A reconnect replaces only the link: what the operator taught (poses, the baseline) stays in
// effect, in what GET /api/poses shows and in where the next job drives the arm.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "serve_process.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

// The shipped scenario with its first object 40 s of simulated time (2 s here) after the start:
// the baseline is calibrated over an empty area however slowly this machine runs the steps
// before it, and a job still finds its object soon. Written once, removed at exit.
std::string late_feed_scenario() {
    struct File {
        std::filesystem::path path;
        ~File() { std::filesystem::remove(path); }
    };
    static const File file{std::filesystem::temp_directory_path() /
                           ("armd-late-feed-" + std::to_string(::getpid()) + ".json")};
    static const bool written = [] {
        json scenario = json::parse(std::ifstream(ARMD_CONFIG_DIR "/scenarios/default.json"));
        scenario["feed"]["delay_ms"] = 40000;
        return static_cast<bool>(std::ofstream(file.path) << scenario.dump());
    }();
    EXPECT_TRUE(written) << file.path;
    return file.path.string();
}

bool area_empty(const json& truth) {
    for (const auto& object : truth["objects"]) {
        if (object["place"] == "sorting_area") return false;
    }
    return true;
}

class Reconnect : public ::testing::Test {
protected:
    void SetUp() override { lease_ = server_.take_lease(); }

    Reply post(const std::string& target, const json& body = nullptr) { return server_.post(target, body, lease_); }

    json move_joints(const std::vector<double>& angles_deg, double gripper_mm) {
        const auto reply = post("/api/move/joints", {{"angles_deg", angles_deg}, {"gripper_mm", gripper_mm}});
        EXPECT_EQ(reply.status, 200) << reply.body;
        return reply.json();
    }

    // The same URL again: the link goes down and comes back up to the same board.
    void reconnect() {
        const auto url = server_.get("/api/status").json()["link"]["url"].get<std::string>();
        const auto reply = post("/api/connection", {{"url", url}});
        ASSERT_EQ(reply.status, 200) << reply.body;
        ASSERT_TRUE(eventually([&] { return server_.get("/api/status").json()["link"]["state"] == "ready"; }));
    }

    std::int64_t run_job_to_completion(int count) {
        const auto started = post("/api/jobs", {{"mode", 2}, {"count", count}});
        EXPECT_EQ(started.status, 201) << started.body;
        const auto id = started.json()["id"].get<std::int64_t>();
        EXPECT_TRUE(eventually(
            [&] { return server_.get("/api/jobs/" + std::to_string(id)).json()["status"] == "completed"; },
            std::chrono::seconds(120)));
        return id;
    }

    ServeProcess server_{{"--scenario", late_feed_scenario()}};
    std::string lease_;
};

std::vector<int> joint_pulses(const json& arm) {
    std::vector<int> pulses;
    for (const auto& joint : arm["joints"]) pulses.push_back(joint["pulse_us"].get<int>());
    return pulses;
}

void expect_joints_deg(const json& pose, const std::vector<double>& expected) {
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(pose["joints_deg"][i].get<double>(), expected[i], 0.1) << "joint " << i;
}

TEST_F(Reconnect, ATaughtStartPoseIsWhereTheNextJobGoes) {
    move_joints({0, 90, -90, 0, 0}, 30);
    const std::vector<double> taught{15, 85, -85, -5, 0};
    const auto at_taught = joint_pulses(move_joints(taught, 30));
    ASSERT_EQ(post("/api/poses/start/teach").status, 200);
    expect_joints_deg(server_.get("/api/poses").json()["poses"]["start"], taught);

    reconnect();
    expect_joints_deg(server_.get("/api/poses").json()["poses"]["start"], taught);

    // Elsewhere first, so the job's first move has somewhere to go.
    move_joints({-20, 90, -90, 0, 0}, 30);
    WebSocket ws;
    ASSERT_TRUE(ws.connect(server_.port(), server_.origin()));
    ws.send({{"type", "auth"}, {"token", server_.token()}});
    ASSERT_TRUE(ws.read_topic("auth_ok"));
    ws.send({{"type", "subscribe"}, {"topics", {"joints"}}});
    const auto started = post("/api/jobs", {{"mode", 2}, {"count", 1}});
    ASSERT_EQ(started.status, 201) << started.body;
    // The board's own report of its pulses: every joint at the taught pose, at rest.
    bool reached = false;
    while (!reached) {
        const auto frame = ws.read_topic("joints", std::chrono::seconds(30));
        ASSERT_TRUE(frame) << "the arm never stood at the taught start pose";
        const auto& joints = (*frame)["data"]["joints"];
        bool still = true;
        for (const auto& joint : joints) still = still && !joint["moving"].get<bool>();
        reached = still && joint_pulses((*frame)["data"]) == at_taught;
    }
    const auto id = started.json()["id"].get<std::int64_t>();
    EXPECT_TRUE(eventually([&] { return server_.get("/api/jobs/" + std::to_string(id)).json()["status"] == "completed"; },
                           std::chrono::seconds(120)));
}

TEST_F(Reconnect, ACalibratedBaselineAndMeasurePoseStayInEffect) {
    const auto config = server_.get("/api/poses").json();
    std::vector<double> measure;
    for (const auto& q : config["poses"]["measure"]["joints_deg"]) measure.push_back(q.get<double>());
    move_joints({0, 90, -90, 0, 0}, 32);
    const auto pose = move_joints(measure, 32)["pose"];
    // 20 mm straight up: the sensor looks at the same spot from further away.
    const auto raised = post("/api/move/pose", {{"x_mm", pose["x_mm"]},
                                                {"y_mm", pose["y_mm"]},
                                                {"z_mm", pose["z_mm"].get<double>() + 20},
                                                {"pitch_deg", pose["pitch_deg"]}});
    ASSERT_EQ(raised.status, 200) << raised.body;
    const auto at_measure = raised.json();
    ASSERT_EQ(post("/api/poses/measure/teach").status, 200);
    ASSERT_TRUE(area_empty(server_.get("/api/sim").json())) << "the first object came before the calibration";
    const auto calibrated = post("/api/calibration/baseline");
    ASSERT_EQ(calibrated.status, 200) << calibrated.body;
    ASSERT_TRUE(area_empty(server_.get("/api/sim").json())) << "the first object came during the calibration";
    const double baseline_mm = calibrated.json()["baseline_mm"].get<double>();
    ASSERT_GT(baseline_mm, config["thresholds"]["baseline_mm"].get<double>() + 15);

    reconnect();
    const auto after = server_.get("/api/poses").json();
    EXPECT_NEAR(after["thresholds"]["baseline_mm"].get<double>(), baseline_mm, 0.1);
    EXPECT_NEAR(after["poses"]["measure"]["grip_mm"][2].get<double>(), pose["z_mm"].get<double>() + 20, 0.5);

    const auto id = run_job_to_completion(1);
    const auto rows = server_.get("/api/objects?job=" + std::to_string(id)).json()["rows"];
    ASSERT_EQ(rows.size(), 1u);
    const auto& row = rows[0];
    EXPECT_NEAR(row["height_mm"].get<double>() + row["distance_mm"].get<double>(), baseline_mm, 0.2) << row;
    // Measured from the raised pose against the raised baseline: the object's real height.
    const auto truth = server_.get("/api/sim").json();
    bool found = false;
    for (const auto& object : truth["objects"]) {
        if (object["place"] != "bin") continue;
        if (std::abs(object["height_mm"].get<double>() - row["height_mm"].get<double>()) < 5) found = true;
    }
    EXPECT_TRUE(found) << "no sorted object in the simulator is " << row["height_mm"] << " mm tall: " << truth["objects"];
    // The job ends back at the measure pose: the taught one, as the simulator's servos stand.
    const auto arm = server_.get("/api/arm/model").json();
    const auto pulses = joint_pulses(at_measure);
    for (std::size_t i = 0; i < pulses.size(); ++i) {
        const auto channel = arm["joints"][i]["channel"].get<std::size_t>();
        EXPECT_NEAR(truth["servos"][channel]["position_us"].get<double>(), pulses[i], 1.0) << "joint " << i;
    }
}

// A clean `armd serve --sim`: the one reset is the board's start when the port first opened (DTR
// rose), and nothing was lost, resent or refused. A reconnect with DTR held resets nothing and
// times nothing out; the status report the board was sending as the port closed may arrive cut
// (one bad_crc), which is why bad_crc is checked at the start only.
TEST_F(Reconnect, ACleanStartAndAReconnectCountNoFault) {
    const auto counters = [&] { return server_.get("/api/status").json()["device"]["counters"]; };
    const auto start = counters();
    EXPECT_EQ(start["resets"], 1) << start;
    for (const char* fault : {"timeouts", "resends", "bad_crc", "firmware_errors"})
        EXPECT_EQ(start[fault], 0) << fault << " in " << start;
    reconnect();
    const auto after = counters();
    EXPECT_EQ(after["resets"], 1) << after;
    for (const char* fault : {"timeouts", "resends", "firmware_errors"})
        EXPECT_EQ(after[fault], 0) << fault << " in " << after;
}

}  // namespace
}  // namespace armd::app::test
