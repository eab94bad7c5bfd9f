#include "doctor/board_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unistd.h>

#include "flash/serial_port_access.hpp"

namespace armd::doctor {

namespace asio = boost::asio;
using namespace std::chrono_literals;

namespace {

constexpr auto kBoardWait = 10s;    // the bootloader's second and the handshake
constexpr std::size_t kSamples = 40;  // about 1.5 s of the sensor's 38 ms conversions
// Six times the GP2Y0A21's typical output ripple (its datasheet's figure, as the simulator's).
constexpr double kNoisyVolts = 0.05;

Check fail(std::string name, std::string found, std::string fix) {
    return {std::move(name), false, std::move(found), std::move(fix)};
}
Check pass(std::string name, std::string found) { return {std::move(name), true, std::move(found), {}}; }

Check firmware_check(const device::BannerLine& banner, const Expectations& expected) {
    if (!expected.firmware_version) return pass("firmware", "armd firmware " + banner.firmware_version);
    if (banner.firmware_version == *expected.firmware_version) {
        return pass("firmware", "armd firmware " + banner.firmware_version + ", the version this armd ships");
    }
    return fail("firmware", "armd firmware " + banner.firmware_version + "; this armd ships " + *expected.firmware_version,
                "flash it: armd firmware flash (or the page's Firmware panel)");
}

Check reset_check(const device::BannerLine& banner) {
    const std::string& cause = banner.reset_cause;
    if (cause == "brownout") {
        return fail("reset_cause", "the board last restarted from a brown-out",
                    "the supply sagged when the servos drew current: a stronger servo supply, the power jumper "
                    "apart (logic from USB), shorter and thicker leads");
    }
    if (cause == "watchdog") {
        return fail("reset_cause", "the board last restarted from its watchdog (the firmware hung)",
                    "note what the arm was doing and report it; power the board off and on if it keeps resetting");
    }
    return pass("reset_cause", "the board last started from " + cause);
}

asio::awaitable<Check> settings_check(device::Device& device, const Expectations& expected) {
    const auto reply = co_await device.send("$$");
    if (!reply) co_return fail("settings", "the board did not list its settings: " + reply.error().message, "check the link and run again");
    std::vector<std::string> differ;
    for (const auto& line : expected.settings.saved_lines()) {
        if (std::ranges::find(reply->output, line) == reply->output.end()) differ.push_back(line);
    }
    if (differ.empty()) co_return pass("settings", "the EEPROM holds the config's limits, currents, budget and watchdog");
    std::string list;
    for (const auto& line : differ) list += " " + line;
    co_return fail("settings", "the EEPROM differs from the config at" + list,
                   "reconnect: the link writes the config's settings on every connect; if they do not stay, the EEPROM is worn");
}

asio::awaitable<Check> servos_check(device::Device& device) {
    const auto status = co_await device.query_status();
    if (!status) co_return fail("servos", "no status report: " + status.error().message, "check the link and run again");
    const auto powered = std::ranges::count_if(status->pulses_us, [](std::uint16_t us) { return us != 0; });
    std::string found = std::to_string(powered) + " of " + std::to_string(status->pulses_us.size()) + " servos holding a position";
    if (powered < static_cast<long>(status->pulses_us.size())) found += " (the others limp: wake the arm before jogging)";
    co_return pass("servos", found);
}

asio::awaitable<Check> sensor_check(device::Device& device) {
    // Coarser counts hold a quiet live sensor on one count longer: as many more samples as the
    // measurement's stuck window takes (docs/device.md).
    const bool ssc32u = device.board_kind() == device::BoardKind::ssc32u;
    const int coarser = device::ir_count_span(device.board_kind());
    const auto samples = co_await device.wait_ir_samples(coarser * kSamples, coarser * 5s);
    if (!samples) {
        co_return fail("sensor", "no IR readings: " + samples.error().message,
                       ssc32u ? "check the sensor's three wires (Vo to the SSC-32U's input the URL names, A unless ir=)"
                              : "check the sensor's three wires (Vo to A0)");
    }
    std::vector<double> volts;
    for (const auto& s : *samples) volts.push_back(s.volts);
    const double mean = std::accumulate(volts.begin(), volts.end(), 0.0) / static_cast<double>(volts.size());
    double square = 0.0;
    for (const double v : volts) square += (v - mean) * (v - mean);
    const double spread = std::sqrt(square / static_cast<double>(volts.size()));
    const bool stuck = std::ranges::all_of(*samples, [&](const auto& s) { return s.raw == samples->front().raw; });
    const std::string found = std::to_string(samples->size()) + " readings, " + std::to_string(std::lround(mean * 1000)) +
                              " mV ± " + std::to_string(std::lround(spread * 1000)) + " mV";
    if (stuck) co_return fail("sensor", found + ", every one the same: stuck", "a live sensor's output always ripples: check Vo and its supply");
    if (spread > kNoisyVolts) {
        co_return fail("sensor", found + ": noisy", "check the connector and the ground wire; keep the sensor's leads away from the servo leads");
    }
    co_return pass("sensor", found);
}

}  // namespace

CalibrationState calibration_state(const calibration::ServoCalibrationSection& servos,
                                   const calibration::SensorCalibrationSection& sensor) {
    CalibrationState state;
    state.version = servos.latest_version();
    // The latest of either history: a fit's or an end's.
    const auto fitted = servos.history.empty() ? 0 : servos.history.back().version;
    if (!servos.end_history.empty() && servos.end_history.back().version > fitted)
        state.saved_at = iso_text(servos.end_history.back().at);
    else if (!servos.history.empty())
        state.saved_at = iso_text(servos.history.back().at);
    for (const auto name : arm::kJointNames) {
        if (!servos.servos.contains(std::string(name))) state.unmeasured.emplace_back(name);
        if (servos.ranges.contains(std::string(name))) state.stopped.emplace_back(name);
    }
    state.sensor_version = sensor.latest_version();
    if (!sensor.history.empty()) state.sensor_saved_at = iso_text(sensor.history.back().at);
    return state;
}

Check check_calibration(const CalibrationState& state) {
    std::string servos;
    for (const auto& joint : state.unmeasured) servos += (servos.empty() ? "" : ", ") + joint;
    const std::string servos_found = servos.empty() ? "every servo measured on this arm (version " +
                                                          std::to_string(state.version) + ", " + state.saved_at + ")"
                                                    : servos + " still on the config's nominal figures";
    const std::string sensor_found = state.sensor_version > 0 ? "the IR sensor swept (version " +
                                                                    std::to_string(state.sensor_version) + ", " +
                                                                    state.sensor_saved_at + ")"
                                                              : "the IR sensor on the datasheet's typical curve";
    std::string stopped;
    for (const auto& joint : state.stopped) stopped += (stopped.empty() ? "" : ", ") + joint;
    const std::string stops_found = stopped.empty() ? "" : "; end stops marked on " + stopped;
    const std::string found = servos_found + stops_found + "; " + sensor_found;
    if (!servos.empty())
        return fail("calibration", found, "calibrate them in the page's Calibrate the servos panel, then sweep "
                                          "the sensor (docs/commissioning.md)");
    if (state.sensor_version == 0)
        return fail("calibration", found, "sweep the sensor: the page's Calibrate the IR sensor panel "
                                          "(docs/commissioning.md)");
    return pass("calibration", found);
}

Check check_port(const std::string& port) {
    const auto access = flash::check_port_access(port, ::getpid());
    if (!access) return fail("port", access.error().message, "see docs/commissioning.md, Troubleshooting");
    return pass("port", port + " is there, accessible and free");
}

// An SSC-32U runs Lynxmotion's firmware and keeps none of armd's settings: what armd's firmware
// would have checked on the board, armd now does itself (docs/device.md, "SSC-32U").
std::vector<Check> ssc32u_board_checks(const device::DeviceState& state) {
    return {pass("board", "an SSC-32U answering at " + std::to_string(state.baud) + " baud"),
            pass("firmware", "Lynxmotion firmware " + state.banner->firmware_version + " (armd's firmware is not for this board)"),
            pass("settings", "limits and the current budget enforced by armd before every group; the board keeps none")};
}

asio::awaitable<std::vector<Check>> check_board(device::Device& device, const Expectations& expected) {
    std::vector<Check> checks;
    const auto ready = co_await device.wait_ready(kBoardWait);
    const auto& banner = device.state().banner;
    const bool ssc32u = device.board_kind() == device::BoardKind::ssc32u;
    if (!ready || !banner) {
        checks.push_back(ssc32u ? fail("board", "no SSC-32U answered within 10 s: " + device.state().reason,
                                       "is it the board's port, powered, its baud one of 9600, 38400, 115200?")
                                : fail("board", "no armd firmware answered within 10 s: " + device.state().reason,
                                       "is it the board's port? flash the firmware: armd firmware flash"));
        co_return checks;
    }
    if (ssc32u) {
        checks = ssc32u_board_checks(device.state());
        checks.push_back(co_await servos_check(device));
        checks.push_back(co_await sensor_check(device));
        co_return checks;
    }
    checks.push_back(pass("board", "answering, protocol " + std::to_string(banner->protocol)));
    checks.push_back(firmware_check(*banner, expected));
    checks.push_back(reset_check(*banner));
    checks.push_back(co_await settings_check(device, expected));
    checks.push_back(co_await servos_check(device));
    checks.push_back(co_await sensor_check(device));
    co_return checks;
}

}  // namespace armd::doctor
