// Keep-out zones through the API against the simulated arm: a zone saved into the config and
// kept over a restart, moves and jogs into it refused before anything is sent (the simulator's
// servos do not stir), the continuous jog stopping short of it, a job refused at its start, and
// the zones the API refuses.
#include <fstream>

#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;

class KeepOut : public ServeSuite {
protected:
    void TearDown() override {
        const json keep_out = server().get("/api/keep-out").json();
        for (const auto& zone : keep_out["zones"]) remove(zone["name"].get<std::string>());
        ServeSuite::TearDown();
    }

    Reply put_zone(const std::string& name, const json& min_mm, const json& max_mm) {
        return http(server().port(), "PUT", "/api/keep-out/zones/" + name, server().auth(lease_),
                    json{{"min_mm", min_mm}, {"max_mm", max_mm}}.dump());
    }
    Reply remove(const std::string& name) {
        return http(server().port(), "DELETE", "/api/keep-out/zones/" + name, server().auth(lease_));
    }
    // What the simulated board is driving each servo to.
    json commanded() {
        json pulses = json::array();
        for (const auto& servo : server().get("/api/sim").json()["servos"]) pulses.push_back(servo["commanded_us"]);
        return pulses;
    }
    double angle(int joint) {
        return server().get("/api/status").json()["joints"][static_cast<std::size_t>(joint)]["angle_deg"].get<double>();
    }
    std::string config_text() {
        std::ifstream in(server().dir() / "al5d.json");
        return {std::istreambuf_iterator<char>(in), {}};
    }
};

TEST_F(KeepOut, AMoveIntoAZoneIsRefusedNamingItAndNothingMoves) {
    home();
    const auto defaults = server().get("/api/keep-out").json();
    EXPECT_TRUE(defaults["table"].get<bool>());
    EXPECT_TRUE(defaults["zones"].empty());
    // A lamp standing where the grip point is asked to go.
    const auto put = put_zone("lamp", {180, -20, 40}, {220, 20, 90});
    ASSERT_EQ(put.status, 200) << put.body;
    ASSERT_EQ(put.json()["zones"].size(), 1u);
    EXPECT_EQ(put.json()["zones"][0]["min_mm"], json({180, -20, 40}));
    EXPECT_NE(config_text().find("\"lamp\""), std::string::npos) << "saved into the config";

    const auto before = commanded();
    const auto refused = post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", -90}});
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_EQ(refused.code(), "keep_out");
    EXPECT_EQ(refused.json()["error"]["zone"], "lamp");
    EXPECT_EQ(refused.json()["error"]["link"], "hand");
    EXPECT_EQ(commanded(), before) << "nothing was sent";
    // The same move once the lamp is gone.
    ASSERT_EQ(remove("lamp").status, 200);
    EXPECT_EQ(post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 100}, {"pitch_deg", -90}}).status, 200);
}

TEST_F(KeepOut, ACartesianJogAndAStepJogAreRefusedToo) {
    const auto up = post("/api/move/pose", {{"x_mm", 200}, {"y_mm", 0}, {"z_mm", 120}, {"pitch_deg", -90}});
    ASSERT_EQ(up.status, 200) << up.body;
    ASSERT_EQ(put_zone("shelf", {150, -60, 30}, {260, 60, 50}).status, 200);
    const auto down = post("/api/jog/cartesian", {{"dz_mm", -50}});
    EXPECT_EQ(down.code(), "keep_out") << down.body;
    EXPECT_EQ(down.json()["error"]["zone"], "shelf");
    EXPECT_EQ(post("/api/jog", {{"joint", "shoulder"}, {"step_deg", -40}}).code(), "keep_out");
    const auto away = post("/api/jog/cartesian", {{"dy_mm", 20}});
    EXPECT_EQ(away.status, 200) << "along it, no nearer, is free: " << away.body;
}

