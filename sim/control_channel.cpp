#include "sim/control_channel.hpp"

#include <boost/asio/read_until.hpp>
#include <iostream>
#include <unistd.h>

namespace armd::sim {
namespace {

nlohmann::json ok() { return {{"ok", true}}; }
nlohmann::json refused(const std::string& why) { return {{"ok", false}, {"error", why}}; }

}  // namespace

nlohmann::json apply_control(Simulator& simulator, const nlohmann::json& request) {
    const auto cmd = request.value("cmd", std::string());
    if (cmd == "truth") return {{"ok", true}, {"truth", simulator.truth()}};
    if (cmd == "reset") {
        simulator.reset_board();
        return ok();
    }
    if (cmd == "unplug") {
        if (request.contains("ms")) simulator.unplug_for(std::chrono::milliseconds(request.at("ms").get<int>()));
        else simulator.set_unplugged(true);
        return ok();
    }
    if (cmd == "plug") {
        simulator.set_unplugged(false);
        return ok();
    }
    if (cmd == "line") {
        const double garbage = request.value("garbage", 0.0);
        const double drop = request.value("drop", 0.0);
        if (garbage < 0 || garbage > 1 || drop < 0 || drop > 1) return refused("rates must be 0..1");
        simulator.set_line_faults(garbage, drop);
        return ok();
    }
    if (cmd == "inject") {
        const auto bytes = request.value("bytes", std::string());
        if (bytes.empty()) return refused("inject needs \"bytes\": what the other writer sends");
        simulator.inject(bytes);
        return ok();
    }
    if (cmd == "sensor") {
        const auto fault = request.value("fault", std::string("none"));
        if (fault == "none") simulator.set_sensor_fault(SensorFault::none);
        else if (fault == "stuck") simulator.set_sensor_fault(SensorFault::stuck);
        else if (fault == "noisy") simulator.set_sensor_fault(SensorFault::noisy);
        else return refused("fault must be none, stuck or noisy");
        return ok();
    }
    return refused("unknown cmd \"" + cmd + "\": truth, reset, unplug, plug, line, inject, sensor");
}

ControlChannel::ControlChannel(boost::asio::io_context& io, Simulator& simulator) : simulator_(simulator) {
    boost::system::error_code ec;
    input_.emplace(io);
    input_->assign(::dup(STDIN_FILENO), ec);
    if (ec) {
        input_.reset();
        return;
    }
    read_line();
}

void ControlChannel::read_line() {
    boost::asio::async_read_until(*input_, buffer_, '\n', [this](boost::system::error_code ec, std::size_t n) {
        if (ec) return;
        std::string line(boost::asio::buffers_begin(buffer_.data()), boost::asio::buffers_begin(buffer_.data()) + n);
        buffer_.consume(n);
        nlohmann::json reply;
        try {
            reply = apply_control(simulator_, nlohmann::json::parse(line));
        } catch (const nlohmann::json::exception& e) {
            reply = refused(e.what());
        }
        std::cout << reply.dump() << std::endl;
        read_line();
    });
}

}  // namespace armd::sim
