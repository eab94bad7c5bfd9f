#include "sorting/keep_out_section.hpp"

#include <cctype>
#include <cmath>

#include "common/config_file.hpp"
#include "sorting/config_fields.hpp"

namespace armd::sorting {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr const char* kSection = "keep_out";
// Zone names go into URLs (PUT /api/keep-out/zones/{name}), so they keep to what needs no escaping.
constexpr std::size_t kMaxName = 40;

// Millimetres to the micrometre, so what was written as 150 reads back as 150.
double to_mm(double m) { return std::round(m * 1e6) / 1e3; }

bool plain_name(const std::string& name) {
    if (name.empty() || name.size() > kMaxName) return false;
    for (const unsigned char c : name) {
        if (!std::isalnum(c) && c != '_' && c != '-') return false;
    }
    return true;
}

Result<Eigen::Vector3d> corner(const json& zone, const std::string& path, const char* key) {
    const std::string field = path + "." + key;
    if (!zone.contains(key)) return fields::invalid(field, "missing");
    const json& v = zone.at(key);
    if (!v.is_array() || v.size() != 3) return fields::invalid(field, "must be [x, y, z] in mm");
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
        if (!v[static_cast<std::size_t>(i)].is_number()) return fields::invalid(field, "must be [x, y, z] in mm");
        p[i] = v[static_cast<std::size_t>(i)].get<double>() / 1000;
    }
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 5.0) return fields::invalid(field, "must be within 5 m of the base");
    return p;
}

Status parse_body(const json& section, motion::BodyRadii& body) {
    const std::string path = "keep_out.body_radius_mm";
    if (!section.contains("body_radius_mm")) return Ok{};
    const json& radii = section.at("body_radius_mm");
    if (auto known = fields::only_keys(radii, path, {"base", "upper_arm", "forearm", "hand"}); !known) return known;
    for (auto [key, radius] : {std::pair{"base", &body.base_m}, std::pair{"upper_arm", &body.upper_arm_m},
                               std::pair{"forearm", &body.forearm_m}, std::pair{"hand", &body.hand_m}}) {
        auto mm = fields::number(radii, path, key, *radius * 1000, 0, 200);
        if (!mm) return mm.error();
        *radius = *mm / 1000;
    }
    return Ok{};
}

}  // namespace

Result<motion::KeepOutZone> parse_zone(const json& zone, const std::string& path) {
    if (auto known = fields::only_keys(zone, path, {"name", "min_mm", "max_mm"}); !known) return known.error();
    motion::KeepOutZone parsed;
    if (!zone.contains("name") || !zone.at("name").is_string() || !plain_name(zone.at("name").get<std::string>()))
        return fields::invalid(path + ".name", "must be 1..40 letters, digits, '_' or '-'");
    parsed.name = zone.at("name").get<std::string>();
    auto lo = corner(zone, path, "min_mm");
    if (!lo) return lo.error();
    auto hi = corner(zone, path, "max_mm");
    if (!hi) return hi.error();
    parsed.min_m = *lo;
    parsed.max_m = *hi;
    return parsed;
}

Result<motion::KeepOut> parse_keep_out(const json& document, const arm::Geometry& geometry) {
    motion::KeepOut keep_out;
    if (!document.contains(kSection)) return keep_out;
    const json& section = document.at(kSection);
    if (auto known = fields::only_keys(section, kSection, {"margin_mm", "table", "body_radius_mm", "zones"}); !known)
        return known.error();
    auto margin = fields::number(section, kSection, "margin_mm", keep_out.margin_m * 1000, 2, 100);
    if (!margin) return margin.error();
    keep_out.margin_m = *margin / 1000;
    if (section.contains("table")) {
        if (!section.at("table").is_boolean()) return fields::invalid("keep_out.table", "must be true or false");
        keep_out.table = section.at("table").get<bool>();
    }
    if (auto body = parse_body(section, keep_out.body); !body) return body.error();
    if (section.contains("zones")) {
        const json& zones = section.at("zones");
        if (!zones.is_array()) return fields::invalid("keep_out.zones", "must be an array");
        for (std::size_t i = 0; i < zones.size(); ++i) {
            auto zone = parse_zone(zones[i], "keep_out.zones[" + std::to_string(i) + "]");
            if (!zone) return zone.error();
            keep_out.zones.push_back(std::move(*zone));
        }
    }
    if (auto valid = motion::validate_keep_out(geometry, keep_out); !valid) return valid.error();
    return keep_out;
}

ordered_json zone_json(const motion::KeepOutZone& zone) {
    const auto mm = [](const Eigen::Vector3d& p) {
        return ordered_json::array({to_mm(p.x()), to_mm(p.y()), to_mm(p.z())});
    };
    return {{"name", zone.name}, {"min_mm", mm(zone.min_m)}, {"max_mm", mm(zone.max_m)}};
}

ordered_json keep_out_json(const motion::KeepOut& k) {
    ordered_json zones = ordered_json::array();
    for (const auto& zone : k.zones) zones.push_back(zone_json(zone));
    return {{"margin_mm", to_mm(k.margin_m)},
            {"table", k.table},
            {"body_radius_mm",
             {{"base", to_mm(k.body.base_m)},
              {"upper_arm", to_mm(k.body.upper_arm_m)},
              {"forearm", to_mm(k.body.forearm_m)},
              {"hand", to_mm(k.body.hand_m)}}},
            {"zones", std::move(zones)}};
}

Status save_keep_out(const std::filesystem::path& config_file, const motion::KeepOut& keep_out) {
    return save_section(config_file, kSection, keep_out_json(keep_out));
}

}  // namespace armd::sorting
