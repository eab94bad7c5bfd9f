// From the box to the first sort on simulated arms built unlike the config (--unit-seed): the
// servos calibrated as an operator does it, the IR sensor swept with the arm as the gauge, then,
// after a restart that must keep both, the hidden-kind check: ten objects from 12 to 84 mm tall,
// each in its class's bin with its height within 2 mm. With the nominal config the same units
// misplace or miss objects (docs/simulator.md "Units").
#include <cmath>
#include <iostream>

#include "fixture.hpp"
#include "servo_operator.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

const std::string kEmptyArea = ARMD_CONFIG_DIR "/scenarios/empty-area.json";
const std::string kHiddenKinds = ARMD_CONFIG_DIR "/scenarios/hidden-kinds.json";
constexpr int kObjects = 10;
constexpr double kTallAboveMm = 38;  // the baseline's 138 mm less the 100 mm tall threshold

json sweep_when_done(ServeProcess& server) {
    json sweep;
    EXPECT_TRUE(eventually(
        [&] {
            sweep = server.get("/api/calibration/sensor").json()["sweep"];
            return sweep["state"] != "sweeping";
        },
        std::chrono::seconds(120)));
    return sweep;
}

// The sweep, its fit against the unit's true sensor, and the figures for the docs.
void sweep_sensor(ServeProcess& server, const std::string& lease, const std::string& label) {
    const auto started = server.post("/api/calibration/sensor/sweep", nullptr, lease);
    ASSERT_EQ(started.status, 202) << started.body;
    const json sweep = sweep_when_done(server);
    ASSERT_EQ(sweep["state"], "succeeded") << sweep.dump(2);
    const json& record = sweep["record"];
    const json truth = server.get("/api/sim").json()["unit"]["sensor"];
    std::cout << label << " sensor: gain " << record["gain"] << " (true " << truth["gain"] << "), offset "
              << record["offset_v"] << " V (true " << truth["offset_v"] << "), error rms " << record["rms_error_mm"]
              << " mm, max " << record["max_error_mm"] << " mm over " << record["points"].size() << " points, fold "
              << record["fold_mm"] << " mm, " << record["arm_time_s"] << " s of arm time, baseline "
              << sweep["baseline_mm"] << " mm\n";
    EXPECT_NEAR(record["gain"].get<double>(), truth["gain"].get<double>(), 0.03) << label;
    EXPECT_NEAR(record["offset_v"].get<double>(), truth["offset_v"].get<double>(), 0.03) << label;
    EXPECT_LT(record["max_error_mm"].get<double>(), 3.0) << label;
    EXPECT_LT(record["arm_time_s"].get<double>(), 60.0) << label << ": the sweep's goal is under a minute of arm time";
    // The empty area is 138 mm below the measure pose, however the unit's sensor reads it.
    EXPECT_NEAR(sweep["baseline_mm"].get<double>(), 138.0, 2.0) << label;
}

void expect_sorted_right(ServeProcess& server, std::int64_t job, const std::string& label) {
    const auto rows = server.get("/api/objects?job=" + std::to_string(job) + "&order=asc&limit=100").json()["rows"];
    const auto objects = server.get("/api/sim").json()["objects"];
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(kObjects)) << label;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double height = objects[i]["height_mm"].get<double>();
        const bool tall = height > kTallAboveMm;
        std::cout << label << " object of " << height << " mm: measured " << rows[i]["height_mm"] << " mm, "
                  << rows[i]["class"] << ", in " << objects[i]["location"] << "\n";
        EXPECT_NEAR(rows[i]["height_mm"].get<double>(), height, 2.0) << label << ", object " << i;
        EXPECT_EQ(rows[i]["class"], tall ? "tall" : "short") << label << ", object " << i;
        EXPECT_EQ(rows[i]["outcome"], "placed") << label << ", object " << i;
        EXPECT_EQ(objects[i]["location"], tall ? "right" : "left") << label << ", object " << i;
    }
}

// Taught after the calibration, as an operator does: the shipped bucket poses stand at the base's
// ±90°, which a base servo whose horn sits a few degrees off cannot reach within its pulse range.
void teach_buckets(ServeProcess& server, const std::string& lease) {
    Operator op(server, lease);
    ASSERT_EQ(server.post("/api/gripper", {{"opening_mm", 32}}, lease).status, 200);
    for (const auto& [name, y_mm] : {std::pair{"bucket_left", 200.0}, std::pair{"bucket_right", -200.0}}) {
        const auto moved = server.post("/api/move/pose", {{"x_mm", 40}, {"y_mm", y_mm}, {"z_mm", 110}, {"pitch_deg", -90}}, lease);
        ASSERT_EQ(moved.status, 200) << moved.body;
        op.settle();
        const auto taught = server.post(std::string("/api/poses/") + name + "/teach", nullptr, lease);
        ASSERT_EQ(taught.status, 200) << taught.body;
    }
}

