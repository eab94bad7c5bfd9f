#include "sim/sim_host.hpp"

namespace armd::sim {

SimHost::SimHost(arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario, SimOptions options)
    : simulator_(std::make_unique<Simulator>(io_, std::move(arm), std::move(sensor), std::move(scenario),
                                             std::move(options))),
      pty_path_(simulator_->pty_path()),
      tcp_port_(simulator_->tcp_port()) {
    simulator_->start();
    thread_ = std::thread([this] {
        auto guard = boost::asio::make_work_guard(io_);
        io_.run();
    });
}

SimHost::~SimHost() {
    call([](Simulator& s) {
        s.stop();
        return 0;
    });
    io_.stop();
    thread_.join();
    simulator_.reset();
}

}  // namespace armd::sim
