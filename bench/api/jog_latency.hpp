#pragma once
// The jog command path, measured from outside: neither the device nor the api layer exposes
// when a command's bytes were written to the serial port. What is timed is the round trip of
// POST /api/jog/continuous on a kept-alive connection: HTTP parse, auth and lease, the ramp
// command framed and written to the pty, the simulated board's `ok`, the 200 answer. The serial
// write happens inside that interval, so its p99 bounds message -> serial write from above.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bench {

// Round trips in ms; nothing if the lease or the first gripper move failed.
std::optional<std::vector<double>> jog_round_trips(std::uint16_t port, const std::string& token, int count);

}  // namespace bench
