// A short mode-2 job end to end: WS transitions and objects, its rows in the history with
// stats and CSV, its figures on /metrics, 409 while it runs; SIGTERM during a job exits 0 and
// records it stopped.
#include <gtest/gtest.h>

#include <algorithm>

#include "metrics_text.hpp"
#include "serve_process.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

std::string job_status(ServeProcess& server, std::int64_t id) {
    return server.get("/api/jobs/" + std::to_string(id)).json().value("status", "");
}

TEST(Jobs, ShortModeTwoJobSortsAndIsLogged) {
    ServeProcess server;
    WebSocket ws;
    ASSERT_TRUE(ws.connect(server.port(), server.origin()));
    ws.send({{"type", "auth"}, {"token", server.token()}});
    ASSERT_TRUE(ws.read_topic("auth_ok"));
    ws.send({{"type", "subscribe"}, {"topics", {"job", "object"}}});
    const auto lease = server.take_lease();
    const auto started = server.post("/api/jobs", {{"mode", 2}, {"count", 3}}, lease);
    ASSERT_EQ(started.status, 201) << started.body;
    const auto id = started.json()["id"].get<std::int64_t>();
    EXPECT_EQ(server.post("/api/jobs", {{"mode", 1}}, lease).status, 409);
    EXPECT_EQ(server.post("/api/move/joints", {{"angles_deg", {0, 90, -90, 0, 0}}}, lease).code(), "job_running");
    ASSERT_TRUE(ws.read_topic("object", std::chrono::seconds(90))) << "no sorted object pushed";
    ASSERT_TRUE(eventually([&] { return job_status(server, id) == "completed"; }, std::chrono::seconds(120)));

    const auto page = server.get("/api/objects?job=" + std::to_string(id) + "&order=asc").json();
    EXPECT_EQ(page["total"], 3);
    ASSERT_EQ(page["rows"].size(), 3u);
    EXPECT_EQ(page["rows"][0]["mode"], 2);
    const auto destination = page["rows"][0]["destination"].get<std::string>();
    EXPECT_TRUE(destination == "bucket_left" || destination == "bucket_right") << destination;

    const auto stats = server.get("/api/objects/stats?bin_mm=10&job=" + std::to_string(id)).json();
    EXPECT_EQ(stats["counts"]["total"], 3);
    EXPECT_FALSE(stats["histogram"].empty());
    EXPECT_GT(stats["mean_mm"].get<double>(), 0);

    const auto csv = server.get("/api/objects.csv?job=" + std::to_string(id));
    EXPECT_EQ(csv.content_type.rfind("text/csv", 0), 0u);
    EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 4) << csv.body;

    const auto jobs = server.get("/api/jobs").json();
    EXPECT_GE(jobs["total"].get<int>(), 1);
    EXPECT_EQ(jobs["rows"][0]["counts"]["sorted"], 3);
    EXPECT_EQ(server.post("/api/jobs/" + std::to_string(id) + "/pause", nullptr, lease).code(), "job_not_running");

    const auto metrics = server.get("/metrics").body;
    EXPECT_EQ(metric_sample(metrics, "armd_jobs_total{status=\"completed\"}"), 1.0) << metrics;
    const auto placed = [&](const std::string& height_class) {
        const auto series = "armd_objects_sorted_total{class=\"" + height_class + "\",outcome=\"placed\"}";
        return metric_sample(metrics, series).value_or(-1);
    };
    EXPECT_EQ(placed("short") + placed("tall"), 3.0);
    EXPECT_EQ(metric_sample(metrics, "armd_sort_cycle_seconds_count"), 3.0);
    EXPECT_GT(metric_sample(metrics, "armd_sort_cycle_seconds_sum"), 0.0);
}

TEST(Jobs, PauseResumeAndAbortOverHttp) {
    ServeProcess server;
    const auto lease = server.take_lease();
    const auto started = server.post("/api/jobs", {{"mode", 1}, {"count", 5}}, lease);
    ASSERT_EQ(started.status, 201) << started.body;
    const auto path = "/api/jobs/" + std::to_string(started.json()["id"].get<std::int64_t>());
    ASSERT_EQ(server.post(path + "/pause", nullptr, lease).status, 200);
    ASSERT_TRUE(eventually([&] { return server.get(path).json()["status"] == "paused"; }, std::chrono::seconds(60)));
    ASSERT_EQ(server.post(path + "/resume", nullptr, lease).status, 200);
    // Abort is estop-level: any authenticated client, lease or not.
    const auto aborted = server.post(path + "/abort");
    ASSERT_EQ(aborted.status, 200) << aborted.body;
    EXPECT_TRUE(eventually([&] { return server.get(path).json()["status"] == "aborted"; }));
}

TEST(Jobs, SigtermStopsTheJobAndExitsZero) {
    std::filesystem::path dir;
    std::int64_t id = 0;
    {
        ServeProcess server;
        const auto lease = server.take_lease();
        const auto started = server.post("/api/jobs", {{"mode", 2}, {"count", 20}}, lease);
        ASSERT_EQ(started.status, 201) << started.body;
        id = started.json()["id"].get<std::int64_t>();
        ASSERT_TRUE(eventually([&] { return server.get("/api/jobs/" + std::to_string(id)).json()["step"] != "starting"; }));
        EXPECT_EQ(server.terminate(), 0);
        server.keep_dir();
        dir = server.dir();
    }
    ServeProcess again({}, dir);
    EXPECT_EQ(job_status(again, id), "stopped");
    again.terminate();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
}

}  // namespace
}  // namespace armd::app::test
