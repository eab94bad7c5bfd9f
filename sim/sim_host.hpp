#pragma once
// A Simulator on its own thread, for tests and benches that drive it from another io_context:
// calls are carried over to the simulator's thread and waited for.
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <future>
#include <thread>

#include "sim/simulator.hpp"

namespace armd::sim {

class SimHost {
public:
    SimHost(arm::ArmConfig arm, sensor::SensorModel sensor, Scenario scenario, SimOptions options);
    ~SimHost();
    SimHost(const SimHost&) = delete;
    SimHost& operator=(const SimHost&) = delete;

    // Runs f(simulator) on the simulator's thread and returns its result.
    template <typename F>
    auto call(F f) -> decltype(f(std::declval<Simulator&>())) {
        std::packaged_task<decltype(f(std::declval<Simulator&>()))()> task([&] { return f(*simulator_); });
        auto result = task.get_future();
        boost::asio::post(io_, [&task] { task(); });
        return result.get();
    }

    const std::string& pty_path() const { return pty_path_; }
    std::optional<std::uint16_t> tcp_port() const { return tcp_port_; }
    nlohmann::json truth() {
        return call([](Simulator& s) { return s.truth(); });
    }

private:
    boost::asio::io_context io_;
    std::unique_ptr<Simulator> simulator_;
    std::string pty_path_;
    std::optional<std::uint16_t> tcp_port_;
    std::thread thread_;
};

}  // namespace armd::sim
