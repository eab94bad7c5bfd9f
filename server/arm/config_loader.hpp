#pragma once
// Reads the "arm" section of the config document (config/al5d.json). Every value is checked and a
// refusal names the field (arm.joints[2].calibration.us_per_deg must be > 0); unknown keys inside
// "arm" are refused too, so a misspelt field cannot silently fall back to a default. Other
// top-level sections belong to other components and are ignored here.
#include <filesystem>
#include <string_view>

#include "arm/arm_config.hpp"
#include "common/result.hpp"

namespace armd::arm {

// Error codes: "config_unreadable", "config_syntax", "invalid_config".
Result<ArmConfig> load_arm_config(const std::filesystem::path& file);
Result<ArmConfig> parse_arm_config(std::string_view json_text);

}  // namespace armd::arm
