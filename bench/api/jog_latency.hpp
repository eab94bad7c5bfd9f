#pragma once
// The jog command path. Each POST /api/jog/continuous answer carries serial_write_ms, the time
// from the parsed request to its move line's write to the pty, as the server measured it: the
// figure the goal is about. Timed from outside as well is the whole round trip on a kept-alive
// connection (HTTP, auth and lease, the line to the pty, the simulated board's `ok`, the 200).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bench {

struct JogTimes {
    std::vector<double> round_trip_ms;
    std::vector<double> serial_write_ms;
};

// One entry per jog answered 200; nothing if the lease or the first gripper move failed.
std::optional<JogTimes> jog_times(std::uint16_t port, const std::string& token, int count);

}  // namespace bench
