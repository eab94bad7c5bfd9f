#pragma once
// The config's `keep_out` section: the margin, whether the table counts, the body's radii and
// the zones (docs/motion.md, "Keep-out zones"). Absent, the table counts and there are no zones.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "arm/arm_config.hpp"
#include "common/result.hpp"
#include "motion/keep_out.hpp"

namespace armd::sorting {

// Error codes "invalid_config" (a field's type, range or name, naming it), "invalid_keep_out"
// (validate_keep_out's refusals).
Result<motion::KeepOut> parse_keep_out(const nlohmann::json& document, const arm::Geometry& geometry);
// A zone as the config and the API write it: {"name", "min_mm": [x, y, z], "max_mm": [x, y, z]}.
Result<motion::KeepOutZone> parse_zone(const nlohmann::json& zone, const std::string& path);

nlohmann::ordered_json zone_json(const motion::KeepOutZone& zone);
nlohmann::ordered_json keep_out_json(const motion::KeepOut& keep_out);

// Error codes: "config_unreadable", "config_syntax", "config_unwritable".
Status save_keep_out(const std::filesystem::path& config_file, const motion::KeepOut& keep_out);

}  // namespace armd::sorting
