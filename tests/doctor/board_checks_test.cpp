// The board's checks against the simulator's board through a real pty: a healthy board passes
// them all; each fault a real arm has (a stuck or noisy sensor, old firmware, an EEPROM that does
// not hold the config) fails its own check with what to do.
#include <algorithm>

#include "../device/link_rig.hpp"
#include "doctor/board_checks.hpp"

namespace armd::doctor {
namespace {

using device::testing::LinkRig;
namespace asio = boost::asio;

Expectations as_configured(const LinkRig& rig) {
    Expectations expected;
    expected.firmware_version = "1.0.0";
    expected.settings = device::testing::test_options(rig.link_path.string()).settings;
    return expected;
}

const Check* find(const std::vector<Check>& checks, const std::string& name) {
    const auto it = std::ranges::find(checks, name, &Check::name);
    return it == checks.end() ? nullptr : &*it;
}

std::vector<std::string> failed(const std::vector<Check>& checks) {
    std::vector<std::string> names;
    for (const auto& check : checks) {
        if (!check.ok) names.push_back(check.name);
    }
    return names;
}

TEST(BoardChecks, AHealthyBoardPassesEveryCheck) {
    LinkRig rig;
    EXPECT_TRUE(check_port(rig.link_path.string()).ok);
    rig.run([&]() -> asio::awaitable<void> {
        rig.device.start();
        const auto checks = co_await check_board(rig.device, as_configured(rig));
        EXPECT_EQ(checks.size(), 6u);
        EXPECT_EQ(failed(checks), std::vector<std::string>{});
        const auto* servos = find(checks, "servos");
        CO_ASSERT_TRUE(servos != nullptr);
        EXPECT_NE(servos->found.find("0 of 6 servos"), std::string::npos) << servos->found;
    });
}

TEST(BoardChecks, AStuckOrNoisySensorFailsTheSensorCheckOnly) {
    for (const auto fault : {sim::SensorFault::stuck, sim::SensorFault::noisy}) {
        LinkRig rig;
        rig.sim.call([fault](sim::Simulator& s) {
            s.set_sensor_fault(fault);
            return 0;
        });
        rig.run([&]() -> asio::awaitable<void> {
            rig.device.start();
            const auto checks = co_await check_board(rig.device, as_configured(rig));
            EXPECT_EQ(failed(checks), std::vector<std::string>{"sensor"});
            const auto* sensor = find(checks, "sensor");
            CO_ASSERT_TRUE(sensor != nullptr);
            EXPECT_NE(sensor->found.find(fault == sim::SensorFault::stuck ? "stuck" : "noisy"), std::string::npos) << sensor->found;
            EXPECT_FALSE(sensor->fix.empty());
        });
    }
}

TEST(BoardChecks, OtherFirmwareAndOtherSettingsAreNamed) {
    LinkRig rig;
    Expectations expected = as_configured(rig);
    expected.firmware_version = "2.0.0";
    expected.settings.budget_ma = 1500;  // the board holds the link's 2250
    rig.run([&]() -> asio::awaitable<void> {
        rig.device.start();
        const auto checks = co_await check_board(rig.device, expected);
        EXPECT_EQ(failed(checks), (std::vector<std::string>{"firmware", "settings"}));
        EXPECT_NE(find(checks, "firmware")->found.find("this armd ships 2.0.0"), std::string::npos);
        EXPECT_NE(find(checks, "settings")->found.find("$B=1500"), std::string::npos) << find(checks, "settings")->found;
    });
}

TEST(BoardChecks, ASilentPortEndsTheChecksAtTheBoard) {
    LinkRig rig;
    rig.sim.call([](sim::Simulator& s) {
        s.set_line_faults(0.0, 1.0);  // every byte lost: a port with nothing behind it
        return 0;
    });
    rig.run([&]() -> asio::awaitable<void> {
        rig.device.start();
        const auto checks = co_await check_board(rig.device, as_configured(rig));
        CO_ASSERT_TRUE(checks.size() == 1u);
        EXPECT_EQ(checks[0].name, "board");
        EXPECT_FALSE(checks[0].ok);
    });
}

TEST(BoardChecks, AMissingPortIsNamedBeforeAnythingOpensIt) {
    const auto check = check_port("/dev/ttyUSB-armd-none");
    EXPECT_FALSE(check.ok);
    EXPECT_NE(check.found.find("no such port"), std::string::npos) << check.found;
}

// Kept in the config, not on the board: what is checked is that every joint was measured and
// the sensor swept.
TEST(CalibrationCheck, EveryJointMeasuredAndTheSensorSweptPassesAndWhatIsMissingIsNamed) {
    calibration::ServoCalibrationSection section;
    calibration::SensorCalibrationSection sensor;
    for (const auto name : {"base", "shoulder"}) section.servos[name] = {1500, 573, 1};
    const auto partial = check_calibration(calibration_state(section, sensor));
    EXPECT_FALSE(partial.ok);
    EXPECT_EQ(partial.found, "elbow, wrist, wrist_rotate still on the config's nominal figures; the IR sensor on the "
                             "datasheet's typical curve");
    for (const auto name : {"elbow", "wrist", "wrist_rotate"}) section.servos[name] = {1500, 573, 1};
    calibration::CalibrationRecord latest;
    latest.version = 7;
    latest.at = parse_iso("2026-12-17T19:02:11Z").value();
    section.history.push_back(latest);
    const auto servos_only = check_calibration(calibration_state(section, sensor));
    EXPECT_FALSE(servos_only.ok);
    EXPECT_NE(servos_only.fix.find("sweep the sensor"), std::string::npos) << servos_only.fix;
    sensor.gain = 0.95;
    sensor.history.push_back({.version = 2, .at = parse_iso("2026-12-17T20:02:11Z").value(), .fit = {}, .arm_time_s = 20});
    const auto full = check_calibration(calibration_state(section, sensor));
    EXPECT_TRUE(full.ok) << full.found;
    EXPECT_EQ(full.found, "every servo measured on this arm (version 7, 2026-12-17T19:02:11.000Z); the IR sensor "
                          "swept (version 2, 2026-12-17T20:02:11.000Z)");
    // End stops are reported, not required; the latest record dates the servos' calibration.
    section.ranges["elbow"] = {900, 2400};
    section.end_history.push_back({.version = 8, .at = parse_iso("2026-12-17T21:00:00Z").value(), .joint = "elbow",
                                   .end = calibration::End::min, .stop_us = 870, .before = {750, 2400}, .after = {900, 2400}});
    const auto stopped = check_calibration(calibration_state(section, sensor));
    EXPECT_TRUE(stopped.ok) << stopped.found;
    EXPECT_EQ(stopped.found, "every servo measured on this arm (version 8, 2026-12-17T21:00:00.000Z); end stops marked "
                             "on elbow; the IR sensor swept (version 2, 2026-12-17T20:02:11.000Z)");
}

}  // namespace
}  // namespace armd::doctor