class Commissioning : public ::testing::TestWithParam<unsigned> {};

// The optional check with a gauge block: the scenario's first object, a 12 mm cylinder, once the
// feeder has stood it on the area, measured as a sort would before the job sorts it.
void check_gauge(ServeProcess& server, const std::string& lease, const std::string& label) {
    ASSERT_TRUE(eventually([&] {
        const auto objects = server.get("/api/sim").json()["objects"];
        return !objects.empty() && objects[0]["place"] == "sorting_area";
    }));
    const auto checked = server.post("/api/calibration/sensor/check", {{"height_mm", 12}}, lease);
    ASSERT_EQ(checked.status, 200) << checked.body;
    const auto check = checked.json();
    std::cout << label << ": a 12 mm gauge reads " << check["measured_mm"] << " mm\n";
    EXPECT_LT(std::abs(check["error_mm"].get<double>()), 2.0) << check.dump();
    EXPECT_TRUE(check["within_tolerance"].get<bool>());
    EXPECT_EQ(check["sweep_version"], 1);
    EXPECT_EQ(server.get("/api/calibration/sensor").json()["checks"].size(), 1u);
}

TEST_P(Commissioning, AfterTheServosAndTheSensorAreCalibratedEveryObjectIsSortedAndMeasuredRight) {
    const std::string label = "unit " + std::to_string(GetParam());
    const std::vector<std::string> unit = {"--unit-seed", std::to_string(GetParam())};
    std::vector<std::string> args = unit;
    args.insert(args.end(), {"--scenario", kEmptyArea});
    ServeProcess server(args);
    const std::string lease = server.take_lease();
    Operator op(server, lease);
    for (int joint = 0; joint < 5; ++joint) op.calibrate(joint);
    sweep_sensor(server, lease, label);
    if (HasFatalFailure()) return;
    // No block on the area yet: nothing to check, and nothing kept.
    EXPECT_EQ(server.post("/api/calibration/sensor/check", {{"height_mm", 12}}, lease).code(), "gauge_not_seen");
    server.keep_dir();
    const auto dir = server.dir();
    ASSERT_EQ(server.terminate(), 0);

    args = unit;
    args.insert(args.end(), {"--scenario", kHiddenKinds});
    ServeProcess sorting(args, dir);
    EXPECT_EQ(sorting.get("/api/calibration/sensor").json()["version"], 1);
    const std::string lease_again = sorting.take_lease();
    teach_buckets(sorting, lease_again);
    if (HasFatalFailure()) return;
    check_gauge(sorting, lease_again, label);
    const auto started = sorting.post("/api/jobs", {{"mode", 2}, {"count", kObjects}}, lease_again);
    ASSERT_EQ(started.status, 201) << started.body;
    const auto id = started.json()["id"].get<std::int64_t>();
    std::string status;
    ASSERT_TRUE(eventually(
        [&] {
            status = sorting.get("/api/jobs/" + std::to_string(id)).json()["status"].get<std::string>();
            return status != "running" && status != "starting";
        },
        std::chrono::seconds(240)));
    ASSERT_EQ(status, "completed") << sorting.get("/api/jobs/" + std::to_string(id)).body;
    expect_sorted_right(sorting, id, label);
}

INSTANTIATE_TEST_SUITE_P(SeededUnits, Commissioning, ::testing::Values(1u, 2u, 3u, 4u, 5u));

class SensorSweepRefusals : public ServeSuite {};

TEST_F(SensorSweepRefusals, ASweepNeedsTheLeaseAndOneAtATime) {
    const auto other = server().post("/api/calibration/sensor/sweep");
    EXPECT_EQ(other.status, 409) << other.body;
    EXPECT_EQ(other.code(), "lease_held");
    const auto first = post("/api/calibration/sensor/sweep");
    ASSERT_EQ(first.status, 202) << first.body;
    EXPECT_EQ(first.json()["state"], "sweeping");
    const auto second = post("/api/calibration/sensor/sweep");
    EXPECT_EQ(second.status, 409) << second.body;
    EXPECT_EQ(second.code(), "sweep_running");
    EXPECT_EQ(post("/api/jobs", {{"mode", 1}}).code(), "job_running");
    EXPECT_EQ(post("/api/calibration/sensor/check", {{"height_mm", 20}}).code(), "sweep_running");
    const auto tall = post("/api/calibration/sensor/check", {{"height_mm", 400}});
    EXPECT_EQ(tall.status, 400) << tall.body;
    EXPECT_NE(tall.body.find("height_mm"), std::string::npos) << tall.body;
    // The e-stop ends the sweep where it stands; nothing is saved.
    ASSERT_EQ(post("/api/estop").status, 200);
    const json sweep = sweep_when_done(server());
    EXPECT_EQ(sweep["state"], "failed");
    EXPECT_EQ(server().get("/api/calibration/sensor").json()["version"], 0);
}

}  // namespace
}  // namespace armd::app::test
