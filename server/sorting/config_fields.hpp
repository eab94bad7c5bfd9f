#pragma once
// Reading typed, checked fields out of a config section, so every refusal names its field the
// same way ("sorting.measurement.samples: must be an integer in 3..64").
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "common/result.hpp"

namespace armd::sorting::fields {

inline Error invalid(const std::string& field, const std::string& why) {
    return make_error("invalid_config", field + ": " + why);
}

// The number at key (or the fallback when absent), refused outside [min, max].
Result<double> number(const nlohmann::json& section, const std::string& path, const char* key, double fallback,
                      double min, double max);
Result<int> integer(const nlohmann::json& section, const std::string& path, const char* key, int fallback, int min,
                    int max);
// Refuses keys the section does not know, so a misspelt field cannot fall back to a default.
Status only_keys(const nlohmann::json& section, const std::string& path, std::initializer_list<const char*> keys);

}  // namespace armd::sorting::fields
