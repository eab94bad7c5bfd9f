#pragma once
// Replacing one top-level section of a JSON document in its text, byte for byte everywhere else:
// the config file is shared by several components, and saving taught poses must not reformat
// (or reorder) the arm's or the sensor's sections.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd::sorting {

// The document text with key's value replaced by value (appended when the key is absent), laid
// out one member per line. Error code "config_syntax" when the text is not a JSON object.
Result<std::string> replace_section(std::string_view document, std::string_view key,
                                    const nlohmann::ordered_json& value);

}  // namespace armd::sorting
