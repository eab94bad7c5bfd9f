#pragma once
// armsim's run-time control: one JSON object per line on stdin, one JSON reply per line on
// stdout. Faults on and off, board reset, ground truth.
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/streambuf.hpp>
#include <nlohmann/json.hpp>

#include "sim/simulator.hpp"

namespace armd::sim {

// One request applied to the simulator; the reply to print.
nlohmann::json apply_control(Simulator& simulator, const nlohmann::json& request);

class ControlChannel {
public:
    // Reads stdin while it can be waited on (a pipe or a terminal); a file or /dev/null is
    // simply not a control channel.
    ControlChannel(boost::asio::io_context& io, Simulator& simulator);

private:
    void read_line();

    Simulator& simulator_;
    std::optional<boost::asio::posix::stream_descriptor> input_;
    boost::asio::streambuf buffer_;
};

}  // namespace armd::sim
