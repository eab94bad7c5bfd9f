// Flashing through a running armd: what it refuses at once, and what it holds off while a flash
// runs. The simulator's board here is armd's firmware core with no bootloader, so the flash ends
// as it would on such a board: no answer at either speed, and the link back as before
// (tests/flash and tests/browser/firmware.test.mjs flash a real bootloader).
#include <chrono>
#include <thread>

#include "fixture.hpp"

namespace armd::app::test {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

using Firmware = ServeSuite;

TEST_F(Firmware, TheShippedImageAndTheBoardsVersionAreShown) {
    const auto reply = server().get("/api/firmware");
    ASSERT_EQ(reply.status, 200) << reply.body;
    const auto body = json::parse(reply.body);
    EXPECT_EQ(body["shipped"]["version"], "1.0.0");
    EXPECT_GT(body["shipped"]["bytes"].get<int>(), 4000);
    EXPECT_EQ(body["board"]["version"], "1.0.0");
    EXPECT_EQ(body["flash"]["state"], "idle");
}

// The board passes; the servos were never calibrated on this arm, which the last check says.
TEST_F(Firmware, TheBoardsChecksPassOnTheSimulatedArmAndTheMissingCalibrationIsNamed) {
    const auto reply = server().get("/api/doctor");
    ASSERT_EQ(reply.status, 200) << reply.body;
    const auto body = json::parse(reply.body);
    EXPECT_FALSE(body["ok"].get<bool>()) << body.dump(2);
    std::vector<std::string> failed;
    std::vector<std::string> names;
    for (const auto& check : body["checks"]) {
        names.push_back(check["name"]);
        if (!check["ok"].get<bool>()) failed.push_back(check["name"]);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"board", "firmware", "reset_cause", "settings", "servos", "sensor", "calibration"}));
    EXPECT_EQ(failed, std::vector<std::string>{"calibration"}) << body.dump(2);
    const auto& calibration = body["checks"][6];
    EXPECT_EQ(calibration["found"], "base, shoulder, elbow, wrist, wrist_rotate still on the config's nominal figures; "
                                     "the IR sensor on the datasheet's typical curve");
    EXPECT_NE(calibration["fix"].get<std::string>().find("Calibrate the servos"), std::string::npos);
}

TEST_F(Firmware, APortThatIsNotThereIsRefusedAtOnce) {
    const auto reply = post("/api/firmware/flash", {{"port", "/dev/ttyUSB-armd-none"}});
    ASSERT_EQ(reply.status, 422) << reply.body;
    EXPECT_EQ(json::parse(reply.body)["error"]["code"], "no_such_port");
    EXPECT_EQ(json::parse(server().get("/api/firmware").body)["flash"]["state"], "idle");
}

TEST_F(Firmware, ASpeedNoBootloaderUsesIsRefused) {
    const auto reply = post("/api/firmware/flash", {{"baud", 9600}});
    ASSERT_EQ(reply.status, 400) << reply.body;
}

// While the flash runs, the link is avrdude's: a second flash and a reconnect wait. Afterwards
// the outcome names both speeds tried, and the link is back.
TEST_F(Firmware, AFlashHoldsTheLinkUntilItEndsAndThenGivesItBack) {
    const auto started = post("/api/firmware/flash", json::object());
    ASSERT_EQ(started.status, 202) << started.body;
    EXPECT_EQ(json::parse(started.body)["state"], "flashing");
    const auto again = post("/api/firmware/flash", json::object());
    EXPECT_EQ(again.status, 409) << again.body;
    EXPECT_EQ(json::parse(again.body)["error"]["code"], "flash_running");
    const auto reconnect = post("/api/connection", {{"url", "/dev/null"}});
    EXPECT_EQ(reconnect.status, 409) << reconnect.body;
    EXPECT_EQ(json::parse(reconnect.body)["error"]["code"], "flash_running");

    json flash;
    const auto deadline = std::chrono::steady_clock::now() + 60s;
    do {
        std::this_thread::sleep_for(200ms);
        // With the lease's id, which renews it: the flash outlasts the lease's 10 s.
        flash = json::parse(http(server().port(), "GET", "/api/firmware", server().auth(lease_)).body)["flash"];
    } while (flash["state"] == "flashing" && std::chrono::steady_clock::now() < deadline);
    ASSERT_EQ(flash["state"], "failed") << flash.dump();
    EXPECT_EQ(flash["error"]["code"], "not_in_sync");
    EXPECT_NE(flash["error"]["message"].get<std::string>().find("57600 and 115200 baud"), std::string::npos);
    EXPECT_TRUE(flash["finished_at"].is_string());

    json link;
    const auto back = std::chrono::steady_clock::now() + 15s;
    do {
        std::this_thread::sleep_for(100ms);
        link = json::parse(server().get("/api/status").body)["link"];
    } while (link["state"] != "ready" && std::chrono::steady_clock::now() < back);
    EXPECT_EQ(link["state"], "ready") << link.dump();
}

}  // namespace
}  // namespace armd::app::test
