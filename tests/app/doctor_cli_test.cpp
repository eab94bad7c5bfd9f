// `armd doctor` from a shell, on a simulated SSC-32U over a real pty: the board URL read as the
// server reads it, the port checked by its path, the SSC-32U's own checks, and a URL's mistakes.
#include <gtest/gtest.h>

#include <fstream>

#include "arm/config_loader.hpp"
#include "command_output.hpp"
#include "sensor/sensor_config.hpp"
#include "sim/sim_host.hpp"

namespace armd::app::test {
namespace {

std::unique_ptr<sim::SimHost> simulated_ssc32u() {
    const std::string file = ARMD_CONFIG_DIR "/al5d.json";
    std::ifstream in(file);
    const auto document = nlohmann::json::parse(in);
    sim::SimOptions options;
    options.board = sim::BoardKind::ssc32u;
    return std::make_unique<sim::SimHost>(arm::load_arm_config(file).value(),
                                          sensor::sensor_model_from_config(document).value(),
                                          sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/default.json").value(), options);
}

TEST(DoctorCli, AnSsc32uUrlIsCheckedAsTheSsc32uOnItsPort) {
    const auto sim = simulated_ssc32u();
    const Output out = armd("doctor --device 'ssc32u:" + sim->pty_path() + "'");
    EXPECT_TRUE(has(out, "\u2713 port: " + sim->pty_path() + " is there")) << out.text;
    EXPECT_TRUE(has(out, "\u2713 board: an SSC-32U answering at 9600 baud")) << out.text;
    EXPECT_TRUE(has(out, "\u2713 firmware: Lynxmotion firmware SSC32-")) << out.text;
    EXPECT_TRUE(has(out, "\u2713 sensor: 160 readings")) << out.text;
    // The shipped config has no servo calibration yet, and says so.
    EXPECT_TRUE(has(out, "\u2717 calibration")) << out.text;
    EXPECT_EQ(out.status, 1) << out.text;
}

TEST(DoctorCli, AMissingPortIsNamedByItsPathAndABadUrlByItsFault) {
    const Output missing = armd("doctor --device 'ssc32u:/dev/armd-doctor-no-such-port'");
    EXPECT_EQ(missing.status, 1) << missing.text;
    EXPECT_TRUE(has(missing, "\u2717 port: ")) << missing.text;
    EXPECT_FALSE(has(missing, "ssc32u:/dev/armd-doctor-no-such-port")) << missing.text;
    const Output bad = armd("doctor --device 'ssc32u:/dev/ttyUSB0?baud=7'");
    EXPECT_EQ(bad.status, 2) << bad.text;
    EXPECT_TRUE(has(bad, "baud")) << bad.text;
}

}  // namespace
}  // namespace armd::app::test
