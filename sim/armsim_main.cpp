// armsim: the simulated arm behind a pty (and/or TCP). Prints one JSON line when it is ready
// ({"event":"ready","pty":...}), then answers control requests on stdin.
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <fstream>
#include <iostream>

#include "arm/config_loader.hpp"
#include "common/resource_path.hpp"
#include "sim/armsim_options.hpp"
#include "sim/control_channel.hpp"

namespace {

using namespace armd;

int run(const sim::ArmsimOptions& options) {
    auto arm = arm::load_arm_config(options.config);
    if (!arm) throw std::runtime_error(arm.error().message);
    std::ifstream config_file(options.config);
    auto sensor = sensor::sensor_model_from_config(nlohmann::json::parse(config_file));
    if (!sensor) throw std::runtime_error(sensor.error().message);
    auto scenario = sim::load_scenario(options.scenario);
    if (!scenario) throw std::runtime_error(scenario.error().message);
    auto unit = sim::choose_unit(options.unit_file, options.unit_seed, sensor.value());
    if (!unit) throw std::runtime_error(unit.error().message);
    sim::SimOptions sim_options = options.sim;
    sim_options.unit = *unit;

    boost::asio::io_context io;
    sim::Simulator simulator(io, std::move(arm.value()), std::move(sensor.value()), std::move(scenario.value()),
                             sim_options);
    sim::ControlChannel control(io, simulator);
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](auto, int) {
        simulator.stop();
        io.stop();
    });
    simulator.start();
    nlohmann::json ready = {{"event", "ready"}, {"time_factor", simulator.time_factor()}};
    if (options.sim.pty) ready["pty"] = simulator.pty_path();
    if (options.sim.pty_link) ready["link"] = options.sim.pty_link->string();
    if (const auto port = simulator.tcp_port()) ready["tcp"] = "tcp://127.0.0.1:" + std::to_string(*port);
    std::cout << ready.dump() << std::endl;
    io.run();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const auto options = armd::sim::parse_armsim_options({argv + 1, argv + argc},
                                                          armd::resource_path("config", ARMD_CONFIG_DIR));
    if (!options) {
        std::cerr << options.error().message << "\n";
        return options.error().message.starts_with("\n") ? 0 : 2;
    }
    try {
        return run(options.value());
    } catch (const std::exception& e) {
        std::cerr << "armsim: " << e.what() << "\n";
        return 1;
    }
}
