#pragma once
// The config file as text: read whole, one top-level section replaced byte for byte everywhere
// else (the file is shared by several components, and saving taught poses or a calibration must
// not reformat or reorder the hand-written sections), and written back atomically.
#include <nlohmann/json.hpp>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/result.hpp"

namespace armd {

// The document text with key's value replaced by value (appended when the key is absent), laid
// out one member per line. Error code "config_syntax" when the text is not a JSON object.
Result<std::string> replace_section(std::string_view document, std::string_view key,
                                    const nlohmann::ordered_json& value);

// Error code "config_unreadable".
Result<std::string> read_text(const std::filesystem::path& file);

// Written whole to a temporary file beside it, flushed to disk, then renamed over it: a crash
// leaves the old file or the new one, never half of either. The new file keeps the old one's
// mode and owner. Error code "config_unwritable".
Status write_atomically(const std::filesystem::path& file, const std::string& text);

// The three together: `file` read, key's section replaced, written back atomically. Error codes:
// "config_unreadable", "config_syntax", "config_unwritable".
Status save_section(const std::filesystem::path& file, std::string_view key, const nlohmann::ordered_json& value);

}  // namespace armd