TEST_F(KeepOut, AContinuousJogStopsShortOfAZone) {
    home();
    // A post on the arm's left, in its forearm's swing at about 40 degrees.
    ASSERT_EQ(put_zone("post", {130, 110, 0}, {150, 130, 400}).status, 200);
    const auto start = post("/api/jog/continuous", {{"joint", "base"}, {"direction", 1}, {"speed_deg_s", 30}});
    ASSERT_EQ(start.status, 200) << start.body;
    // Kept alive until the ramp has ended by itself at its clear angle.
    ASSERT_TRUE(eventually([&] {
        post("/api/jog/keepalive");
        return angle(0) > 10 && !server().get("/api/status").json()["joints"][0]["moving"].get<bool>();
    }, std::chrono::seconds(30)));
    const double stopped = angle(0);
    EXPECT_GT(stopped, 15);
    EXPECT_LT(stopped, 40);
    ASSERT_EQ(post("/api/jog/stop").status, 200);
    EXPECT_EQ(post("/api/jog", {{"joint", "base"}, {"step_deg", 10}}).code(), "keep_out");
    EXPECT_EQ(post("/api/jog", {{"joint", "base"}, {"step_deg", -10}}).status, 200);
}

TEST_F(KeepOut, AJobWhosePosesAreInAZoneIsRefusedAtItsStart) {
    home();
    const auto poses = server().get("/api/poses").json();
    const auto& grip = poses["poses"]["bucket_left"]["grip_mm"];
    const double x = grip[0].get<double>(), y = grip[1].get<double>(), z = grip[2].get<double>();
    ASSERT_EQ(put_zone("lid", {x - 20, y - 20, z - 30}, {x + 20, y + 20, z - 5}).status, 200);
    const auto refused = post("/api/jobs", {{"mode", 2}, {"count", 1}});
    EXPECT_EQ(refused.status, 422) << refused.body;
    EXPECT_EQ(refused.code(), "keep_out");
    EXPECT_NE(refused.json()["error"]["message"].get<std::string>().find("bucket_left"), std::string::npos);
    EXPECT_EQ(refused.json()["error"]["zone"], "lid");
}

TEST_F(KeepOut, ZonesTheArmCannotLiveWithAreRefused) {
    home();
    const auto hand = server().get("/api/status").json()["pose"];
    const double x = hand["x_mm"].get<double>(), z = hand["z_mm"].get<double>();
    const auto occupied = put_zone("here", {x - 10, -10, z - 10}, {x + 10, 10, z + 10});
    EXPECT_EQ(occupied.status, 409) << occupied.body;
    EXPECT_EQ(occupied.code(), "zone_occupied");
    EXPECT_EQ(put_zone("inverted", {200, 0, 0}, {100, 10, 10}).code(), "invalid_keep_out");
    EXPECT_EQ(put_zone("base", {-10, -10, 0}, {10, 10, 20}).code(), "invalid_keep_out");
    EXPECT_EQ(put_zone("bad.name", {300, 0, 0}, {310, 10, 10}).code(), "invalid_config");
    EXPECT_EQ(put_zone("short", {300, 0}, {310, 10, 10}).status, 400);
    EXPECT_EQ(remove("nowhere").status, 404);
    EXPECT_TRUE(server().get("/api/keep-out").json()["zones"].empty()) << server().get("/api/keep-out").body;
    EXPECT_EQ(config_text().find("\"here\""), std::string::npos);
}

TEST(KeepOutRestart, AZoneIsKeptOverARestart) {
    auto first = std::make_unique<ServeProcess>();
    const auto lease = first->take_lease();
    const auto put = http(first->port(), "PUT", "/api/keep-out/zones/camera", first->auth(lease),
                          json{{"min_mm", {250, -150, 0}}, {"max_mm", {300, -100, 300}}}.dump());
    ASSERT_EQ(put.status, 200) << put.body;
    const auto dir = first->dir();
    first->keep_dir();
    ASSERT_EQ(first->terminate(), 0);
    first.reset();
    ServeProcess second({}, dir);
    const auto zones = second.get("/api/keep-out").json()["zones"];
    ASSERT_EQ(zones.size(), 1u);
    EXPECT_EQ(zones[0]["name"], "camera");
    EXPECT_EQ(zones[0]["max_mm"], json({300, -100, 300}));
}

}  // namespace
}  // namespace armd::app::test
