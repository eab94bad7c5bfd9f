#pragma once
// The plant view as text for a terminal: a line about the broker, then one line per cell with
// its columns as wide as their widest value, so the table reads the same in a pipe as on a TTY.
#include <string>

#include "fleet/fleet_json.hpp"

namespace armd::fleet {

// Ends with a newline.
std::string render_table(const Snapshot& snapshot);

}  // namespace armd::fleet
