#pragma once
// The sorting component's sections of the config file ("poses", "sorting", "keep_out"): loading them
// against the arm they are for, and saving them back without touching any other section.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "arm/arm_config.hpp"
#include "common/result.hpp"
#include "motion/keep_out.hpp"
#include "sorting/sort_settings.hpp"
#include "sorting/taught_poses.hpp"

namespace armd::sorting {

struct SortingConfig {
    TaughtPoses poses;
    SortingSettings settings;
    motion::KeepOut keep_out;  // its own section, saved by save_keep_out (keep_out_section.hpp)
};

// The whole config document. Error code "invalid_config" naming the field; "poses" is required,
// "sorting" may be absent (its defaults are the paper's figures, per ERRATA).
Result<SortingConfig> parse_sorting_config(const nlohmann::json& document, const arm::ArmConfig& arm);
// Error codes as above and "config_unreadable", "config_syntax".
Result<SortingConfig> load_sorting_config(const std::filesystem::path& file, const arm::ArmConfig& arm);

// Rewrites "poses" and "sorting" in place: the new text goes to a temporary file beside the config
// which is then renamed over it, so a crash leaves the old file or the new one, never half.
// Error codes "config_unreadable", "config_syntax", "config_unwritable".
Status save_sorting_config(const std::filesystem::path& file, const SortingConfig& config);

}  // namespace armd::sorting
