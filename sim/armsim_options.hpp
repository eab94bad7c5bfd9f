#pragma once
// armsim's command line.
#include <filesystem>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "sim/simulator.hpp"

namespace armd::sim {

struct ArmsimOptions {
    std::filesystem::path config;    // the arm config (geometry, servos, sensor curve)
    std::filesystem::path scenario;  // table layout and objects
    SimOptions sim;
};

// Error code: "usage" (the message is the usage text with what was wrong).
Result<ArmsimOptions> parse_armsim_options(const std::vector<std::string>& args,
                                           const std::filesystem::path& config_dir);

}  // namespace armd::sim
