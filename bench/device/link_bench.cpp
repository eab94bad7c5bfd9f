// The link's round trip (command sent -> ok received) over a pty to armsim at time factor 1, and
// how much of the 115,200-baud line the default reports take. Prints its figures.
#include <boost/asio/co_spawn.hpp>
#include <boost/asio/detached.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>

#include "arm/config_loader.hpp"
#include "device/device.hpp"
#include "device/line_framing.hpp"
#include "sim/sim_host.hpp"

namespace {

using namespace armd;
using namespace std::chrono_literals;
namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

constexpr int kRoundTrips = 300;
constexpr auto kIdleWindow = 5s;
constexpr double kLineBytesPerSecond = 115200.0 / 10.0;  // 8N1: ten bits a byte

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

asio::awaitable<void> measure(device::Device& device, sim::SimHost& sim, asio::io_context& io, int report_ms) {
    device.start();
    if (!(co_await device.wait_ready(10s)).ok()) {
        std::cerr << "no link: " << device.state().reason << "\n";
        co_return;
    }
    std::vector<double> trips;
    for (int i = 0; i < kRoundTrips; ++i) {
        const auto sent = Clock::now();
        const auto r = co_await device.send(i % 2 ? "#0P1500" : "Q");
        if (r.ok()) trips.push_back(ms(Clock::now() - sent));
    }
    std::sort(trips.begin(), trips.end());
    const auto at = [&](double q) { return trips[static_cast<std::size_t>(q * (trips.size() - 1))]; };
    std::cout << "round trip over pty, " << trips.size() << " commands: min " << at(0) << " ms, median " << at(0.5)
              << " ms, p99 " << at(0.99) << " ms, max " << trips.back() << " ms\n";
    // The simulator paces the line at 115200 baud: the round trip holds the bytes' own time.
    const double wire_ms = (device::frame_command(100, "#0P1500").size() + std::string("ok N100*XXXX\r\n").size()) /
                           kLineBytesPerSecond * 1000.0;
    std::cout << "of which the wire at 115200 baud: " << wire_ms << " ms per #0P1500 round trip, the simulator's steps"
                 " up to 2 ms\n";

    const auto before = sim.call([](sim::Simulator& s) { return s.line_counters(); });
    const auto start = Clock::now();
    asio::steady_timer idle(io, kIdleWindow);
    co_await idle.async_wait(asio::use_awaitable);
    const auto after = sim.call([](sim::Simulator& s) { return s.line_counters(); });
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const double to_host = static_cast<double>(after.to_host - before.to_host) / seconds;
    const double from_host = static_cast<double>(after.from_host - before.from_host) / seconds;
    std::cout << "idle line use at $R=" << report_ms << " ms with IR push: board->host " << to_host << " B/s ("
              << 100.0 * to_host / kLineBytesPerSecond << " % of 115200 baud), host->board " << from_host << " B/s ("
              << 100.0 * from_host / kLineBytesPerSecond << " %)\n";
    device.stop();
}

}  // namespace

int main() {
    auto arm = arm::load_arm_config(ARMD_CONFIG_DIR "/al5d.json").value();
    std::ifstream config(ARMD_CONFIG_DIR "/al5d.json");
    auto sensor = sensor::sensor_model_from_config(nlohmann::json::parse(config)).value();
    sim::SimHost sim(arm, sensor, sim::load_scenario(ARMD_CONFIG_DIR "/scenarios/empty-area.json").value(), {});
    asio::io_context io;
    device::DeviceOptions options;
    options.url = sim.pty_path();
    options.settings = device::board_settings_from_arm(arm);
    device::Device device(io.get_executor(), options, arm, sensor);
    asio::co_spawn(io, measure(device, sim, io, options.settings.report_ms), [&](std::exception_ptr) { io.stop(); });
    io.run();
}
