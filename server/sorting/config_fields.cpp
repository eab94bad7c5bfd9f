#include "sorting/config_fields.hpp"

#include <algorithm>
#include <cmath>

namespace armd::sorting::fields {

namespace {

std::string range(double min, double max) {
    auto text = [](double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
        return s;
    };
    return text(min) + ".." + text(max);
}

}  // namespace

Result<double> number(const nlohmann::json& section, const std::string& path, const char* key, double fallback,
                      double min, double max) {
    const std::string field = path + "." + key;
    if (!section.contains(key)) return fallback;
    const auto& v = section.at(key);
    if (!v.is_number()) return invalid(field, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < min || d > max) return invalid(field, "must be in " + range(min, max));
    return d;
}

Result<int> integer(const nlohmann::json& section, const std::string& path, const char* key, int fallback, int min,
                    int max) {
    const std::string field = path + "." + key;
    if (!section.contains(key)) return fallback;
    const auto& v = section.at(key);
    if (!v.is_number_integer() || v.get<long long>() < min || v.get<long long>() > max)
        return invalid(field, "must be an integer in " + range(min, max));
    return v.get<int>();
}

Status only_keys(const nlohmann::json& section, const std::string& path, std::initializer_list<const char*> keys) {
    if (!section.is_object()) return invalid(path, "must be an object");
    for (const auto& item : section.items()) {
        const std::string& key = item.key();
        if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
            return invalid(path + "." + key, "unknown field");
    }
    return Ok{};
}

}  // namespace armd::sorting::fields
