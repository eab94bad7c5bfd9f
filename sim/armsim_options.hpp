#pragma once
// armsim's command line.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "sim/simulator.hpp"

namespace armd::sim {

struct ArmsimOptions {
    std::filesystem::path config;    // the arm config (geometry, servos, sensor curve)
    std::filesystem::path scenario;  // table layout and objects
    SimOptions sim;
    // The unit, once the config's sensor curve is known (sim/unit.hpp): from a file or a seed.
    std::optional<std::filesystem::path> unit_file;
    std::optional<unsigned> unit_seed;
};

// Error code: "usage" (the message is the usage text with what was wrong).
Result<ArmsimOptions> parse_armsim_options(const std::vector<std::string>& args,
                                           const std::filesystem::path& config_dir);

}  // namespace armd::sim
