#include "sorting/sorting_config.hpp"

#include <nlohmann/json.hpp>

#include "common/config_file.hpp"
#include "sorting/keep_out_section.hpp"

namespace armd::sorting {

Result<SortingConfig> parse_sorting_config(const nlohmann::json& document, const arm::ArmConfig& arm) {
    if (!document.is_object() || !document.contains("poses"))
        return make_error("invalid_config", "poses: missing");
    auto poses = parse_poses(document.at("poses"), arm);
    if (!poses) return poses.error();
    auto settings = parse_sorting_settings(document.contains("sorting") ? document.at("sorting")
                                                                        : nlohmann::json::object());
    if (!settings) return settings.error();
    auto keep_out = parse_keep_out(document, arm.geometry);
    if (!keep_out) return keep_out.error();
    return SortingConfig{*poses, *settings, *keep_out};
}

Result<SortingConfig> load_sorting_config(const std::filesystem::path& file, const arm::ArmConfig& arm) {
    auto text = read_text(file);
    if (!text) return text.error();
    const auto document = nlohmann::json::parse(*text, nullptr, false);
    if (document.is_discarded()) return make_error("config_syntax", file.string() + " is not valid JSON");
    return parse_sorting_config(document, arm);
}

Status save_sorting_config(const std::filesystem::path& file, const SortingConfig& config) {
    auto text = read_text(file);
    if (!text) return text.error();
    auto with_poses = replace_section(*text, "poses", poses_to_json(config.poses));
    if (!with_poses) return with_poses.error();
    auto with_both = replace_section(*with_poses, "sorting", sorting_settings_to_json(config.settings));
    if (!with_both) return with_both.error();
    return write_atomically(file, *with_both);
}

}  // namespace armd::sorting
